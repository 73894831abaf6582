#!/bin/bash
# Checks (default) or rewrites (--write) the key table of docs/options.md, the
# block between the lines
#   <!-- BEGIN GENERATED OPTIONS TABLE (gelnet options --markdown) -->
#   <!-- END GENERATED OPTIONS TABLE -->
# against `gelnet options --markdown`, which prints it from the option
# descriptors (src/*/..., util/option_table.h).
#
# usage: scripts/update_options_table.sh [--write] [GELNET [FILE]]
#   GELNET defaults to build/gelnet, FILE to docs/options.md (both relative to
#   the repository root). Without --write: exit 1 and print the diff when the
#   file's block differs from the generated table. The ctest docs.options_table
#   runs this check.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
write=0
if [[ "${1:-}" == "--write" ]]; then
  write=1
  shift
fi
gelnet="${1:-$root/build/gelnet}"
doc="${2:-$root/docs/options.md}"
begin='<!-- BEGIN GENERATED OPTIONS TABLE (gelnet options --markdown) -->'
end='<!-- END GENERATED OPTIONS TABLE -->'

if [[ ! -f "$doc" ]]; then
  echo "$doc: no such file" >&2
  exit 1
fi
if [[ "$(grep -cxF "$begin" "$doc")" != 1 || "$(grep -cxF "$end" "$doc")" != 1 ]]; then
  echo "$doc: expected exactly one line '$begin' and one '$end'" >&2
  exit 1
fi
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
"$gelnet" options --markdown > "$tmp/generated.md"
# The file's block, without the marker lines.
awk -v b="$begin" -v e="$end" '$0 == e { inside = 0 } inside { print } $0 == b { inside = 1 }' \
  "$doc" > "$tmp/current.md"

if [[ "$write" == 1 ]]; then
  awk -v b="$begin" -v e="$end" -v gen="$tmp/generated.md" '
    $0 == b { print; while ((getline line < gen) > 0) print line; skip = 1; next }
    $0 == e { skip = 0 }
    !skip { print }' "$doc" > "$tmp/doc.md"
  cat "$tmp/doc.md" > "$doc"
  echo "rewrote the options table of $doc"
  exit 0
fi
if ! diff -u --label "$doc (current block)" --label "gelnet options --markdown" \
    "$tmp/current.md" "$tmp/generated.md"; then
  echo "$doc: the options table differs from 'gelnet options --markdown';" \
       "regenerate it with scripts/update_options_table.sh --write" >&2
  exit 1
fi
echo "$doc: options table up to date"
