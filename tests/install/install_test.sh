#!/usr/bin/env bash
# Installs the build tree into a temporary prefix, then configures, builds and
# runs an outside project against it (find_package(multihull_nwt)): example 2 (a
# floating box, nwt::coupling), example 5 (a tank from a scenario file,
# nwt::scenario), whose gauge rows must equal those of the installed `nwt run`, and
# outside/quadrimaran.cpp (data/trimaran.yaml through nwt::scenario, one hull and one
# beam added in C++, the outputs through nwt::output). The installed apps `catamaran`
# and `trimaran` run from the prefix.
# With a third argument (the Python of a build with the module multihull_nwt), the
# installed module must import from the prefix's site-packages and run.
set -euo pipefail
build="$1"; src="$2"; python="${3:-}"; work="$build/install_test"
rm -rf "$work" && mkdir -p "$work"
cmake --install "$build" --prefix "$work/prefix" > "$work/install.log"
test -x "$work/prefix/bin/nwt"
test -f "$work/prefix/share/multihull-nwt/nwt_plot.py" && test -f "$work/prefix/share/multihull-nwt/nwt_compare.py"
test -f "$work/prefix/share/multihull-nwt/nwt_analyze.py"
test -x "$work/prefix/share/multihull-nwt/nwt_sweep.sbatch" && test -x "$work/prefix/share/multihull-nwt/nwt_sweep_submit.sh"
test -f "$work/prefix/include/nwt/scenario/scenario.h" && test -f "$work/prefix/include/nwt/scenario/structure.h"
test -f "$work/prefix/include/nwt/core/error.h" && test -f "$work/prefix/include/nwt/output/run_recorder.h"
test -x "$work/prefix/bin/catamaran" && test -x "$work/prefix/bin/trimaran"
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

# A scenario file through the installed loader: 2 s of data/flap_tank.yaml, RK4 at 0.025 s
# (the file ships ABM4 with time.dt: auto; the row count below is of 0.025 s steps).
scenario="$src/data/flap_tank.yaml"; sets=(time.end=2.0 time.integrator=rk4 time.dt=0.025)
"$work/outside/outside_scenario" "$scenario" "${sets[@]}" > "$work/scenario_gauges.csv"
"$work/prefix/bin/nwt" run "$scenario" --set time.end=2.0 --set time.integrator=rk4 --set time.dt=0.025 --set output.plots=false \
      --set output.snapshot_every=0 --out "$work/nwt_run" --quiet --force
rows=$(wc -l < "$work/scenario_gauges.csv")
test "$rows" -eq 82  # header, t = 0 and 80 steps of 0.025 s
diff "$work/nwt_run/gauges.csv" "$work/scenario_gauges.csv"
echo "outside_scenario: $((rows - 2)) steps, gauge rows equal to nwt run's gauges.csv"
# The outside quadrimaran: 0.3 s of data/trimaran.yaml with a fourth hull (the tank 2 m
# longer for it); bodies.csv has its 4 hulls and 3 beams of 7 links, a row a step.
"$work/outside/quadrimaran" "$src/data/trimaran.yaml" "$work/quad" time.end=0.3 tank.length=11 > "$work/quad.log"
for f in gauges.csv tank.csv bodies.csv joints.csv summary.json tank.pvd; do test -s "$work/quad/$f"; done
header=$(head -n 1 "$work/quad/bodies.csv")
for h in hull1 hull2 hull3 hull4; do echo "$header" | grep -q ",$h.x,"; done
test "$(echo "$header" | tr ',' '\n' | grep -c '\.x$')" -eq 25  # 4 hulls + 3 x 7 links
test "$(echo "$header" | tr ',' '\n' | grep -c '^hull4\.')" -eq 6
test "$(wc -l < "$work/quad/bodies.csv")" -eq 32  # header, t = 0 and 30 steps of 0.01 s
test "$(head -n 1 "$work/quad/joints.csv" | tr ',' '\n' | grep -c '^beam34\..*\.moment$')" -eq 8
grep -q '"status": "completed"' "$work/quad/summary.json"
# hull4 floats where its beam puts it: x = 8.2 m (hull3 at 6.35 m + 1.85 m), near the
# waterline, the water carrying its weight (237.3 kg/m g = 2328 N/m, and part of its beam's).
awk -F, 'NR == 1 { for (i = 1; i <= NF; ++i) { if ($i == "hull4.x") cx = i; if ($i == "hull4.y") cy = i;
                                                if ($i == "hull4.fy") cf = i } }
         NR > 1 { x = $cx; y = $cy; f = $cf }
         END { if (!(cx && cy && cf && x > 8.1 && x < 8.3 && y > -0.05 && y < 0.05 && f > 2300 && f < 2420)) {
                 print "hull4 at", x, y, "fy", f; exit 1 } }' \
    "$work/quad/bodies.csv"
echo "outside quadrimaran: $(cat "$work/quad.log")"
# The installed app: 0.1 s of the catamaran, the outputs of nwt run.
"$work/prefix/bin/catamaran" --end 0.1 --out "$work/catamaran" --plots none > "$work/catamaran.log"
for f in gauges.csv tank.csv bodies.csv joints.csv summary.json; do test -s "$work/catamaran/$f"; done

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
