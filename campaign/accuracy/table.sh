#!/usr/bin/env bash
# The accuracy-cost table (spec/accuracy.md) from the campaign folders in OUT, as
# Markdown: per setting, the second period's onshore transport of King's half-sine (mean
# and 95 % interval over seeds, `surfdem campaign --summarise`), n, the mean wall time of a
# run and the largest overlap. Works on a running campaign: each folder is collected into
# a copy without checkpoints first.
#   bash campaign/accuracy/table.sh BINARY OUT
set -euo pipefail
bin=$1 out=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
echo "| campaign | setting | n | onshore transport, period 2 (kg/m) | wall time a run (s) | largest overlap (% of d) |"
echo "|---|---|---|---|---|---|"
for dir in "$out"/*/; do
  c=$(basename "$dir")
  [ -f "$dir/campaign.json" ] || continue
  mkdir -p "$tmp/$c"
  tar -C "$dir" --exclude checkpoint.bin --exclude '*.tmp' -cf - . | tar -C "$tmp/$c" -xf -
  "$bin" campaign --collect "$tmp/$c" >/dev/null
  axis=$(jq -r '.axes[0]' "$tmp/$c/campaign.json")
  "$bin" campaign --summarise "$tmp/$c" --x "$axis" --y onshore_transport_kg_m > "$tmp/$c.json" 2>/dev/null || continue
  jq -r --arg c "$c" --arg axis "$axis" '.points[] | "\($c)|\($axis) = \(.x)|\(.n)|\(.mean * 1000 | round / 1000)\(if .ci95 then " ± \(.ci95 * 1000 | round / 1000)" else "" end)"' "$tmp/$c.json" |
  while IFS='|' read -r name setting n value; do
    x=${setting##* = }
    # Mean wall time and largest overlap of the finished runs at this value.
    stats=$(for s in "$tmp/$c"/runs/*/summary.json; do
        jq -r --arg axis "$axis" --arg x "$x" 'select(.status == "completed") | select(((.scene | getpath($axis | split("."))) | tostring) == $x or ((.scene | getpath($axis | split("."))) | tostring | tonumber? // null) == ($x | tonumber? // "none")) | "\(.wall_time_s) \(.run.max_overlap_fraction)"' "$s"
      done | awk '{w += $1; if ($2 > o) o = $2; n++} END {if (n) printf "%.0f|%.2f", w / n, 100 * o; else printf "–|–"}')
    echo "| $name | $setting | $n | $value | ${stats%%|*} | ${stats##*|} |"
  done
done
