#!/usr/bin/env bash
# Installs the build tree into a temporary prefix, then configures, builds and
# runs an outside project against it (find_package(multihull_nwt)): example 2 (a
# floating box, nwt::coupling) and example 5 (a tank from a scenario file,
# nwt::scenario), whose gauge rows must equal those of the installed `nwt run`.
set -euo pipefail
build="$1"; src="$2"; work="$build/install_test"
rm -rf "$work" && mkdir -p "$work"
cmake --install "$build" --prefix "$work/prefix" > "$work/install.log"
test -x "$work/prefix/bin/nwt"
test -f "$work/prefix/share/multihull-nwt/nwt_plot.py" && test -f "$work/prefix/share/multihull-nwt/nwt_compare.py"
test -f "$work/prefix/share/multihull-nwt/nwt_analyze.py"
test -f "$work/prefix/include/nwt/scenario/scenario.h"
cmake -S "$src/tests/install/outside" -B "$work/outside" -G Ninja -DCMAKE_BUILD_TYPE=Release \
      -DCMAKE_PREFIX_PATH="$work/prefix" -DNWT_EXAMPLE="$src/apps/examples/02_floating_box.cpp" \
      -DNWT_SCENARIO_EXAMPLE="$src/apps/examples/05_scenario_file.cpp" > "$work/configure.log"
cmake --build "$work/outside" > "$work/build.log"
"$work/outside/outside"

# A scenario file through the installed loader: 2 s of data/flap_tank.yaml.
scenario="$src/data/flap_tank.yaml"; sets=(time.end=2.0)
"$work/outside/outside_scenario" "$scenario" "${sets[@]}" > "$work/scenario_gauges.csv"
"$work/prefix/bin/nwt" run "$scenario" --set time.end=2.0 --set output.plots=false \
      --set output.snapshot_every=0 --out "$work/nwt_run" --quiet --force
rows=$(wc -l < "$work/scenario_gauges.csv")
test "$rows" -eq 82  # header, t = 0 and 80 steps of 0.025 s
diff "$work/nwt_run/gauges.csv" "$work/scenario_gauges.csv"
echo "outside_scenario: $((rows - 2)) steps, gauge rows equal to nwt run's gauges.csv"
# The installed nwt analyze runs the installed nwt_analyze.py (beside nwt_plot.py, nwt_phase.py).
"$work/prefix/bin/nwt" analyze "$work/nwt_run" --from 0.5 --segment 0.5 > "$work/analyze.log"
grep -q "^$work/nwt_run/spectra.csv$" "$work/analyze.log" && test -f "$work/nwt_run/extremes.csv"
# A bad file must fail as nwt does: exit code 2 and file:line in the message.
printf 'tank: {length: -1, depth: 1}\ntime: {dt: 0.1, end: 1}\n' > "$work/bad.yaml"
set +e
"$work/outside/outside_scenario" "$work/bad.yaml" 2> "$work/bad.log"; rc=$?
set -e
test "$rc" -eq 2
grep -q "bad.yaml:1:.*tank.length = -1 m" "$work/bad.log"
