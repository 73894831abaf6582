#!/usr/bin/env bash
# Baseline of the reference minimiser (Ceres Problem, one residual per spring,
# line-search L-BFGS): time per iteration, iterations to relax.force_tolerance
# (or where it stalls), peak memory and Ceres' split of the time. Appends one
# row per size to OUT/baseline.csv; the table of docs/performance.md,
# "Baseline: the reference minimiser", comes from it.
#
#   bash benchmarks/studies/measure_baseline.sh [OUT] [GELNET] [SIZES...]
#
# SIZES are LXxLY[:MAX_ITERATIONS], default 64x48 128x96 256x192 (to force
# 1e-6) and 512x384:300 1024x768:300 (capped). The uncapped 256x192 run takes
# tens of minutes on a 2-core machine.
set -euo pipefail
usage() { sed -n '2,/^set -e/p' "$0" | sed 's/^# \{0,1\}//;/^set -e/d'; }
case ${1:-} in -h|--help) usage; exit 0 ;; -*) echo "$(basename "$0"): unknown option $1" >&2; usage >&2; exit 2 ;; esac
out=${1:-results/baseline}
gelnet=${2:-build/gelnet}
shift $(( $# > 2 ? 2 : $# )) || true
sizes=("$@")
[ ${#sizes[@]} -gt 0 ] || sizes=(64x48 128x96 256x192 512x384:300 1024x768:300)
config=$(cd "$(dirname "$0")/../.." && pwd)/config/default.yaml
mkdir -p "$out"
csv="$out/baseline.csv"
[ -f "$csv" ] || echo "lx,ly,springs,threads,lbfgs_rank,iterations,evaluations,max_force,converged,termination,wall_seconds,ms_per_iteration,build_seconds,preprocessor_seconds,evaluation_seconds,line_search_seconds,minimizer_other_seconds,peak_rss_mb" > "$csv"
for spec in "${sizes[@]}"; do
  size=${spec%%:*}; cap=200000
  [[ $spec == *:* ]] && cap=${spec##*:}
  lx=${size%x*}; ly=${size#*x}
  dir="$out/$size"
  echo "== $size (max_iterations $cap)"
  /usr/bin/time -v "$gelnet" run "$config" --out "$dir" --overwrite -q \
    --set name=baseline --set network.lx="$lx" --set network.ly="$ly" \
    --set "network.vacancy_concentrations=[0.0]" --set network.realizations=1 \
    --set relax.max_iterations="$cap" --set output.network=false \
    > "$dir.log" 2> "$dir.time"
  rss_kb=$(awk '/Maximum resident/ {print $NF}' "$dir.time")
  /usr/bin/python3 - "$dir/c0.000/r000/summary.yaml" "$rss_kb" >> "$csv" <<'PY'
import sys
import yaml
# Every value as the text written (yaml.BaseLoader), so the CSV repeats it.
with open(sys.argv[1]) as f:
    summary = yaml.load(f, Loader=yaml.BaseLoader)
nested = summary["timing"]
it = int(summary["iterations"])
wall = float(summary["wall_seconds"])
row = [summary["lx"], summary["ly"], summary["springs"], summary["threads"],
       summary["lbfgs_rank"], it, summary["evaluations"], summary["max_force"],
       summary["converged"], summary["termination"], "%.2f" % wall,
       "%.3f" % (1e3 * wall / max(it, 1)), nested["network_build_seconds"],
       nested["preprocessor_seconds"], nested["evaluation_seconds"],
       nested["line_search_seconds"], nested["minimizer_other_seconds"],
       "%.0f" % (int(sys.argv[2]) / 1024)]
print(",".join(str(x) for x in row))
PY
  tail -1 "$csv"
done
