#!/usr/bin/env bash
# Milliseconds per evaluation of paper_lbfgs at 1024 x 768 without vacancies
# (docs/performance.md, "paper_lbfgs vector work"): ROUNDS rounds of
#   BM_Triad (1 and 2 threads) and BM_PaperLbfgsVectorWork (energy_benchmark),
#   then 1,000 evaluations of paper_lbfgs with each BINARY in turn
#   (2 threads, the network of config/paper/table1.yaml's first task),
# interleaved so that every binary sees the same machine load.
#
#   bash benchmarks/studies/measure_paper_lbfgs.sh OUT BINARY [BINARY ...]
#   e.g. bash benchmarks/studies/measure_paper_lbfgs.sh /tmp/m build-old/gelnet build/gelnet
#
# Writes OUT/runs.csv (one row per round and binary: the summary's wall,
# evaluation and other seconds) and OUT/benchmarks.csv (one row per round and
# benchmark: time and bandwidth). Env: ROUNDS (3), BENCHMARK
# (build/benchmarks/energy_benchmark), EVALUATIONS (1000).
set -euo pipefail
usage() { sed -n '2,/^set -e/p' "$0" | sed 's/^# \{0,1\}//;/^set -e/d'; }
case ${1:-} in -h|--help) usage; exit 0 ;; -*) echo "$(basename "$0"): unknown option $1" >&2; usage >&2; exit 2 ;; esac
[ $# -ge 2 ] || { usage >&2; exit 2; }
out=$1
shift
binaries=("$@")
root=$(cd "$(dirname "$0")/../.." && pwd)
benchmark=${BENCHMARK:-$root/build/benchmarks/energy_benchmark}
rounds=${ROUNDS:-3}
evaluations=${EVALUATIONS:-1000}
mkdir -p "$out"
echo "round,binary,commit,iterations,evaluations,wall_seconds,evaluation_seconds,minimizer_other_seconds,ms_per_evaluation" > "$out/runs.csv"
echo "round,benchmark,real_time_ms,bandwidth_GiB_per_s" > "$out/benchmarks.csv"
value() { sed -n "s/^ *$1: *//p" "$2" | head -n 1; }
for round in $(seq 1 "$rounds"); do
  "$benchmark" --benchmark_filter='BM_Triad|BM_PaperLbfgsVectorWork' \
    --benchmark_out="$out/benchmarks_$round.json" --benchmark_out_format=json \
    > /dev/null 2>&1
  /usr/bin/python3 -c '
import json, sys
for b in json.load(open(sys.argv[1]))["benchmarks"]:
    print("%s,%s,%.3f,%.2f" % (sys.argv[2], b["name"], b["real_time"],
                               b["bandwidth"] / 2**30))
' "$out/benchmarks_$round.json" "$round" >> "$out/benchmarks.csv"
  for binary in "${binaries[@]}"; do
    dir="$out/run_${round}_$(basename "$(dirname "$binary")")_$(basename "$binary")"
    rm -rf "$dir"
    "$binary" run "$root/config/paper/table1.yaml" --out "$dir" -q \
      --set "network.vacancy_concentrations=[0.0]" --set network.realizations=1 \
      --set "network.realizations_by_concentration=[]" \
      --set relax.paper_max_evaluations="$evaluations" --set relax.threads=2 \
      --set relax.checkpoint_seconds=0 --set output.network=false \
      --set analysis.enabled=false > "$dir.log" 2>&1
    summary=$(ls "$dir"/c*/r*/summary.yaml)
    commit=$(value gelnet_commit "$summary")
    evals=$(value evaluations "$summary")
    wall=$(value wall_seconds "$summary")
    evaluation=$(value evaluation_seconds "$summary")
    other=$(value minimizer_other_seconds "$summary")
    echo "$round,$binary,${commit:0:12},$(value iterations "$summary"),$evals,$wall,$evaluation,$other,$(awk -v e="$evaluation" -v o="$other" -v n="$evals" 'BEGIN { printf "%.2f", 1000 * (e + o) / n }')" >> "$out/runs.csv"
    tail -n 1 "$out/runs.csv"
  done
done
