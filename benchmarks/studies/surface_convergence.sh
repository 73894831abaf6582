#!/usr/bin/env bash
# How the surface statistics converge compared with the max force
# (docs/notes/2026-12-17-surface-convergence.md):
# relaxes one network of config/default.yaml with relax.max_iterations = N
# for each N given (the trajectory is deterministic, so each run is the first
# N iterations of the same relaxation), analyses each, and writes per N the
# max force, energy, H_q at 2^-3.5, w_sat, C_sat^(1/q), and the largest and
# root-mean-square difference of the surface heights from the converged run,
# to OUT/surface_convergence.csv.
#
#   bash benchmarks/studies/surface_convergence.sh OUT LXxLY C SEED N [N ...]
#   e.g. bash benchmarks/studies/surface_convergence.sh /tmp/sc 256x192 0.3 1 \
#          100 300 1000 2000
#
# The converged run (max_iterations unlimited) is added. EXTRA_SETS adds
# key=value overrides (e.g. relax.minimizer=fused_lbfgs). Env: GELNET,
# THREADS (1).
set -euo pipefail
usage() { sed -n '2,/^set -e/p' "$0" | sed 's/^# \{0,1\}//;/^set -e/d'; }
case ${1:-} in -h|--help) usage; exit 0 ;; -*) echo "$(basename "$0"): unknown option $1" >&2; usage >&2; exit 2 ;; esac
[ $# -ge 5 ] || { usage >&2; exit 2; }
out=$1
size=$2
c=$3
seed=$4
shift 4
counts=("$@")
root=$(cd "$(dirname "$0")/../.." && pwd)
gelnet=${GELNET:-$root/build/gelnet}
lx=${size%x*}
ly=${size#*x}
mkdir -p "$out"
extra=()
for s in ${EXTRA_SETS:-}; do extra+=(--set "$s"); done
for n in "${counts[@]}" converged; do
  dir="$out/n_$n"
  [ -f "$dir/saturation.csv" ] && continue
  limit=$n
  [ "$n" = converged ] && limit=100000000
  echo "== N = $n ($(date -u +%H:%M:%S))"
  "$gelnet" run "$root/config/default.yaml" --out "$dir" --overwrite -q \
    --set name=surface_convergence --set network.lx="$lx" --set network.ly="$ly" \
    --set "network.vacancy_concentrations=[$c]" --set network.realizations=1 \
    --set seed="$seed" --set relax.threads="${THREADS:-1}" \
    --set relax.minimizer=preconditioned_lbfgs \
    --set relax.max_iterations="$limit" --set relax.max_wall_seconds=100000 \
    --set output.network=false "${extra[@]}" > "$dir.log" 2>&1
done
/usr/bin/python3 - "$out" "${counts[@]}" <<'PY'
import csv, glob, math, os, sys
import yaml
out, counts = sys.argv[1], sys.argv[2:] + ["converged"]

def rows(path):
    with open(path) as f:
        return list(csv.DictReader(f))

def summary(directory):
    # Every value as the text written (yaml.BaseLoader), so the CSV repeats it.
    with open(glob.glob(os.path.join(directory, "c*", "r000", "summary.yaml"))[0]) as f:
        return yaml.load(f, Loader=yaml.BaseLoader)

final = {float(r["x"]): float(r["h"]) for r in
         rows(glob.glob(os.path.join(out, "n_converged", "c*", "r000", "surface.csv"))[0])}
table = []
for n in counts:
    d = os.path.join(out, "n_" + n)
    s = summary(d)
    realisation = glob.glob(os.path.join(d, "c*", "r000"))[0]
    hurst = rows(os.path.join(realisation, "hurst.csv"))
    h = min(hurst, key=lambda r: abs(math.log(float(r["L"]) / 2 ** -3.5)))
    sat = rows(os.path.join(d, "saturation.csv"))[0]
    surface = {float(r["x"]): float(r["h"]) for r in rows(os.path.join(realisation, "surface.csv"))}
    diffs = [surface[x] - final[x] for x in final]
    row = {"iterations": s["iterations"], "max_force": s["max_force"],
           "energy_per_spring": s["energy_per_spring"],
           "surface_max_difference": "%.3e" % max(abs(v) for v in diffs),
           "surface_rms_difference": "%.3e" % math.sqrt(sum(v * v for v in diffs) / len(diffs)),
           "w_sat": sat["w_sat"]}
    row.update({k: v for k, v in h.items() if k.startswith("H_")})
    row.update({k: v for k, v in sat.items() if k.startswith("Csat_")})
    row.update({"lx": s["lx"], "ly": s["ly"], "vacancy_concentration": s["vacancy_concentration"],
                "seed": s["experiment_seed"], "minimizer": s["minimizer"],
                "gelnet_commit": s["gelnet_commit"][:12]})
    table.append(row)
with open(os.path.join(out, "surface_convergence.csv"), "w", newline="") as f:
    w = csv.DictWriter(f, fieldnames=list(table[0]))
    w.writeheader()
    w.writerows(table)
for r in table:
    print(f"{r['iterations']:>7} max force {float(r['max_force']):.2e}  H_2 {float(r['H_2']):.4f}  "
          f"w_sat {float(r['w_sat']):.4f}  surface max |dh| {r['surface_max_difference']}")
PY
