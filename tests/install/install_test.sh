#!/usr/bin/env bash
# Installs the build tree into a temporary prefix, then configures, builds and
# runs an outside project against it (find_package(multihull_nwt)): example 2 (a
# floating box, nwt::coupling) and example 5 (a tank from a scenario file,
# nwt::scenario), whose gauge rows must equal those of the installed `nwt run`.
# With a third argument (the Python of a build with the module multihull_nwt), the
# installed module must import from the prefix's site-packages and run.
set -euo pipefail
build="$1"; src="$2"; python="${3:-}"; work="$build/install_test"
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

# Flags that leak (issue 18): no installed target carries -march; the consumer above
# compiled with the package's multihull_nwt_ARCH_FLAGS, and one compiled for other
# instruction sets stops at compile time (Eigen's ABI, nwt/bem/detail/isa_check.h).
targets=$(find "$work/prefix" -name 'multihull_nwtTargets*.cmake')
test -n "$targets"
if grep -q -- "-march" $targets; then echo "an installed target carries -march"; exit 1; fi
set +e
cmake --build "$work/outside" --target isa_mismatch > "$work/mismatch.log" 2>&1; rc=$?
set -e
test "$rc" -ne 0
grep -q "nwt::bem and this file differ in" "$work/mismatch.log"
echo "installed targets carry no -march; a file for other instruction sets fails to compile"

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

# The Python module, from the prefix only (no PYTHONPATH to the build tree).
if [ -n "$python" ]; then
  init=$(find "$work/prefix" -path '*/multihull_nwt/__init__.py' | head -n 1)
  test -n "$init"
  site=$(dirname "$(dirname "$init")")
  (cd "$work" && env -u PYTHONPATH PYTHONPATH="$site" "$python" - "$src/data/floating_box.yaml" "$work/py_run" "$("$work/prefix/bin/nwt" --version | cut -d" " -f2)" <<'PY'
import os, sys
import multihull_nwt as nwt
assert nwt.__file__.startswith(os.environ["PYTHONPATH"] + "/"), nwt.__file__  # the prefix's, not the build tree's
sc = nwt.load_scenario(sys.argv[1], set={"time.end": 0.1, "output.plots": False})
run = nwt.run(sc, out=sys.argv[2], progress=False)
assert run.summary["status"] == "completed" and len(run.bodies) == 6, run.summary
assert nwt.__version__ == sys.argv[3], nwt.__version__
print("installed module", nwt.__file__, "ran", sc.name)
PY
  )
fi
