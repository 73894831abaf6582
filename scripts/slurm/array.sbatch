#!/usr/bin/env bash
# One gelnet task per Slurm array element (submit with scripts/slurm/submit.sh):
#
#   sbatch --array=0-N%K --cpus-per-task=T array.sbatch CONFIG OUT [--set key=value ...]
#
# Element I runs `gelnet run CONFIG --out OUT --tasks I`: the same network and
# result as task I of a full run. Requeue-safe: a preempted, requeued or
# resubmitted element finds its summary.yaml (nothing to do) or its
# checkpoint.bin (continues from it; relax.checkpoint_seconds > 0).
#SBATCH --job-name=gelnet
#SBATCH --requeue
#SBATCH --open-mode=append
set -euo pipefail
: "${SLURM_ARRAY_TASK_ID:?array.sbatch runs as an array element (sbatch --array=...)}"
[ $# -ge 2 ] || { echo "array.sbatch: usage: CONFIG OUT [--set key=value ...]" >&2; exit 2; }
gelnet=${GELNET:-gelnet}
config=$1
out=$2
shift 2
overrides=()
for override in "$@"; do overrides+=(--set "$override"); done
echo "gelnet array element $SLURM_ARRAY_TASK_ID of job ${SLURM_ARRAY_JOB_ID:-?} on $(hostname), restart count ${SLURM_RESTART_COUNT:-0}, $(date -u +%FT%TZ)"
exec "$gelnet" run "$config" --out "$out" --tasks "$SLURM_ARRAY_TASK_ID" "${overrides[@]}"
