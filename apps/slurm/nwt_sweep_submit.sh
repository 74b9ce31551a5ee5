#!/bin/bash
# nwt_sweep_submit.sh SWEEP.yaml OUT [nwt sweep options]: submits an nwt sweep to Slurm
# (docs/sweep.md): its cases as a job array of nwt_sweep.sbatch (one case per task), then
# the collecting job, which starts when every task has ended (afterany: also after a case
# failed, which it runs again). Prints the two job ids: ARRAY COLLECT. sbatch options for
# both jobs come from the SBATCH_* environment variables (SBATCH_PARTITION,
# SBATCH_TIMELIMIT, SBATCH_ACCOUNT, ...); NWT names the nwt binary (default: nwt on PATH).
# The sweep is checked here first: a bad file or option exits 2 and submits nothing.
set -euo pipefail
if [[ $# -lt 2 ]]; then
  echo "usage: nwt_sweep_submit.sh SWEEP.yaml OUT [nwt sweep options, e.g. --set time.end=2]" >&2
  exit 2
fi
here=$(dirname "$(readlink -f "${BASH_SOURCE[0]}")")
cases=$("${NWT:-nwt}" sweep "$1" --list "${@:3}")
n=$(wc -l <<< "$cases")
array=$(sbatch --parsable --array=0-$((n - 1)) "$here/nwt_sweep.sbatch" "$@")
array=${array%%;*}  # "id;cluster" on a federation
collect=$(sbatch --parsable --job-name=nwt-sweep-collect --output=slurm-%j.out \
                 --dependency=afterany:"$array" "$here/nwt_sweep.sbatch" "$@")
echo "$array ${collect%%;*}"
