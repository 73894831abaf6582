#!/usr/bin/env bash
# Paired surface statistics of the fast path against plain L-BFGS at every
# Table I concentration (docs/performance.md, "Networks with vacancies"):
# relaxes the same REALIZATIONS networks of config/default.yaml at one size
# with fused_lbfgs (the reference: plain L-BFGS from the lattice start, rank
# 20) and with each VARIANT, analysis on, then compares them network by
# network (benchmarks/studies/paired_statistics.py) into OUT/paired_statistics.csv and
# OUT/paired_networks.csv.
#
#   bash benchmarks/studies/paired_vacancies.sh OUT LXxLY [VARIANT=SETS ...]
#   e.g. bash benchmarks/studies/paired_vacancies.sh /tmp/paired64 64x48 \
#          default=relax.minimizer=preconditioned_lbfgs \
#          nowarmup=relax.minimizer=preconditioned_lbfgs,relax.preconditioned_vacancy_warmup_iterations=0
#
# SETS is a comma list of key=value overrides. Default variant: the code's
# default minimiser with its defaults. Every run is a `gelnet run` that skips
# finished tasks, so an interrupted comparison resumes (with the same binary:
# one with other keys writes another config.yaml and `gelnet run` refuses
# the directory, so then use a new OUT or benchmarks/studies/paired_statistics.py
# directly). Env: REALIZATIONS
# (16), CONCENTRATIONS (the nine of Table I), GELNET (build/gelnet), MAX_WALL
# per network (600 s), SEED (the experiment seed; default the config's,
# 12345), REFERENCE (a stored reference CSV#RUN, e.g.
# data/relax_vacancies/paired_64x48_networks.csv#fused_lbfgs, compared
# against instead of running fused_lbfgs again; it must be of the same seed,
# size and realisations). The reference runs beside the variants (which run
# one after another), one thread each.
set -euo pipefail
usage() { sed -n '2,/^set -e/p' "$0" | sed 's/^# \{0,1\}//;/^set -e/d'; }
case ${1:-} in -h|--help) usage; exit 0 ;; -*) echo "$(basename "$0"): unknown option $1" >&2; usage >&2; exit 2 ;; esac
[ $# -ge 2 ] || { usage >&2; exit 2; }
out=$1
size=$2
shift 2
variants=("$@")
[ ${#variants[@]} -gt 0 ] || variants=(default=relax.minimizer=preconditioned_lbfgs)
root=$(cd "$(dirname "$0")/../.." && pwd)
gelnet=${GELNET:-$root/build/gelnet}
lx=${size%x*}
ly=${size#*x}
concentrations=${CONCENTRATIONS:-0,0.1,0.2,0.3,0.4,0.45,0.47,0.49,0.495}
mkdir -p "$out"
run() {
  local name=$1
  shift
  local sets=()
  for s in "$@"; do sets+=(--set "$s"); done
  echo "== $name ($(date -u +%H:%M:%S))"
  "$gelnet" run "$root/config/default.yaml" --out "$out/$name" -q \
    --set name="paired_$name" --set network.lx="$lx" --set network.ly="$ly" \
    --set "network.vacancy_concentrations=[$concentrations]" \
    --set network.realizations="${REALIZATIONS:-16}" --set relax.threads=1 \
    --set relax.max_iterations=100000000 \
    --set relax.max_wall_seconds="${MAX_WALL:-600}" \
    ${SEED:+--set seed="$SEED"} \
    --set output.network=false "${sets[@]}" >> "$out/$name.log" 2>&1
  echo "== $name done ($(date -u +%H:%M:%S))"
}
names=()
reference=${REFERENCE:-$out/fused_lbfgs}
reference_pid=
if [ -z "${REFERENCE:-}" ]; then
  (
    run fused_lbfgs relax.minimizer=fused_lbfgs
  ) &
  reference_pid=$!
fi
for spec in "${variants[@]}"; do
  name=${spec%%=*}
  IFS=, read -ra sets <<< "${spec#*=}"
  run "$name" "${sets[@]}"
  names+=("$out/$name")
done
[ -z "$reference_pid" ] || wait "$reference_pid"
/usr/bin/python3 "$root/benchmarks/studies/paired_statistics.py" "$reference" \
  "${names[@]}" --gelnet "$gelnet" --csv "$out/paired_statistics.csv" \
  --networks-csv "$out/paired_networks.csv"
