#!/usr/bin/env bash
# Measures the campaign machinery (docs/campaigns.md) and appends rows to a
# CSV (resumes: a (measurement, variant, run) row already there is skipped):
#
#   bash benchmarks/studies/measure_campaign.sh data/campaigns/measurements.csv [RUNS]
#
#   sweep_16   a 16-task sweep (128 x 96, c = 0, 0.2, 0.4, 0.49, 4 each,
#              default minimiser, max force 1e-6) run by `gelnet run --jobs 1`
#              and `--jobs 2` (relax.threads 1), and in one process with 2
#              threads, each into a fresh directory;
#   checkpoint one 512 x 384 network, paper_lbfgs capped at 5000 evaluations,
#              2 threads, with relax.checkpoint_seconds 0 (none) and 5.
#
# Wall times by /usr/bin/time. Env: GELNET (build/gelnet).
set -euo pipefail
usage() { sed -n '2,/^set -e/p' "$0" | sed 's/^# \{0,1\}//;/^set -e/d'; }
case ${1:-} in -h|--help) usage; exit 0 ;; -*) echo "$(basename "$0"): unknown option $1" >&2; usage >&2; exit 2 ;; esac
[ $# -ge 1 ] || { usage >&2; exit 2; }
root=$(cd "$(dirname "$0")/../.." && pwd)
gelnet=${GELNET:-$root/build/gelnet}
csv=${1:?usage: measure_campaign.sh OUT.csv [RUNS]}
runs=${2:-2}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
commit=$(git -C "$root" rev-parse --short HEAD)
[ -f "$csv" ] || echo "measurement,variant,run,wall_seconds,max_rss_kb,tasks,checkpoints,checkpoint_bytes,commit,load_before" > "$csv"

cat > "$work/sweep.yaml" <<'YAML'
name: sweep_16
seed: 14
network: {lx: 128, ly: 96, vacancy_concentrations: [0.0, 0.2, 0.4, 0.49], realizations: 4}
relax: {threads: 1, progress_interval_seconds: 60}
YAML
cat > "$work/checkpoint.yaml" <<'YAML'
name: checkpoint_512
seed: 15
network: {lx: 512, ly: 384, vacancy_concentrations: [0.0], realizations: 1}
relax: {minimizer: paper_lbfgs, paper_max_evaluations: 5000, threads: 2}
analysis: {enabled: false}
output: {network: false}
YAML

# measure NAME VARIANT RUN COMMAND...: one timed run, one CSV row.
measure() {
  local name=$1 variant=$2 run=$3
  shift 3
  if /usr/bin/python3 -c '
import csv, sys
with open(sys.argv[1], newline="") as f:
    done = any((r["measurement"], r["variant"], r["run"]) == tuple(sys.argv[2:]) for r in csv.DictReader(f))
sys.exit(0 if done else 1)' "$csv" "$name" "$variant" "$run"; then
    echo "measure_campaign.sh: $name $variant run $run already in $csv"
    return
  fi
  local load
  load=$(cut -d' ' -f1 /proc/loadavg)
  rm -rf "$work/out"
  /usr/bin/time -f "%e %M" -o "$work/time" "$@" > "$work/log" 2>&1 || { cat "$work/log"; exit 1; }
  read -r wall rss < "$work/time"
  local tasks checkpoints bytes
  tasks=$(find "$work/out" -name summary.yaml | wc -l)
  checkpoints=$(find "$work/out" -name summary.yaml -exec /usr/bin/python3 -c '
import sys, yaml
print(sum(int((yaml.safe_load(open(p)).get("checkpoints") or dict()).get("written", 0)) for p in sys.argv[1:]))' {} + |
    awk '{s += $1} END {print s + 0}')
  bytes=$(grep -o "checkpoint_bytes [0-9]*" "$work/log" | tail -1 | cut -d' ' -f2 || true)
  echo "$name,$variant,$run,$wall,$rss,$tasks,$checkpoints,${bytes:-},$commit,$load" >> "$csv"
  echo "measure_campaign.sh: $name $variant run $run: $wall s"
}

for run in $(seq 1 "$runs"); do
  measure sweep_16 jobs_1 "$run" "$gelnet" run "$work/sweep.yaml" --out "$work/out" --jobs 1
  measure sweep_16 jobs_2 "$run" "$gelnet" run "$work/sweep.yaml" --out "$work/out" --jobs 2
  measure sweep_16 one_process_2_threads "$run" "$gelnet" run "$work/sweep.yaml" --out "$work/out" -q --set relax.threads=2
  measure checkpoint none "$run" "$gelnet" run "$work/checkpoint.yaml" --out "$work/out" -q
  measure checkpoint every_5_s "$run" bash -c "'$gelnet' run '$work/checkpoint.yaml' --out '$work/out' -q --set relax.checkpoint_seconds=5 & pid=\$!; size=0; while kill -0 \$pid 2> /dev/null; do f=\$(find '$work/out' -name checkpoint.bin 2> /dev/null | head -1); [ -n \"\$f\" ] && size=\$(stat -c %s \"\$f\" 2> /dev/null || echo \$size); sleep 0.5; done; wait \$pid; echo checkpoint_bytes \$size"
done
