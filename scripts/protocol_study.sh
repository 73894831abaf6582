#!/usr/bin/env bash
# The protocol question (docs/reproduction.md, "Which minimum"): relaxes the
# paired networks of scripts/paired_vacancies.sh (config/default.yaml's seed,
# one size, REALIZATIONS networks at each of CONCENTRATIONS) with the paper's
# protocol (paper_lbfgs, at most 3e4 evaluations) and with the same
# Liu-Nocedal L-BFGS run to convergence (paper_max_evaluations 0), analysis
# on, then writes OUT/protocol_networks.csv (one row per network and run,
# scripts/paired_statistics.py) for scripts/protocol_table.py.
#
#   bash scripts/protocol_study.sh OUT LXxLY
#
# Every run is a `gelnet run` that skips finished tasks: rerun to resume.
# Env: REALIZATIONS (16), CONCENTRATIONS (the nine of Table I), GELNET
# (build/gelnet), MAX_WALL per network (900 s), THREADS (1).
set -euo pipefail
out=$1
size=$2
root=$(cd "$(dirname "$0")/.." && pwd)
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
  local start=$SECONDS
  "$gelnet" run "$root/config/default.yaml" --out "$out/$name" -q \
    --set name="paired_$name" --set network.lx="$lx" --set network.ly="$ly" \
    --set "network.vacancy_concentrations=[$concentrations]" \
    --set network.realizations="${REALIZATIONS:-16}" \
    --set relax.threads="${THREADS:-1}" \
    --set relax.max_iterations=100000000 \
    --set relax.max_wall_seconds="${MAX_WALL:-900}" \
    --set output.network=false "${sets[@]}" >> "$out/$name.log" 2>&1
  echo "== $name done ($(date -u +%H:%M:%S), $((SECONDS - start)) s)"
}
run paper relax.minimizer=paper_lbfgs
run paper_converged relax.minimizer=paper_lbfgs relax.paper_max_evaluations=0
/usr/bin/python3 "$root/scripts/paired_statistics.py" "$out/paper_converged" \
  "$out/paper" --gelnet "$gelnet" --networks-csv "$out/protocol_networks.csv" \
  --csv "$out/protocol_paired.csv" > "$out/protocol_paired.txt"
echo "wrote $out/protocol_networks.csv, $out/protocol_paired.csv"
