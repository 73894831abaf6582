#!/usr/bin/env bash
# Runs the paper's studies (docs/reproduction.md) and draws their figures.
#
#   bash scripts/reproduce.sh [--reduced] [--out DIR] [--store] [--no-run] [--jobs N] STUDY ...
#
# STUDY is one or more of
#   table1     Table I and Figs. 1, 5, 6, 7, 9, 10: config/paper/table1.yaml
#   sizes      Fig. 3: config/paper/sizes/*.yaml, one run per system size
#   bulk       Figs. 2 and 4: config/paper/bulk.yaml
#   synthetic  Fig. 8(a): `gelnet synthetic` with config/paper/synthetic.yaml
#   nojumps    Fig. 8(b): table1's networks re-analysed with the surface's
#              jumps spliced out (analysis.remove_jumps_threshold = 0.05)
#   layers     the layer profile at the paper's depth: config/paper/layers.yaml
#              (256 x 768, c = 0) by the paper's protocol (layers/paper) and
#              relaxed to convergence by preconditioned_lbfgs (layers/converged);
#              the same for --reduced
#   converged  table1's networks relaxed to convergence by preconditioned_lbfgs
#              (the fast path), for paired comparison with the paper's protocol
#              (into table1_converged/; not part of all)
#   all        all of the above but converged, in this order
# --reduced takes the *_reduced configs (Table I at 256 x 192 instead of
# 1024 x 768, the sizes divided by 4, the bulk at 512 x 384: about 2.5 hours
# on 2 cores in all) and writes to
# results/paper_reduced/ (default: results/paper/). Every study resumes: a
# network with a summary.yaml is not relaxed again, so rerun the same command
# after an interruption. Then scripts/figures.py draws every figure the
# results support into DIR/figures/.
#
# --store copies the compact results of each study, complete or as far as
# it got, into data/reproduction/<paper|reduced>/STUDY/ (tables, runs.csv,
# config.yaml, every network's summary.yaml and small curves (hurst.csv,
# correlation.csv, width.csv, profile.csv, bulk.csv; not surface.csv,
# trace.csv, network.h5), the ensemble curves, the figures, and for the reduced
# Table I the network.h5 and surface.csv of the first realisation at the
# concentrations nearest 0, 0.4 and 0.495 for Figs. 1 and 2) with a
# PROVENANCE.yaml:
# command, commit, date, machine, the wall time of the relaxations. That
# directory is written only by this command.
#
# --no-run skips the relaxations: with --store, it stores a study as far as
# an earlier (perhaps interrupted) run got.
#
# --jobs N runs each study's networks N at a time (`gelnet run --jobs N`,
# relax.threads = cores / N each; docs/campaigns.md). The paper-size configs
# write checkpoints every 300 s, so an interrupted network continues where
# it stopped when the same command is run again.
#
# Env: GELNET (build/gelnet), PYTHON (/usr/bin/python3).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
gelnet=${GELNET:-$root/build/gelnet}
python=${PYTHON:-/usr/bin/python3}
reduced=0
jobs=0
store=0
run=1
out=""
studies=()
while [ $# -gt 0 ]; do
  case $1 in
    --reduced) reduced=1 ;;
    --store) store=1 ;;
    --no-run) run=0 ;;
    --out) out=$2; shift ;;
    --jobs) jobs=$2; shift ;;
    -h|--help) sed -n '2,/^set -e/p' "$0" | sed 's/^# \{0,1\}//;/^set -e/d'; exit 0 ;;
    table1|sizes|bulk|synthetic|nojumps|layers|converged) studies+=("$1") ;;
    all) studies+=(table1 sizes bulk synthetic nojumps layers) ;;
    *) echo "reproduce.sh: unknown argument '$1' (studies: table1 sizes bulk synthetic nojumps layers converged all; options: --reduced --out DIR --store --no-run --jobs N)" >&2; exit 2 ;;
  esac
  shift
