#!/usr/bin/env bash
# Trust-region Newton against the default preconditioned L-BFGS and the
# globally shifted Newton steps on floppy networks (issue 27;
# docs/minimizers.md, "Trust-region Newton on floppy networks";
# docs/performance.md, "Trust-region Newton"): one network per (size,
# concentration, seed), relaxed to max force 1e-6 by each VARIANT of
# benchmarks/studies/measure_vacancies.sh in turn (interleaved, so that the
# variants share the machine's conditions), rows appended to CSV.
#
#   bash benchmarks/studies/newton_tr_study.sh CSV SIZES CONCENTRATIONS SEEDS [VARIANT ...]
#   e.g. THREADS=1 MAX_WALL=600 bash benchmarks/studies/newton_tr_study.sh \
#          data/relax_vacancies/newton_tr_cost.csv 64x48,128x96,256x192 0.3,0.4 1
#
# Default variants: floppy (the default path), newton_trust_region,
# newton_trust_region_refactorize_10, newton. Rows already in CSV are not
# run again (measure_vacancies.sh). Env as measure_vacancies.sh: GELNET,
# THREADS (2), MAX_WALL (1800 s), WORK. At the end it prints, from CSV, per
# variant and concentration the iterations and wall time per size and
# their ratios per doubling of the linear size (where both runs converged).
set -euo pipefail
usage() { sed -n '2,/^set -e/p' "$0" | sed 's/^# \{0,1\}//;/^set -e/d'; }
case ${1:-} in -h|--help) usage; exit 0 ;; -*) echo "$(basename "$0"): unknown option $1" >&2; usage >&2; exit 2 ;; esac
[ $# -ge 4 ] || { usage >&2; exit 2; }
csv=$1
IFS=, read -ra sizes <<< "$2"
IFS=, read -ra concentrations <<< "$3"
seeds=$4
shift 4
variants=("$@")
[ ${#variants[@]} -gt 0 ] || variants=(floppy newton_trust_region newton_trust_region_refactorize_10 newton)
here=$(cd "$(dirname "$0")" && pwd)
for size in "${sizes[@]}"; do
  for c in "${concentrations[@]}"; do
    for variant in "${variants[@]}"; do
      bash "$here/measure_vacancies.sh" "$csv" "$variant" "$size" "$c" "$seeds"
    done
  done
done
/usr/bin/python3 - "$csv" <<'PY'
import collections, csv, sys
rows = list(csv.DictReader(open(sys.argv[1], newline="")))
by = collections.defaultdict(dict)
for r in rows:
    by[(r["variant"], r["vacancy_concentration"], r["seed"])][int(r["lx"])] = r
print("variant,c,seed,lx,converged,iterations,wall_seconds,growth_per_doubling_iterations,growth_per_doubling_wall")
for (v, c, seed), sizes in sorted(by.items()):
    previous = None
    for lx in sorted(sizes):
        r = sizes[lx]
        growth = ("", "")
        if previous and sizes[previous]["converged"] == "true" and r["converged"] == "true" and lx == 2 * previous:
            growth = ("%.2f" % (int(r["iterations"]) / int(sizes[previous]["iterations"])),
                      "%.2f" % (float(r["wall_seconds"]) / float(sizes[previous]["wall_seconds"])))
        print(f"{v},{c},{seed},{lx},{r['converged']},{r['iterations']},{r['wall_seconds']},{growth[0]},{growth[1]}")
        previous = lx
PY
