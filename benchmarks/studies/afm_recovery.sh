#!/usr/bin/env bash
# Synthetic AFM images with known exponents through gelnet analyze
# (docs/afm.md, "Recovery on synthetic images"):
#   - fractional Brownian surfaces (gelnet synthetic-image) with H = 0.3,
#     0.5, 0.8, IMAGES independent 256 x 256 images each, written as .gwy
#     (through Gwyddion's library), .npy and text;
#   - every image analysed from all three files, whose results must be
#     identical byte for byte (the script stops otherwise);
#   - the same surfaces with terrace steps.
# Then benchmarks/studies/afm_recovery.py compares H_q(L) with the generator's exact
# expectation and writes data/afm/recovery.{csv,md}.
#
#   bash benchmarks/studies/afm_recovery.sh [WORK_DIR]     (default /tmp/gelnet_afm_recovery)
# Env: GELNET (build/gelnet), IMAGES (8).
set -euo pipefail
usage() { sed -n '2,/^set -e/p' "$0" | sed 's/^# \{0,1\}//;/^set -e/d'; }
case ${1:-} in -h|--help) usage; exit 0 ;; -*) echo "$(basename "$0"): unknown option $1" >&2; usage >&2; exit 2 ;; esac
root=$(cd "$(dirname "$0")/../.." && pwd)
gelnet=${GELNET:-$root/build/gelnet}
work=${1:-/tmp/gelnet_afm_recovery}
images=${IMAGES:-8}
mkdir -p "$work"
start=$(date +%s)
analyse() {  # IMAGE_STEM OUT_STEM [--set ...]: the three formats, compared
  local image=$1 out=$2
  shift 2
  "$gelnet" analyze "$image.gwy" --out "$out.gwy" "$@" > /dev/null
  "$gelnet" analyze "$image.npy" --pixel-size 1 --out "$out.npy" "$@" > /dev/null
  "$gelnet" analyze "$image.txt" --out "$out.txt" "$@" > /dev/null
  for file in hurst.csv correlation.csv width.csv correlation_2d.csv saturation.csv; do
    cmp -s "$out.gwy/$file" "$out.npy/$file" && cmp -s "$out.gwy/$file" "$out.txt/$file" || {
      echo "afm_recovery: $file differs between the formats of $image" >&2; exit 1; }
  done
}
for hurst in 0.3 0.5 0.8; do
  for seed in $(seq 1 "$images"); do
    stem="$work/fbm_H${hurst}_s$seed"
    "$gelnet" synthetic-image --hurst "$hurst" --seed "$seed" \
      --out "$stem.gwy" --out "$stem.npy" --out "$stem.txt" \
      --expected "$work/expected_H$hurst.csv"
    analyse "$stem" "$work/raw/H${hurst}_s$seed" --set analysis.image.row_level_order=-1
    analyse "$stem" "$work/levelled/H${hurst}_s$seed"
    stem="$work/steps_H${hurst}_s$seed"
    "$gelnet" synthetic-image --hurst "$hurst" --seed "$seed" --steps 8 --step-height 2 \
      --out "$stem.gwy" --out "$stem.npy" --out "$stem.txt"
    analyse "$stem" "$work/steps/H${hurst}_s$seed" --set analysis.image.row_level_order=-1
  done
  echo "afm_recovery: H = $hurst done ($(( $(date +%s) - start )) s)"
done
/usr/bin/python3 "$root/benchmarks/studies/afm_recovery.py" "$work" "$root/data/afm"
{
  echo "# data/afm: how each file was made"
  echo
  echo "- \`recovery.csv\`, \`recovery.md\`: \`bash benchmarks/studies/afm_recovery.sh\`"
  echo "  (IMAGES=$images, seeds 1..$images, 256 x 256 pixels, $("$gelnet" --version),"
  echo "  $(date -u +%Y-%m-%d), $(( $(date +%s) - start )) s on the 2-core machine)"
} > "$root/data/afm/PROVENANCE.md"
