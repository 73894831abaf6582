#!/usr/bin/env bash
# The protocol question (docs/reproduction.md, "Which minimum"): relaxes the
# paired networks of benchmarks/studies/paired_vacancies.sh (config/default.yaml's seed,
# one size, REALIZATIONS networks at each of CONCENTRATIONS) with the paper's
# protocol (paper_lbfgs, at most 3e4 evaluations) and with the same
# Liu-Nocedal L-BFGS run to convergence (paper_max_evaluations 0), analysis
# on, then writes OUT/protocol_networks.csv (one row per network and run,
# benchmarks/studies/paired_statistics.py) for benchmarks/studies/protocol_table.py.
#
#   bash benchmarks/studies/protocol_study.sh OUT LXxLY [--store]
#
# With data/relax_vacancies/paired_LXxLY_networks.csv present (the same
# networks relaxed by fused_lbfgs and the fast path in issue 12's study),
# benchmarks/studies/protocol_table.py then writes OUT/protocol_table.{csv,md}: all four
# protocols side by side. --store copies the compact results (those tables,
# the per-network CSV, each run's config.yaml, runs.csv, top-level tables and
# ensemble curves) with a PROVENANCE.yaml into
# data/reproduction/protocol/LXxLY/.
#
# Every run is a `gelnet run` that skips finished tasks: rerun to resume.
# Env: REALIZATIONS (16), CONCENTRATIONS (the nine of Table I), GELNET
# (build/gelnet), MAX_WALL per network (900 s), THREADS (1).
set -euo pipefail
usage() { sed -n '2,/^set -e/p' "$0" | sed 's/^# \{0,1\}//;/^set -e/d'; }
case ${1:-} in -h|--help) usage; exit 0 ;; -*) echo "$(basename "$0"): unknown option $1" >&2; usage >&2; exit 2 ;; esac
[ $# -ge 2 ] || { usage >&2; exit 2; }
out=$1
size=$2
store=${3:-}
root=$(cd "$(dirname "$0")/../.." && pwd)
gelnet=${GELNET:-$root/build/gelnet}
lx=${size%x*}
ly=${size#*x}
concentrations=${CONCENTRATIONS:-0,0.1,0.2,0.3,0.4,0.45,0.47,0.49,0.495}
mkdir -p "$out"
start_all=$SECONDS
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
/usr/bin/python3 "$root/benchmarks/studies/paired_statistics.py" "$out/paper_converged" \
  "$out/paper" --gelnet "$gelnet" --networks-csv "$out/protocol_networks.csv" \
  --csv "$out/protocol_paired.csv" > "$out/protocol_paired.txt"
echo "wrote $out/protocol_networks.csv, $out/protocol_paired.csv"
stored_networks=$root/data/relax_vacancies/paired_${size}_networks.csv
if [ -f "$stored_networks" ]; then
  /usr/bin/python3 "$root/benchmarks/studies/protocol_table.py" "$out" "$stored_networks" \
    --csv "$out/protocol_table.csv" --markdown "$out/protocol_table.md" > "$out/protocol_table.txt"
  echo "wrote $out/protocol_table.{csv,md,txt}"
fi
if [ "$store" = --store ]; then
  to=$root/data/reproduction/protocol/$size
  rm -rf "$to.tmp"
  mkdir -p "$to.tmp"
  cp "$out"/protocol_*.csv "$out"/protocol_*.txt "$to.tmp/"
  [ -f "$out/protocol_table.md" ] && cp "$out/protocol_table.md" "$to.tmp/"
  for name in paper paper_converged; do
    (cd "$out/$name" && ls -- *.csv config.yaml && find . -path './c*/ensemble/*.csv') |
      while IFS= read -r file; do
      mkdir -p "$to.tmp/$name/$(dirname "$file")"
      cp "$out/$name/$file" "$to.tmp/$name/$file"
    done
  done
  {
    echo "command: bash benchmarks/studies/protocol_study.sh OUT $size --store"
    echo "env: REALIZATIONS=${REALIZATIONS:-16} CONCENTRATIONS=$concentrations MAX_WALL=${MAX_WALL:-900} THREADS=${THREADS:-1}"
    echo "config: config/default.yaml (seed 12345) with the overrides of the script"
    echo "stored_at_commit: $(git -C "$root" rev-parse HEAD)"
    echo "gelnet: $("$gelnet" --version)"
    echo "stored_utc: $(date -u +%Y-%m-%dT%H:%M:%SZ)"
    echo "machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | sed 's/.*: //'), shared with other jobs"
    echo "this_invocation_seconds: $((SECONDS - start_all))   # 0-few when the runs were done before"
    for name in paper paper_converged; do
      echo "${name}_relaxation_wall_seconds: $(/usr/bin/python3 -c '
import csv, sys
with open(sys.argv[1], newline="") as f:
    print("%.1f" % sum(float(r["wall_seconds"]) for r in csv.DictReader(f)))' "$out/$name/runs.csv")"
    done
    echo "reference_networks: data/relax_vacancies/paired_${size}_networks.csv (fused_lbfgs, floor_0.1_floppy_shift_1e-2 = preconditioned_lbfgs defaults)"
  } > "$to.tmp/PROVENANCE.yaml"
  rm -rf "$to"
  mv "$to.tmp" "$to"
  echo "stored in ${to#$root/}"
fi
