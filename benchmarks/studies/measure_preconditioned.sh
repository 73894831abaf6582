#!/usr/bin/env bash
# preconditioned_lbfgs and its comparison variants (docs/performance.md,
# "Preconditioned L-BFGS"): relaxes one vacancy-free network per size to max force 1e-6 with
# `gelnet run config/default.yaml --set ...` under /usr/bin/time -v and
# appends one row per (variant, size) to CSV: iterations, wall time,
# factorisations, nnz(L), time in CHOLMOD's factorisations and in the
# triangular solves, peak resident memory.
#
#   bash benchmarks/studies/measure_preconditioned.sh [CSV] [GELNET] [VARIANT:SIZES ...]
#
# VARIANT is one of the names below, SIZES a comma list of LXxLY, e.g.
#   bash benchmarks/studies/measure_preconditioned.sh data/preconditioned.csv build/gelnet \
#     pcl:64x48,128x96,256x192,512x384,1024x768 jacobi:64x48,128x96
# SEED=N sets the experiment seed (default: the config's, 12345); it is the
# last column. Default: every variant at the sizes where it finishes in minutes. Each run
# is capped by relax.max_wall_seconds (MAX_WALL, default 900 s). The
# 1024 x 768 run takes about 5-10 minutes and 3-4 GB; run one at a time.
set -euo pipefail
usage() { sed -n '2,/^set -e/p' "$0" | sed 's/^# \{0,1\}//;/^set -e/d'; }
case ${1:-} in -h|--help) usage; exit 0 ;; -*) echo "$(basename "$0"): unknown option $1" >&2; usage >&2; exit 2 ;; esac
csv=${1:-data/preconditioned_lbfgs_$(date -u +%Y-%m-%d).csv}
gelnet=${2:-build/gelnet}
shift $(( $# > 2 ? 2 : $# )) || true
specs=("$@")
[ ${#specs[@]} -gt 0 ] || specs=(
  pcl:64x48,128x96,256x192,512x384,1024x768
  pcl_double:64x48,128x96,256x192,512x384
  pcl_amd:64x48,128x96,256x192,512x384
  jacobi:64x48,128x96,256x192
  newton:64x48,128x96
  fused_lbfgs:64x48,128x96)
max_wall=${MAX_WALL:-900}
root=$(cd "$(dirname "$0")/../.." && pwd)
config=$root/config/default.yaml
work=${WORK:-/tmp/gelnet_measure_preconditioned}
mkdir -p "$work" "$(dirname "$csv")"
[ -f "$csv" ] || echo "variant,lx,ly,springs,minimizer,converged,iterations,evaluations,wall_seconds,ms_per_iteration,factorizations,factor_nonzeros,factorization_seconds,solve_seconds,max_force,energy_per_spring,peak_rss_mb,seed" > "$csv"

variant_sets() {
  case $1 in
    pcl) echo "relax.minimizer=preconditioned_lbfgs" ;;
    pcl_double) echo "relax.minimizer=preconditioned_lbfgs relax.factor_precision=double" ;;
    pcl_amd) echo "relax.minimizer=preconditioned_lbfgs relax.factor_ordering=amd" ;;
    pcl_half) echo "relax.minimizer=preconditioned_lbfgs relax.factor_precision=half" ;;
    pcl_single) echo "relax.minimizer=preconditioned_lbfgs relax.factor_precision=single" ;;
    pcl_warmup300) echo "relax.minimizer=preconditioned_lbfgs relax.preconditioned_warmup_iterations=300" ;;
    # Plain L-BFGS until max force 1e-2, then preconditioned (issue 27, the
    # c = 0 question).
    pcl_warmup_force_1e-2) echo "relax.minimizer=preconditioned_lbfgs relax.preconditioned_warmup_force=1e-2 relax.preconditioned_warmup_iterations=0" ;;
    pcl_rank20) echo "relax.minimizer=preconditioned_lbfgs relax.preconditioned_lbfgs_rank=20" ;;
    pcl_openblas) echo "relax.minimizer=preconditioned_lbfgs" ;;
    pcl_1thread) echo "relax.minimizer=preconditioned_lbfgs relax.threads=1" ;;
    pcl_nostall) echo "relax.minimizer=preconditioned_lbfgs relax.refresh_stall_iterations=0" ;;
    pcl_stall300) echo "relax.minimizer=preconditioned_lbfgs relax.refresh_stall_iterations=300" ;;
    pcl_norefresh) echo "relax.minimizer=preconditioned_lbfgs relax.refresh_forces=[0] relax.refresh_stall_iterations=0" ;;
    jacobi) echo "relax.minimizer=preconditioned_lbfgs relax.preconditioner=jacobi" ;;
    newton) echo "relax.minimizer=newton" ;;
    fused_lbfgs) echo "relax.minimizer=fused_lbfgs" ;;
    *) echo "unknown variant $1" >&2; exit 2 ;;
  esac
}

