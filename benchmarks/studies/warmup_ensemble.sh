#!/usr/bin/env bash
# Paired energies of preconditioned_lbfgs against plain L-BFGS, with and
# without a plain warm-up (docs/minimizers.md, "Preconditioned minima and the plain warm-up"):
# relaxes the same REALIZATIONS networks of config/default.yaml (c = 0 and
# 0.3) at one size with fused_lbfgs (the reference; plain L-BFGS, the same
# minima as lbfgs to 0.03%) and with preconditioned_lbfgs for each
# warm-up given (relax.preconditioned_warmup_iterations and
# preconditioned_vacancy_warmup_iterations both), then compares them network
# by network (benchmarks/studies/paired_energies.py) into OUT/paired_energies.csv.
#
#   bash benchmarks/studies/warmup_ensemble.sh OUT LXxLY [WARMUP ...]
#   e.g. bash benchmarks/studies/warmup_ensemble.sh /tmp/warmup64 64x48 0 30 100 300 1000
#
# Env: REALIZATIONS (8), GELNET (build/gelnet), MAX_WALL per network (300 s).
# One thread per run. The reference at 128 x 96 takes about 25 minutes.
set -euo pipefail
usage() { sed -n '2,/^set -e/p' "$0" | sed 's/^# \{0,1\}//;/^set -e/d'; }
case ${1:-} in -h|--help) usage; exit 0 ;; -*) echo "$(basename "$0"): unknown option $1" >&2; usage >&2; exit 2 ;; esac
[ $# -ge 2 ] || { usage >&2; exit 2; }
out=$1
size=$2
shift 2
warmups=("$@")
[ ${#warmups[@]} -gt 0 ] || warmups=(0 300 1000)
root=$(cd "$(dirname "$0")/../.." && pwd)
gelnet=${GELNET:-$root/build/gelnet}
lx=${size%x*}
ly=${size#*x}
mkdir -p "$out"
run() {
  local name=$1
  shift
  local sets=()
  for s in "$@"; do sets+=(--set "$s"); done
  echo "== $name"
  "$gelnet" run "$root/config/default.yaml" --out "$out/$name" --overwrite -q \
    --set network.lx="$lx" --set network.ly="$ly" \
    --set network.realizations="${REALIZATIONS:-8}" --set relax.threads=1 \
    --set relax.max_wall_seconds="${MAX_WALL:-300}" \
    --set analysis.enabled=false --set output.network=false "${sets[@]}" \
    > "$out/$name.log" 2>&1
}
run fused_lbfgs relax.minimizer=fused_lbfgs
names=()
for w in "${warmups[@]}"; do
  run "warmup_$w" relax.minimizer=preconditioned_lbfgs \
    relax.preconditioned_warmup_iterations="$w" \
    relax.preconditioned_vacancy_warmup_iterations="$w"
  names+=("$out/warmup_$w")
done
/usr/bin/python3 "$root/benchmarks/studies/paired_energies.py" "$out/fused_lbfgs" \
  "${names[@]}" --csv "$out/paired_energies.csv"
