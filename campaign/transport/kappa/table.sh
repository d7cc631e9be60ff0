#!/usr/bin/env bash
# The mixing-length decision table (spec/fluid.md, "Eq 3.11 and the mixing length"): each
# seed statement against both readings of eq 3.11, κ_l = 0.41 and κ_l = 1, as Markdown.
#   bash campaign/transport/kappa/table.sh BINARY ROOT
# ROOT holds the campaign folders: accuracy-3/sawtooth-steps-15 (κ_l = 0.41),
# transport/kappa/sawtooth-kappa-1, transport/kappa/phi0 (and phi0-kappa-0.41, accuracy-4/phi0-steps-15), transport/fig-3.3,
# transport/fig-3.3-kappa-1. Missing folders give empty cells.
set -uo pipefail
bin=$1 root=$2
k=fluid.mixing_length_constant
# mean ± CI (n) of COLUMN at one point of the grouped summary, or "—".
cell() { # folders x y group-value x-value [period]
  local folders=$1 x=$2 y=$3 g=$4 xv=$5 period=${6:-}
  local dirs=()
  for f in $folders; do [ -s "$root/$f/results.csv" ] && dirs+=("$root/$f"); done
  [ ${#dirs[@]} -gt 0 ] || { echo "—"; return; }
  "$bin" campaign --summarise "${dirs[@]}" --x "$x" --y "$y" --group $k ${period:+--period $period} 2>/dev/null |
    jq -r --arg g "$g" --arg x "$xv" '[.points[] | select(.group == $g and .x == $x)] | if length == 0 then "—" else .[0] | "\(.mean * 10000 | round / 10000)\(if .ci95 then " ± \(.ci95 * 10000 | round / 10000)" else "" end) (n = \(.n))" end'
}
king=$("$bin" formula half-sine-transport --u-max 1.1 | jq '.transport_kg_m * 1000 | round / 1000')
saw=$("$bin" formula modified-bailard --u3 0 --a-spike "$("$bin" formula wave-stats --phi 1.5707963267948966 | jq .a_spike_m_s2)" | jq '.q_kg_m_s * 1000 | round / 1000')
skew=$("$bin" formula wave-stats --phi 0 | jq '.u3_m3_s3 * 0.8 * 1000 | round / 1000')
# Every wave campaign sweeps run.steps_per_collision = [15] (the chosen setting), so it is
# the common x; the waveform is the folder's.
x=run.steps_per_collision
echo "| seed statement | seed's value | κ_l = 0.41 | κ_l = 1 |"
echo "|---|---|---|---|"
echo "| King pulse, U_max = 1.1 m/s (onshore transport, kg/m; Ribberink stand-in) | $king (Ribberink 1998 + Swart) | $(cell transport/fig-3.3 forcing.king_half_sine.u_max_m_s onshore_transport_kg_m 0.41 1.1 0) | $(cell transport/fig-3.3-kappa-1 forcing.king_half_sine.u_max_m_s onshore_transport_kg_m 1 1.1 0) |"
echo "| eq 3.18, sawtooth φ = 90° (net flux, kg m⁻¹ s⁻¹) | $saw | $(cell accuracy-3/sawtooth-steps-15 $x net_flux_kg_m_s 0.41 15) | $(cell transport/kappa/sawtooth-kappa-1 $x net_flux_kg_m_s 1 15) |"
echo "| eq 3.18, φ = 0 (net flux, kg m⁻¹ s⁻¹) | $skew | $(cell "transport/kappa/phi0 transport/kappa/phi0-kappa-0.41 accuracy-4/phi0-steps-15" $x net_flux_kg_m_s 0.41 15) | $(cell "transport/kappa/phi0 transport/kappa/phi0-kappa-0.41 accuracy-4/phi0-steps-15" $x net_flux_kg_m_s 1 15) |"
echo "| offshore onset, sawtooth (u∞ at \|q\| > 0.1, m/s) | −0.8 | $(cell accuracy-3/sawtooth-steps-15 $x onset_offshore_u_m_s 0.41 15) | $(cell transport/kappa/sawtooth-kappa-1 $x onset_offshore_u_m_s 1 15) |"
echo "| offshore onset, φ = 0 (m/s) | −0.8 | $(cell "transport/kappa/phi0 transport/kappa/phi0-kappa-0.41 accuracy-4/phi0-steps-15" $x onset_offshore_u_m_s 0.41 15) | $(cell "transport/kappa/phi0 transport/kappa/phi0-kappa-0.41 accuracy-4/phi0-steps-15" $x onset_offshore_u_m_s 1 15) |"
