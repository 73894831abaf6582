#!/usr/bin/env bash
# Relaxation cost against vacancy concentration and size (docs/performance.md,
# "Networks with vacancies"): relaxes one network per (size, concentration,
# seed) with `gelnet run config/default.yaml --set ...` under /usr/bin/time -v
# to max force 1e-6 and appends one row per run to CSV: the network (vacancies,
# discarded nodes, free nodes, springs), iterations, warm-up iterations, wall
# time, factorisations, nnz(L), the time in factorisations and triangular
# solves, final max force and energy, peak resident memory, threads, commit.
#
#   bash benchmarks/studies/measure_vacancies.sh CSV VARIANT SIZES CONCENTRATIONS SEEDS
#   e.g. bash benchmarks/studies/measure_vacancies.sh data/relax_vacancies/after.csv \
#          default 128x96,256x192 0,0.1,0.2,0.3,0.4,0.45,0.47,0.49,0.495 1,2,3
#
# VARIANT names the settings (below); EXTRA_SETS="key=value ..." adds more.
# A row whose (variant, size, concentration, seed) is already in CSV is not
# run again, so an interrupted sweep resumes. Env: GELNET (build/gelnet),
# THREADS (relax.threads, 2), MAX_WALL (relax.max_wall_seconds, 1800 s; a
# run stopped by it is recorded with converged false), WORK (scratch
# directory, /tmp/gelnet_measure_vacancies).
set -euo pipefail
usage() { sed -n '2,/^set -e/p' "$0" | sed 's/^# \{0,1\}//;/^set -e/d'; }
case ${1:-} in -h|--help) usage; exit 0 ;; -*) echo "$(basename "$0"): unknown option $1" >&2; usage >&2; exit 2 ;; esac
[ $# -ge 5 ] || { usage >&2; exit 2; }
csv=$1
variant=$2
IFS=, read -ra sizes <<< "$3"
IFS=, read -ra concentrations <<< "$4"
IFS=, read -ra seeds <<< "$5"
root=$(cd "$(dirname "$0")/../.." && pwd)
gelnet=${GELNET:-$root/build/gelnet}
threads=${THREADS:-2}
max_wall=${MAX_WALL:-1800}
work=${WORK:-/tmp/gelnet_measure_vacancies}
mkdir -p "$work" "$(dirname "$csv")"
header="variant,lx,ly,vacancy_concentration,seed,vacancies,discarded_nodes,free_nodes,springs,minimizer,converged,termination,iterations,warmup_iterations,evaluations,wall_seconds,ms_per_iteration,factorizations,factor_nonzeros,factorization_seconds,solve_seconds,max_force,energy_per_spring,peak_rss_mb,threads,gelnet_commit"
[ -f "$csv" ] || echo "$header" > "$csv"

variant_sets() {
  case $1 in
    # The code's defaults.
    default) echo "relax.minimizer=preconditioned_lbfgs" ;;
    # A uniform diagonal shift of 1e-2 of the mean diagonal on networks with
    # vacancies, no floor: the defaults of commit c12c304, and again the
    # defaults since 548e192 (commit c8429f9 had the floor as default).
    before) echo "relax.minimizer=preconditioned_lbfgs relax.preconditioner_vacancy_shift=1e-2 relax.preconditioner_vacancy_transverse_stiffness=0" ;;
    fused_lbfgs) echo "relax.minimizer=fused_lbfgs" ;;
    lbfgs) echo "relax.minimizer=lbfgs" ;;
    # The transverse-stiffness floor with a negligible shift: fast, but its
    # minima differ from plain L-BFGS's (docs/performance.md).
    floor) echo "relax.minimizer=preconditioned_lbfgs relax.preconditioner_vacancy_shift=1e-6 relax.preconditioner_vacancy_transverse_stiffness=0.1" ;;
    # The shift 1e-2 on the nodes the pebble game finds floppy only, the
    # floor everywhere.
    floppy) echo "relax.minimizer=preconditioned_lbfgs relax.preconditioner_vacancy_shift=1e-2 relax.preconditioner_vacancy_transverse_stiffness=0.1 relax.preconditioner_vacancy_shift_scope=floppy" ;;
    # The floppy shift after plain L-BFGS (fused_lbfgs, rank 20) to max force
    # 1e-3 or 1e-4: the cheapest settings whose minima approach plain
    # L-BFGS's at c = 0.3-0.4 (docs/notes/2026-12-17-protocols-and-the-references-drift.md).
    floppy_warmup_1e-3) echo "relax.minimizer=preconditioned_lbfgs relax.preconditioned_vacancy_warmup_iterations=0 relax.preconditioned_warmup_force=1e-3" ;;
    floppy_warmup_1e-4) echo "relax.minimizer=preconditioned_lbfgs relax.preconditioned_vacancy_warmup_iterations=0 relax.preconditioned_warmup_force=1e-4" ;;
    gradient_flow) echo "relax.minimizer=gradient_flow" ;;
    # The floppy shift raised to 1e-1: agrees with plain L-BFGS about as
    # well as plain L-BFGS of rank 10 does
    # (docs/notes/2026-12-18-larger-floppy-shift.md).
    floppy_shift_1e-1) echo "relax.minimizer=preconditioned_lbfgs relax.preconditioner_vacancy_shift=1e-1" ;;
    # Trust-region Newton with the exact spring Hessian (Steihaug-Toint CG
    # preconditioned by the clipped-Hessian factor), its defaults; with the
    # factor refreshed every 10 accepted steps; and the globally shifted
    # Newton steps, on the same networks (issue 27,
    # benchmarks/studies/newton_tr_study.sh).
    newton_trust_region) echo "relax.minimizer=newton_trust_region" ;;
    newton_trust_region_refactorize_10) echo "relax.minimizer=newton_trust_region relax.newton_tr_refactorize_every=10" ;;
    newton) echo "relax.minimizer=newton" ;;
    custom) echo "" ;;
    *) echo "unknown variant $1" >&2; exit 2 ;;
  esac
}
sets=()
for s in $(variant_sets "$variant") ${EXTRA_SETS:-}; do sets+=(--set "$s"); done