done
[ ${#studies[@]} -gt 0 ] || { echo "reproduce.sh: name a study (table1 sizes bulk synthetic nojumps layers all); --help" >&2; exit 2; }
if [ ! -x "$gelnet" ]; then
  echo "reproduce.sh: no gelnet binary at $gelnet; build it first (bash scripts/setup.sh)" >&2
  exit 1
fi
suffix=""
variant=paper
if [ $reduced = 1 ]; then suffix=_reduced; variant=reduced; fi
[ -n "$out" ] || out=$root/results/paper$suffix
configs=$root/config/paper
mkdir -p "$out"
nojumps_threshold=0.05

log() { echo "reproduce.sh: $*"; }
# The options of every `gelnet run`: --jobs N with cores / N threads each.
parallel=()
if [ "$jobs" -gt 0 ] 2> /dev/null; then
  parallel=(--jobs "$jobs" --set relax.threads=$(( $(nproc) / jobs > 0 ? $(nproc) / jobs : 1 )))
fi

run_table1() {
  "$gelnet" run "$configs/table1$suffix.yaml" --out "$out/table1" "${parallel[@]+"${parallel[@]}"}"
}
run_bulk() {
  "$gelnet" run "$configs/bulk$suffix.yaml" --out "$out/bulk" "${parallel[@]+"${parallel[@]}"}"
}
run_sizes() {
  local config
  for config in "$configs/sizes$suffix"/*.yaml; do
    "$gelnet" run "$config" --out "$out/sizes/$(basename "$config" .yaml)" -q "${parallel[@]+"${parallel[@]}"}"
  done
}
run_synthetic() {
  # Each key of synthetic.yaml -> --key value (read with PyYAML; every value
  # as written, one line each).
  local text flags=()
  text=$("$python" -c '
import sys, yaml
with open(sys.argv[1]) as f:
    settings = yaml.load(f, Loader=yaml.BaseLoader) or {}
if not isinstance(settings, dict) or not all(isinstance(v, str) and "\n" not in v for v in settings.values()):
    sys.exit(sys.argv[1] + ": expected one line `option: value` per gelnet synthetic option")
for key, value in settings.items():
    print("--" + key)
    print(value)
' "$configs/synthetic.yaml")
  mapfile -t flags <<< "$text"
  "$gelnet" synthetic --out "$out/synthetic" "${flags[@]}"
}
run_nojumps() {
  if [ ! -f "$out/table1/hurst_table.csv" ]; then
    log "nojumps needs the finished table1 study in $out/table1 (run it first)"
    return 1
  fi
  "$gelnet" analyze "$out/table1" --out "$out/nojumps" \
    --set analysis.remove_jumps_threshold=$nojumps_threshold
}

run_converged() {
  "$gelnet" run "$configs/table1$suffix.yaml" --out "$out/table1_converged" \
    --set relax.minimizer=preconditioned_lbfgs "${parallel[@]+"${parallel[@]}"}"
}
run_layers() {
  "$gelnet" run "$configs/layers.yaml" --out "$out/layers/paper" "${parallel[@]+"${parallel[@]}"}"
  "$gelnet" run "$configs/layers.yaml" --out "$out/layers/converged" \
    --set relax.minimizer=preconditioned_lbfgs "${parallel[@]+"${parallel[@]}"}"
}

# Copies the compact results of one study into data/reproduction/.
store_study() {
  local study=$1 seconds=$2
  local from=$out/$study
  local to=$root/data/reproduction/$variant/$study
  if [ "$study" = converged ]; then
    from=$out/table1_converged
    to=$root/data/reproduction/$variant/table1_converged
  fi
  rm -rf "$to.tmp"
  mkdir -p "$to.tmp"
  (cd "$from" && find . \( -name network.h5 -o -name trace.csv -o -name surface.csv \
      -o -name '*.tmp' -o -name .lock -o -name run.log -o -name checkpoint.bin \
      -o -name '*.corrupt' \) -prune -o -type f -print) |
    while IFS= read -r file; do
      mkdir -p "$to.tmp/$(dirname "$file")"
      cp "$from/$file" "$to.tmp/$file"
    done
  if [ $reduced = 1 ] && [ "$study" = table1 ]; then
    # The networks of Figs. 1 and 2: r000 at the concentrations nearest 0,
    # 0.4 and 0.495.
    local c
    for c in $("$python" - "$from" <<'EOF'
import os, sys
found = sorted(d for d in os.listdir(sys.argv[1]) if d.startswith("c") and
               os.path.exists(os.path.join(sys.argv[1], d, "r000", "network.h5")))
chosen = {min(found, key=lambda d: (abs(float(d[1:]) - t), d)) for t in (0, 0.4, 0.495)} if found else set()
print(" ".join(sorted(chosen)))
EOF
    ); do
      mkdir -p "$to.tmp/$c/r000"
      cp "$from/$c/r000/network.h5" "$from/$c/r000/surface.csv" "$to.tmp/$c/r000/"
    done
  fi
  local commit
  commit=$(git -C "$root" rev-parse HEAD 2>/dev/null || echo unknown)
  local relax_seconds
  relax_seconds=$("$python" - "$from" <<'EOF'
import csv, glob, os, sys
total = 0.0
for path in glob.glob(os.path.join(sys.argv[1], "**", "runs.csv"), recursive=True):
    with open(path) as f:
        total += sum(float(row["wall_seconds"]) for row in csv.DictReader(f))
print(f"{total:.1f}")
EOF
  )
  {
    echo "study: $study"
    echo "variant: $variant"
    echo "command: bash scripts/reproduce.sh$([ $reduced = 1 ] && echo ' --reduced') --store $study"
    echo "configs: config/paper/$( case $study in sizes) echo "sizes$suffix/*.yaml" ;; synthetic) echo synthetic.yaml ;; nojumps) echo "table1$suffix.yaml (analysis.remove_jumps_threshold: $nojumps_threshold)" ;; layers) echo "layers.yaml (layers/converged: --set relax.minimizer=preconditioned_lbfgs)" ;; converged) echo "table1$suffix.yaml --set relax.minimizer=preconditioned_lbfgs" ;; *) echo "$study$suffix.yaml" ;; esac)"
    echo "stored_at_commit: $commit"
    echo "gelnet: $("$gelnet" --version)   # the binary of this call"
    echo "relaxed_by: [$(find "$from" -name summary.yaml -exec "$python" -c '
import sys, yaml
for path in sys.argv[1:]:
    with open(path) as f:
        print(yaml.load(f, Loader=yaml.BaseLoader).get("gelnet_commit", "unknown"))
' {} + | sort -u | paste -sd, -)]   # gelnet_commit of the summaries"
    echo "stored_utc: $(date -u +%Y-%m-%dT%H:%M:%SZ)"
    echo "machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | sed 's/.*: //')"
    echo "relaxation_wall_seconds: $relax_seconds   # sum of runs.csv wall_seconds (the relaxations, including earlier resumed sessions)"
    echo "this_invocation_seconds: $seconds   # wall time of this call for the study (0 when every network was done before)"
    if [ "$study" = nojumps ]; then
      echo "networks_done: $(find "$from" -path '*/r[0-9]*/hurst.csv' | wc -l)   # networks re-analysed (those of table1 with a network.h5; the others are skipped)"
    else
      echo "networks_done: $(find "$from" -name summary.yaml | wc -l)   # networks with a summary.yaml (a study still running or cut short has fewer than its config asks for)"
    fi
    echo "seeds: every network's seed is in runs.csv and its summary.yaml (derived from the config's seed)"
  } > "$to.tmp/PROVENANCE.yaml"
  rm -rf "$to"
  mv "$to.tmp" "$to"
  log "stored $study in ${to#$root/}"
}

for study in "${studies[@]}"; do
  log "$study ($variant) -> $out/$study"
  start=$SECONDS
  if [ $run = 1 ]; then "run_$study"; fi
  elapsed=$((SECONDS - start))
  log "$study finished in $elapsed s"
  if [ $store = 1 ]; then store_study "$study" "$elapsed"; fi
done
"$python" "$root/scripts/figures.py" "$out"
if [ $store = 1 ]; then
  mkdir -p "$root/data/reproduction/$variant/figures"
  "$python" "$root/scripts/figures.py" "$out" --out "$root/data/reproduction/$variant/figures" > /dev/null
  log "figures in data/reproduction/$variant/figures/"
fi
