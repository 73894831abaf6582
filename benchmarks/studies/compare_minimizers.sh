#!/usr/bin/env bash
# End-to-end comparison of every minimiser on the same networks, at several
# sizes: runs `gelnet compare` per size (c = 0, one realisation, force 1e-6,
# each run capped at MAX_SECONDS of wall time) and collects the rows into
# OUT/minimizers.csv. The table of docs/minimizers.md, "One network per
# size", comes from it.
#
#   bash benchmarks/studies/compare_minimizers.sh [OUT] [MAX_SECONDS] [SIZES...]
#
# SIZES default: 64x48 128x96 256x192 512x384. MINIMIZERS (environment,
# comma-separated) restricts the minimisers; a size written as
# 256x192:lbfgs,fused_lbfgs restricts them for that size only.
set -euo pipefail
usage() { sed -n '2,/^set -e/p' "$0" | sed 's/^# \{0,1\}//;/^set -e/d'; }
case ${1:-} in -h|--help) usage; exit 0 ;; -*) echo "$(basename "$0"): unknown option $1" >&2; usage >&2; exit 2 ;; esac
out=${1:-results/minimizers}
cap=${2:-600}
shift $(( $# > 2 ? 2 : $# )) || true
sizes=("$@")
[ ${#sizes[@]} -gt 0 ] || sizes=(64x48 128x96 256x192 512x384)
root=$(cd "$(dirname "$0")/../.." && pwd)
gelnet=${GELNET:-$root/build/gelnet}
mkdir -p "$out"
table="$out/minimizers.csv"
rm -f "$table"
for entry in "${sizes[@]}"; do
  size=${entry%%:*}
  only=${MINIMIZERS:-}
  [ "$entry" = "$size" ] || only=${entry#*:}
  lx=${size%x*}; ly=${size#*x}
  select=()
  [ -z "$only" ] || select=(--minimizers "$only")
  echo "== $size"
  "$gelnet" compare "$root/config/default.yaml" --out "$out/$size" \
    --set name="compare_$size" --set network.lx="$lx" --set network.ly="$ly" \
    --set "network.vacancy_concentrations=[0.0]" --set network.realizations=1 \
    --set relax.max_iterations=10000000 --set relax.max_wall_seconds="$cap" \
    --set output.network=false "${select[@]}" | tail -10
  # comparison.csv's rows with lx and ly in front (the header once).
  /usr/bin/python3 -c '
import csv, os, sys
source, table, lx, ly = sys.argv[1:]
with open(source, newline="") as f:
    rows = list(csv.reader(f))
new = not os.path.exists(table)
with open(table, "a", newline="") as f:
    writer = csv.writer(f, lineterminator="\n")
    if new:
        writer.writerow(["lx", "ly"] + rows[0])
    writer.writerows([lx, ly] + row for row in rows[1:])' "$out/$size/comparison.csv" "$table" "$lx" "$ly"
done
echo "written $table"
