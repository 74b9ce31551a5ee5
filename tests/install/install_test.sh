#!/usr/bin/env bash
# Installs the build tree into a temporary prefix, then configures, builds and
# runs an outside project against it (find_package(multihull_nwt)).
set -euo pipefail
build="$1"; src="$2"; work="$build/install_test"
rm -rf "$work" && mkdir -p "$work"
cmake --install "$build" --prefix "$work/prefix" > "$work/install.log"
test -x "$work/prefix/bin/nwt"
test -f "$work/prefix/share/multihull-nwt/nwt_plot.py" && test -f "$work/prefix/share/multihull-nwt/nwt_compare.py"
cmake -S "$src/tests/install/outside" -B "$work/outside" -G Ninja -DCMAKE_BUILD_TYPE=Release \
      -DCMAKE_PREFIX_PATH="$work/prefix" -DNWT_EXAMPLE="$src/apps/examples/02_floating_box.cpp" > "$work/configure.log"
cmake --build "$work/outside" > "$work/build.log"
"$work/outside/outside"