for size in "${sizes[@]}"; do
  lx=${size%x*}; ly=${size#*x}
  for c in "${concentrations[@]}"; do
    for seed in "${seeds[@]}"; do
      key="$variant,$lx,$ly,$c,$seed"
      if [ -f "$csv" ] && /usr/bin/python3 -c '
import csv, sys
variant, lx, ly, c, seed = sys.argv[2:]
with open(sys.argv[1], newline="") as f:
    rows = list(csv.reader(f))[1:]
sys.exit(0 if any(r[:5] and (r[0], r[1], r[2], r[4]) == (variant, lx, ly, seed) and float(r[3]) == float(c)
                  for r in rows) else 1)' "$csv" "$variant" "$lx" "$ly" "$c" "$seed"; then
        echo "== $key: already in $csv"
        continue
      fi
      dir="$work/${variant}_${size}_c${c}_seed$seed"
      echo "== $key ($(date -u +%H:%M:%S))"
      /usr/bin/time -v "$gelnet" run "$root/config/default.yaml" --out "$dir" --overwrite -q \
        --set name=measure_vacancies --set network.lx="$lx" --set network.ly="$ly" \
        --set "network.vacancy_concentrations=[$c]" --set network.realizations=1 \
        --set seed="$seed" --set relax.threads="$threads" \
        --set relax.max_iterations=100000000 --set relax.max_wall_seconds="$max_wall" \
        --set analysis.enabled=false --set output.network=false "${sets[@]}" \
        > "$dir.log" 2> "$dir.time" || true
      rss_kb=$(awk '/Maximum resident/ {print $NF}' "$dir.time")
      summary=$(ls "$dir"/c*/r000/summary.yaml)
      /usr/bin/python3 - "$variant" "$summary" "$rss_kb" >> "$csv" <<'PY'
import sys
import yaml
# Every value as the text written (yaml.BaseLoader), so the CSV repeats it.
with open(sys.argv[2]) as f:
    summary = yaml.load(f, Loader=yaml.BaseLoader)
nested = summary.get("preconditioner") or {}
def work(key):
    return nested.get(key, "")
it = int(summary["iterations"])
wall = float(summary["wall_seconds"])
row = [sys.argv[1], summary["lx"], summary["ly"],
       "%g" % float(summary["vacancy_concentration"]),
       summary["experiment_seed"], summary["vacancies"],
       summary["discarded_nodes"], summary["free_nodes"], summary["springs"],
       summary["minimizer"], summary["converged"], summary["termination"], it,
       work("warmup_iterations") or 0, summary["evaluations"],
       "%.2f" % wall, "%.2f" % (1e3 * wall / max(it, 1)),
       work("factorizations") or 0, work("factor_nonzeros") or 0,
       "%.2f" % float(work("factorization_seconds") or 0),
       "%.2f" % float(work("solve_seconds") or 0),
       summary["max_force"], summary["energy_per_spring"],
       "%.0f" % (int(sys.argv[3]) / 1024), summary["threads"],
       summary["gelnet_commit"]]
print(",".join(str(x) for x in row))
PY
      tail -1 "$csv"
    done
  done
done
