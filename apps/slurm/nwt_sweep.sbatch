#!/bin/bash
# nwt_sweep.sbatch: an nwt sweep on a Slurm cluster (docs/sweep.md). As a task of a job
# array it runs case SLURM_ARRAY_TASK_ID of the sweep (nwt sweep --case-index); as a plain
# job after the array it collects: it skips the complete cases, reruns those that failed
# or never ran, and writes the full manifest and compare.png.
#   nwt_sweep_submit.sh SWEEP.yaml OUT [--set KEY=VALUE]...     # submits both, or by hand:
#   n=$(nwt sweep SWEEP.yaml --list | wc -l)
#   job=$(sbatch --parsable --array=0-$((n - 1)) nwt_sweep.sbatch SWEEP.yaml OUT)
#   sbatch --dependency=afterany:${job%%;*} --output=slurm-%j.out nwt_sweep.sbatch SWEEP.yaml OUT
# Arguments: the sweep file, the output folder (on a file system that every node sees;
# relative paths from the folder sbatch was called in), then options of nwt sweep such as
# --set time.end=2: the same in every task and in the collecting job, else the collecting
# job sees other cases and runs them all again. NWT: the nwt binary (default: nwt on PATH).
#SBATCH --job-name=nwt-sweep
#SBATCH --cpus-per-task=1
#SBATCH --time=00:30:00
#SBATCH --output=slurm-%A_%a.out
set -euo pipefail
if [[ $# -lt 2 ]]; then
  echo "usage: sbatch [--array=0-N] nwt_sweep.sbatch SWEEP.yaml OUT [nwt sweep options]" >&2
  exit 2
fi
sweep=$1 out=$2
shift 2
if [[ -n "${SLURM_ARRAY_TASK_ID:-}" ]]; then
  # The task's exit code is its case's: 3 the run went bad, 2 bad input.
  exec "${NWT:-nwt}" sweep "$sweep" --out "$out" --case-index "$SLURM_ARRAY_TASK_ID" --quiet "$@"
fi
exec "${NWT:-nwt}" sweep "$sweep" --out "$out" --jobs "${SLURM_CPUS_PER_TASK:-1}" "$@"
