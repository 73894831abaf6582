#!/usr/bin/env bash
# The tip study (docs/afm.md, "What a tip sees of the model"): the tips of
# config/tips/tip_sweep.yaml applied to stored relaxed networks, then the
# tables and figure of benchmarks/studies/tip_study.py.
#
#   bash benchmarks/studies/tip_study.sh RUN_DIR OUT_DIR LABEL [--set KEY=VALUE ...]
#   e.g. bash benchmarks/studies/tip_study.sh results/paper_reduced/table1 \
#          results/tip_study/256x192 256x192 \
#          --set "network.vacancy_concentrations=[0,0.4,0.495]" \
#          --set "network.realizations_by_concentration=[10,10,13]"
#
# RUN_DIR is a finished run with network.h5 per task (output.network true);
# the --set overrides select its concentrations. The tables and the figure
# go to data/tips/ (LABEL_hurst.{csv,md,png}) with a provenance line in
# data/tips/PROVENANCE.md. Env: GELNET (build/gelnet).
set -euo pipefail
usage() { sed -n '2,/^set -e/p' "$0" | sed 's/^# \{0,1\}//;/^set -e/d'; }
case ${1:-} in -h|--help) usage; exit 0 ;; -*) echo "$(basename "$0"): unknown option $1" >&2; usage >&2; exit 2 ;; esac
[ $# -ge 3 ] || { usage >&2; exit 2; }
root=$(cd "$(dirname "$0")/../.." && pwd)
gelnet=${GELNET:-$root/build/gelnet}
run_dir=$1
out_dir=$2
label=$3
shift 3

# The tips of the study config (analysis.tips), as one flow list for --set.
tips=$(/usr/bin/python3 -c '
import sys, yaml
with open(sys.argv[1]) as f:
    config = yaml.safe_load(f) or {}
tips = (config.get("analysis") or {}).get("tips") or []
if tips:
    print(yaml.safe_dump(tips, default_flow_style=True, sort_keys=False, width=float("inf")).strip())
' "$root/config/tips/tip_sweep.yaml")
[ -n "$tips" ] || { echo "tip_study: no tips in config/tips/tip_sweep.yaml" >&2; exit 1; }

start=$(date +%s)
"$gelnet" analyze "$run_dir" --out "$out_dir" --set "analysis.tips=$tips" "$@"
seconds=$(( $(date +%s) - start ))
/usr/bin/python3 "$root/benchmarks/studies/tip_study.py" "$out_dir" "$root/data/tips" --label "$label"

provenance="$root/data/tips/PROVENANCE.md"
[ -f "$provenance" ] || printf '# data/tips: how each file was made\n\n' > "$provenance"
{
  echo "- \`${label}_hurst.*\`: \`bash benchmarks/studies/tip_study.sh $run_dir $out_dir $label $*\`"
  echo "  ($("$gelnet" --version), $(date -u +%Y-%m-%d), ${seconds} s of analysis;"
  echo "  networks and seeds: \`$run_dir/config.yaml\` and \`$run_dir/runs.csv\`,"
  echo "  the tips: config/tips/tip_sweep.yaml)"
} >> "$provenance"
