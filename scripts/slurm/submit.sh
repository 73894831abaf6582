#!/usr/bin/env bash
# Submits a gelnet experiment to Slurm: an array job with one element per task
# and a collect job that runs when every element has succeeded.
#
#   bash scripts/slurm/submit.sh CONFIG.yaml [--out DIR] [--max-running K]
#                                [--set key=value ...] [-- SBATCH_OPTION ...]
#
# --out defaults to results/<name>; --max-running K limits the array to K
# elements at once (--array=0-N%K; default: no limit). Each element asks for
# relax.threads CPUs. Options after -- go to both sbatch calls (e.g.
# --partition=long --time=02:00:00). Prints the two job ids; the elements'
# output is OUT/slurm-ARRAY_ELEMENT.log, the collect job's
# OUT/slurm-collect-JOB.log. Env: GELNET (the gelnet binary; default
# build/gelnet of this checkout), SBATCH (default sbatch).
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
gelnet=${GELNET:-$root/build/gelnet}
sbatch=${SBATCH:-sbatch}
usage() { sed -n '2,/^set -e/p' "$0" | sed 's/^# \{0,1\}//;/^set -e/d'; }
[ $# -ge 1 ] || { usage >&2; exit 2; }
case $1 in -h|--help) usage; exit 0 ;; esac
config=$(cd "$(dirname "$1")" && pwd)/$(basename "$1")
shift
out=""
max_running=""
sets=()
extra=()
while [ $# -gt 0 ]; do
  case $1 in
    --out) out=$2; shift ;;
    --max-running) max_running=$2; shift ;;
    --set) sets+=("$2"); shift ;;
    --) shift; extra=("$@"); break ;;
    *) echo "submit.sh: unknown argument '$1' (see --help)" >&2; exit 2 ;;
  esac
  shift
done
[ -x "$gelnet" ] || { echo "submit.sh: no gelnet binary at $gelnet (build it, or set GELNET)" >&2; exit 1; }
set_flags=()
for s in "${sets[@]+"${sets[@]}"}"; do set_flags+=(--set "$s"); done
# Validates the config (exit 2 with the file, line and key if it is bad).
info=$("$gelnet" tasks "$config" --shell ${out:+--out "$out"} "${set_flags[@]+"${set_flags[@]}"}")
eval "$info"
[ "$GELNET_TASKS" -gt 0 ] || { echo "submit.sh: $config has no tasks" >&2; exit 2; }
out=$(mkdir -p "$GELNET_OUT" && cd "$GELNET_OUT" && pwd)
array="0-$((GELNET_TASKS - 1))${max_running:+%$max_running}"
array_job=$("$sbatch" --parsable --array="$array" --cpus-per-task="$GELNET_THREADS" \
  --job-name="gelnet-$GELNET_NAME" --output="$out/slurm-%A_%a.log" --export=ALL,GELNET="$gelnet" \
  "${extra[@]+"${extra[@]}"}" "$root/scripts/slurm/array.sbatch" "$config" "$out" "${sets[@]+"${sets[@]}"}")
array_job=${array_job%%;*}
collect_job=$("$sbatch" --parsable --dependency=afterok:"$array_job" --kill-on-invalid-dep=yes \
  --job-name="gelnet-$GELNET_NAME-collect" --output="$out/slurm-collect-%j.log" --export=ALL,GELNET="$gelnet" \
  "${extra[@]+"${extra[@]}"}" "$root/scripts/slurm/collect.sbatch" "$out")
collect_job=${collect_job%%;*}
echo "array job $array_job: $GELNET_TASKS tasks (--array=$array, $GELNET_THREADS CPUs each) of $config into $out"
echo "collect job $collect_job: runs when every element succeeded (afterok:$array_job)"
echo "ARRAY_JOB=$array_job COLLECT_JOB=$collect_job"
