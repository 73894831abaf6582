#!/usr/bin/env bash
# Reproduces the comparison with the paper's Table I and bulk R(L) written in
# docs/paper_checks.md and stored in data/paper_check/.
# About 30 minutes on a 2-core machine, half of it for three networks at the
# paper's size, 1024 x 768 (PAPER_SIZE=0 skips those).
#
#   bash benchmarks/studies/paper_check.sh [OUT] [GELNET]
set -euo pipefail
usage() { sed -n '2,/^set -e/p' "$0" | sed 's/^# \{0,1\}//;/^set -e/d'; }
case ${1:-} in -h|--help) usage; exit 0 ;; -*) echo "$(basename "$0"): unknown option $1" >&2; usage >&2; exit 2 ;; esac
out=${1:-results/paper_check}
g=${2:-build/gelnet}
config=$(cd "$(dirname "$0")/../.." && pwd)/config/default.yaml
zero="network.vacancy_concentrations=[0.0]"
"$g" run "$config" -q --out "$out/64x48_c0_8real" --set name=p1 --set network.realizations=8 --set "$zero" --set output.network=false
"$g" run "$config" -q --out "$out/64x48_c0_8real_500iter" --set name=p2 --set network.realizations=8 --set "$zero" --set relax.max_iterations=500 --set output.network=false
"$g" run "$config" -q --out "$out/128x96_c0_4real" --set name=p3 --set network.lx=128 --set network.ly=96 --set network.realizations=4 --set "$zero"
if [ "${PAPER_SIZE:-1}" = 1 ]; then
  "$g" run "$config" -q --out "$out/1024x768_c0_3real" --set name=p5 --set network.lx=1024 --set network.ly=768 --set network.realizations=3 --set "$zero" --set relax.minimizer=preconditioned_lbfgs --set relax.max_iterations=1000000 --set output.network=false
fi
"$g" run "$config" -q --out "$out/64x48_c040_2real" --set name=p4 --set "network.vacancy_concentrations=[0.0,0.4]"
for threshold in 0.05 0.25; do
  "$g" analyze "$out/64x48_c040_2real" --out "$out/64x48_c040_2real_nojumps_$threshold" \
    --set analysis.remove_jumps_threshold=$threshold
done
"$g" synthetic --out "$out/synthetic" --q 0.5,1,2,4
for d in "$out"/*/; do echo "== $d"; cat "$d/hurst_table.csv" 2>/dev/null || true; done
