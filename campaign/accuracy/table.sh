#!/usr/bin/env bash
# The accuracy-cost table (spec/accuracy.md) as Markdown, from the campaign folders under
# ROOT: per setting, the measure's mean and 95 % interval over seeds (`surfdem campaign
# --summarise`, pooling a setting's folders), n, the mean wall time per simulated second
# and the largest overlap of its runs. Works on running campaigns: each folder is
# collected into a copy without checkpoints first.
#   bash campaign/accuracy/table.sh BINARY ROOT
# Rows: "label|swept key|period (0: King's pulse; empty: non-transient periods)|column|folders".
set -euo pipefail
shopt -s nullglob
bin=$1 root=$2
rows=(
  "King, k1 (round 1 seed 1 + round 3)|material.k1_n_m|0|onshore_transport_kg_m|accuracy/k1 accuracy-3/k1-ref accuracy-3/k1-rest"
  "King, 15 steps a collision (round 1)|run.steps_per_collision|0|onshore_transport_kg_m|accuracy/steps-15"
  "King, cheap: k1 3e3 + 15 steps|material.k1_n_m|0|onshore_transport_kg_m|accuracy-3/cheap"
  "King, column height (round 1, stress-free top)|fluid.slabs|0|onshore_transport_kg_m|accuracy/height"
  "King, 60 steps a collision|run.steps_per_collision|0|onshore_transport_kg_m|accuracy-4/steps-60"
  "King, shallow bed (quick-start, 5 mm; 15 steps)|run.steps_per_collision|0|onshore_transport_kg_m|accuracy-4/depth"
  "King, slabs 2 mm × 100 (15 steps)|fluid.slab_thickness_m|0|onshore_transport_kg_m|accuracy-4/slab-2mm"
  "King, slabs 0.5 mm × 400 (15 steps)|fluid.slab_thickness_m|0|onshore_transport_kg_m|accuracy-4/slab-0.5mm"
  "King, length ×2 (2 cm, 1000 grains; 15 steps)|domain.lx_m|0|onshore_transport_kg_m|accuracy-4/length"
  "King, width ×2 (11 mm, 900 grains; 15 steps)|domain.ly_m|0|onshore_transport_kg_m|accuracy-4/width"
  "Sawtooth eq 2.1, the seed's settings (k1 1e5, 30 steps)|material.k1_n_m||net_flux_kg_m_s|accuracy-4/sawtooth-ref"
  "Sawtooth eq 2.1, base|material.k1_n_m||net_flux_kg_m_s|accuracy-3/sawtooth-base"
  "Sawtooth eq 2.1, 15 steps a collision|run.steps_per_collision||net_flux_kg_m_s|accuracy-3/sawtooth-steps-15"
  "Sawtooth eq 2.1, cheap: k1 3e3 + 15 steps|material.k1_n_m||net_flux_kg_m_s|accuracy-3/sawtooth-cheap"
  "Eq 2.1 at φ = 0, 15 steps a collision|run.steps_per_collision||net_flux_kg_m_s|transport/kappa/phi0-kappa-0.41 accuracy-4/phi0-steps-15"
)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
echo "| measure and setting | value | n | mean ± 95 % CI | wall s per simulated s | largest overlap (% of d) |"
echo "|---|---|---|---|---|---|"
for row in "${rows[@]}"; do
  IFS='|' read -r label key period column folders <<<"$row"
  copies=()
  for f in $folders; do
    [ -f "$root/$f/campaign.json" ] || continue
    c="$tmp/${f//\//_}"
    mkdir -p "$c"
    tar -C "$root/$f" --exclude checkpoint.bin --exclude '*.tmp' -cf - . | tar -C "$c" -xf -
    "$bin" campaign --collect "$c" >/dev/null
    [ -s "$c/results.csv" ] && copies+=("$c")
  done
  [ ${#copies[@]} -gt 0 ] || continue
  "$bin" campaign --summarise "${copies[@]}" --x "$key" --y "$column" ${period:+--period $period} > "$tmp/s.json"
  jq -r '.points[] | "\(.x)|\(.n)|\(.mean * 10000 | round / 10000)\(if .ci95 then " ± \(.ci95 * 10000 | round / 10000)" else "" end)"' "$tmp/s.json" |
  while IFS='|' read -r x n value; do
    # Wall time per simulated second and the largest overlap of the finished runs at x.
    stats=$(for c in "${copies[@]}"; do for s in "$c"/runs/*/summary.json; do
        jq -r --arg key "$key" --arg x "$x" 'select(.status == "completed") | select(((.scene | getpath($key | split("."))) | tostring | tonumber? // null) == ($x | tonumber)) | "\(.wall_time_s / .simulated_time_s) \(.run.max_overlap_fraction)"' "$s"
      done; done | awk '{w += $1; if ($2 > o) o = $2; n++} END {if (n) printf "%.0f|%.2f", w / n, 100 * o; else printf "–|–"}')
    echo "| $label | $key = $x | $n | $value | ${stats%%|*} | ${stats##*|} |"
  done
done
