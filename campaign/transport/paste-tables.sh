#!/usr/bin/env bash
# Pastes each table a figure script wrote into VALIDATION.md, between the lines
# `<!-- begin PATH -->` and `<!-- end PATH -->` (PATH from the repository root), so the
# report quotes the tables as the scripts made them. Run after the figure scripts.
#   bash campaign/transport/paste-tables.sh
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
report=$root/VALIDATION.md
tmp=$(mktemp "$report.XXXXXX")
trap 'rm -f "$tmp"' EXIT
awk -v root="$root" '
  /^<!-- end / { skip = 0 }
  !skip { print }
  /^<!-- begin .* -->$/ {
    path = $3
    while ((getline line < (root "/" path)) > 0) print line
    close(root "/" path)
    skip = 1
  }
' "$report" > "$tmp"
chmod --reference="$report" "$tmp"
mv "$tmp" "$report"
trap - EXIT
