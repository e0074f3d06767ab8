#!/usr/bin/env bash
#SBATCH --job-name=qnav-sweep
#SBATCH --array=1-4
#SBATCH --ntasks=1
#SBATCH --cpus-per-task=1
#SBATCH --output=qnav-sweep-%A_%a.log
# One `qnav-cli sweep` as a Slurm job array: array task K of N runs --shard K/N into DIR/shards/K;
# a second job, started when all have ended well, merges them into DIR (the same bytes as the
# sweep run in one process). From the QNav checkout (the jobs find build/bin/qnav-cli there):
#
#   jid=$(sbatch --parsable --array=1-8 scripts/slurm-sweep.sh out/sweep \
#           --maze mazes/spiral.json --grid eta=0.1:0.9:0.2 --grid beta=0:0.8:0.2 --seeds 1..50)
#   sbatch --dependency=afterok:$jid scripts/slurm-sweep.sh --merge out/sweep
#
# The array must run from 1 (--array=1-N; N is the number of shards, the header's 1-4 a default).
# A task that was cut off (time limit, preemption, a node lost) resumes from its journal when run
# again with the same options and shard count: `sbatch --array=K --export=ALL,QNAV_SHARD_COUNT=N
# scripts/slurm-sweep.sh ...` (otherwise N is SLURM_ARRAY_TASK_MAX). With --cpus-per-task=C each shard uses C
# threads; the results do not depend on it. QNAV_CLI names another qnav-cli.
set -euo pipefail
root="${SLURM_SUBMIT_DIR:-$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)}"
cli="${QNAV_CLI:-$root/build/bin/qnav-cli}"
[ -x "$cli" ] || { echo "$0: $cli not found (submit from the QNav checkout, or set QNAV_CLI)" >&2; exit 1; }

if [ "${1:-}" = "--merge" ]; then
  out="${2:?usage: $0 --merge DIR}"
  shard_dirs=()
  for dir in "$out"/shards/*/; do shard_dirs+=("${dir%/}"); done
  exec "$cli" merge --out "$out" "${shard_dirs[@]}"
fi

out="${1:?usage: sbatch --array=1-N $0 DIR SWEEP_OPTIONS...}"
shift
: "${SLURM_ARRAY_TASK_ID:?not in a Slurm job array (sbatch --array=1-N)}"
min="${SLURM_ARRAY_TASK_MIN:-1}"
[ "$min" -eq 1 ] || [ -n "${QNAV_SHARD_COUNT:-}" ] || {
  echo "$0: run the array from 1 (--array=1-N), or set QNAV_SHARD_COUNT=N for a rerun of some tasks" >&2; exit 2; }
count="${QNAV_SHARD_COUNT:-$SLURM_ARRAY_TASK_MAX}"
index="$SLURM_ARRAY_TASK_ID"
echo "qnav slurm-sweep: task $index of $count on $(hostname), ${SLURM_CPUS_PER_TASK:-1} thread(s)"
exec "$cli" sweep "$@" --shard "$index/$count" --threads "${SLURM_CPUS_PER_TASK:-1}" \
  --progress --out "$out/shards/$index"
