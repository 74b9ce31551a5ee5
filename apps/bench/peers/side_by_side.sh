#!/bin/bash
# Target 5 of issue 17 and target 1 of issue 32: HOS-NWT and nwt on the flap tank of shared/notes/peers.md, in the
# same minutes, alternated. From the repository root, after the README's build:
#   apps/bench/peers/side_by_side.sh PATH/TO/HOS-NWT [WORK_DIR]
# (HOS-NWT built by apps/bench/peers/hos_nwt_build.sh). Prints each wall time, each
# first-harmonic height at 3 m (peer_height.py), and nwt bench's LU(N) and loop.
set -euo pipefail
hos=$(realpath "$1")
work=${2:-/tmp/nwt_peers}
here=$(cd "$(dirname "$0")" && pwd)
B=./build/apps/nwt
mkdir -p "$work/hos"
cp "$here/hos_nwt_flap/input_HOS-NWT.dat" "$here/hos_nwt_flap/prob.inp" "$work/hos/"
date -u +%H:%M:%S
# Issue 32, target 1: data/flap_tank.yaml as shipped (ABM4, time.dt: auto) against HOS-NWT at
# its irregular benchmarks' RK4(5) tolerance 1e-4 (hos_nwt_flap/input_HOS-NWT.dat, the newest
# sources' layout: T_stop is the duration, in the time-integration block), three alternations.
for i in 1 2 3; do
  (cd "$work/hos" && rm -rf Results && mkdir Results && /usr/bin/time -f "%e s HOS-NWT" "$hos" > hos.log) 2>&1 | tail -1
  /usr/bin/python3 "$here/peer_height.py" hos "$work/hos/Results/probes.dat"
  /usr/bin/time -f "%e s nwt, data/flap_tank.yaml as shipped" $B run data/flap_tank.yaml --force -q --out "$work/file"
  /usr/bin/python3 "$here/peer_height.py" nwt "$work/file/gauges.csv"
done
/usr/bin/time -f "%e s nwt, RK4 at 0.025 s (the file before issue 32)" $B run data/flap_tank.yaml --force -q \
  --out "$work/rk4" --set time.integrator=rk4 --set time.dt=0.025
/usr/bin/python3 "$here/peer_height.py" nwt "$work/rk4/gauges.csv"
$B bench data/flap_tank.yaml | grep -E "dense LU|time loop|whole process"
date -u +%H:%M:%S