for spec in "${specs[@]}"; do
  variant=${spec%%:*}
  sets=()
  for s in $(variant_sets "$variant") ${EXTRA_SETS:-}; do sets+=(--set "$s"); done
  IFS=, read -ra sizes <<< "${spec#*:}"
  for size in "${sizes[@]}"; do
    lx=${size%x*}; ly=${size#*x}
    dir="$work/${variant}_$size"
    [ -n "${SEED:-}" ] && dir="${dir}_seed$SEED"
    echo "== $variant $size ${SEED:+seed $SEED}"
    # pcl_openblas: CHOLMOD's BLAS from OpenBLAS (libopenblas0-pthread)
    # whatever Debian's alternatives point libblas.so.3 to. Preloaded: a
    # library path alone is not enough, because ATLAS's libf77blas (which
    # Ceres pulls in) would still provide dgemm_, dsyrk_ and dtrsm_.
    preload=""
    [ "$variant" = pcl_openblas ] && preload=/usr/lib/x86_64-linux-gnu/openblas-pthread/libopenblas.so.0
    LD_PRELOAD=$preload \
    /usr/bin/time -v nice "$gelnet" run "$config" --out "$dir" --overwrite -q \
      --set name=measure_preconditioned --set network.lx="$lx" --set network.ly="$ly" \
      --set "network.vacancy_concentrations=[0.0]" --set network.realizations=1 \
      --set relax.max_iterations=10000000 --set relax.max_wall_seconds="$max_wall" \
      --set analysis.enabled=false --set output.network=false \
      ${SEED:+--set seed=$SEED} "${sets[@]}" \
      > "$dir.log" 2> "$dir.time" || true
    rss_kb=$(awk '/Maximum resident/ {print $NF}' "$dir.time")
    /usr/bin/python3 - "$variant" "$dir/c0.000/r000/summary.yaml" "$rss_kb" >> "$csv" <<'PY'
import sys
import yaml
# Every value as the text written (yaml.BaseLoader), so the CSV repeats it.
with open(sys.argv[2]) as f:
    summary = yaml.load(f, Loader=yaml.BaseLoader)
nested = summary.get("preconditioner") or {}
# The preconditioner's work is the summary's 'preconditioner' map (nested).
def work(key):
    return nested.get(key, "")
it = int(summary["iterations"])
wall = float(summary["wall_seconds"])
row = [sys.argv[1], summary["lx"], summary["ly"], summary["springs"],
       summary["minimizer"], summary["converged"], it, summary["evaluations"],
       "%.2f" % wall, "%.2f" % (1e3 * wall / max(it, 1)),
       work("factorizations"), work("factor_nonzeros"),
       "%.2f" % float(work("factorization_seconds") or 0),
       "%.2f" % float(work("solve_seconds") or 0),
       summary["max_force"], summary["energy_per_spring"],
       "%.0f" % (int(sys.argv[3]) / 1024), summary["experiment_seed"]]
print(",".join(str(x) for x in row))
PY
    tail -1 "$csv"
  done
done
