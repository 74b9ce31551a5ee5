#!/bin/sh
# The seed's Figs. 7-15 from 20 s runs of the catamaran (docs/figures.md).
#   apps/plots/nwt_seed_figures.sh [RUNS_DIR] [OUT_DIR]     (defaults: runs, docs/figures)
# Runs (skipped when complete) nwt sweep on data/catamaran_sweep.yaml (0.6-1.2 Hz, 50 mm),
# data/catamaran_rigid_sweep.yaml (elastic and rigid, 0.6 Hz, 30 mm) and
# data/catamaran_nodes_sweep.yaml (rigid, 5 / 9 / 13 nodes a hull segment), then draws
#   fig07-10_roll_<f>Hz.png   roll of both hulls at 1.2, 1.0, 0.8, 0.6 Hz (Figs. 7-10)
#   fig11_elastic_rigid.png   elastic against rigid coupling, 0.6 Hz (Fig. 11)
#   fig12_nodes.png           5 and 9 against 13 nodes a segment, rigid (Fig. 12)
#   fig13_beam_0.6Hz_12.0s.png, fig14_beam_0.8Hz_14.2s.png   the beam over the tank (Figs. 13, 14)
#   fig15_moments_0.6Hz.png   bending moments at the joints against position (Fig. 15)
# Needs ./build/apps/nwt (the README's build) and python3-matplotlib. Exit status 1 when a
# sweep or a plot fails.
set -e
RUNS=${1:-runs}
OUT=${2:-docs/figures}
NWT=./build/apps/nwt
PLOT="python3 apps/plots/nwt_plot.py"
mkdir -p "$OUT"
$NWT sweep data/catamaran_sweep.yaml --out "$RUNS/catamaran_frequency" -q
$NWT sweep data/catamaran_rigid_sweep.yaml --out "$RUNS/catamaran_rigid_elastic" -q
$NWT sweep data/catamaran_nodes_sweep.yaml --out "$RUNS/catamaran_nodes" -q
F="$RUNS/catamaran_frequency"
n=7
for f in 1.2 1.0 0.8 0.6; do
  case $f in 0.6) d=000;; 0.8) d=001;; 1.0) d=002;; 1.2) d=003;; esac
  run="$F/${d}_frequency-$f"
  $PLOT "$run" > /dev/null
  cp "$run/plots/roll.png" "$OUT/fig$(printf %02d $n)_roll_${f}Hz.png"
  n=$((n + 1))
done
R="$RUNS/catamaran_rigid_elastic"
python3 apps/plots/nwt_compare.py "$R/000_rigid-false" "$R/001_rigid-true" --labels elastic rigid \
  --out "$OUT/fig11_elastic_rigid.png"
N="$RUNS/catamaran_nodes"
python3 apps/plots/nwt_compare.py "$N/002_nodes_per_segment-13" "$N/001_nodes_per_segment-9" "$N/000_nodes_per_segment-5" --diff \
  --labels "13 nodes" "9 nodes" "5 nodes" --out "$OUT/fig12_nodes.png"
$PLOT "$F/000_frequency-0.6" --times 12.0 > /dev/null
cp "$F/000_frequency-0.6/plots/beam.png" "$OUT/fig13_beam_0.6Hz_12.0s.png"
$PLOT "$F/001_frequency-0.8" --times 14.2 > /dev/null
cp "$F/001_frequency-0.8/plots/beam.png" "$OUT/fig14_beam_0.8Hz_14.2s.png"
$PLOT "$F/000_frequency-0.6" --times 10.0 11.0 12.0 13.0 14.0 > /dev/null
cp "$F/000_frequency-0.6/plots/moments.png" "$OUT/fig15_moments_0.6Hz.png"
echo "$OUT"
