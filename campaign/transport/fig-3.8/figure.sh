#!/usr/bin/env bash
# Seed Figs 3.7 and 3.8 from the waveform suite (campaign.toml): fit.json (eq 3.18's k,
# K_a and a_crit by least squares over every run, with 95 % intervals), and the figures
# fig-3.8-u3.{svg,png} (net flux against ⟨u³⟩, with the seed's k⟨u³⟩, k = 0.8),
# fig-3.8-a-spike.{svg,png} (net flux against a_spike, with the seed's acceleration term
# K_a (a_spike − a_crit)⁺, K_a = 0.07, a_crit = 1) and fig-3.7.{svg,png} (total transport
# ∫|q_x| dt against the impulse, eq 3.15), one colour a waveform φ, every run a point;
# fit-3.7.json: the line of Fig. 3.7 over I ≥ 1 m/s and its zero, the minimum impulse.
# summary.csv: per waveform φ and U_max, the wave's ⟨u³⟩, a_spike and impulse, the net flux
# and total transport (mean, 95 % CI over seeds, n) and eq 3.18 with the seed's constants;
# table.md: the same and the fit against the seed's values, as Markdown for VALIDATION.md.
#   bash campaign/transport/fig-3.8/figure.sh BINARY OUT
# OUT: the --out folder of campaign.toml (running or finished: ≥ 4 runs for the fit and the
# figures; with fewer, summary.csv and table.md only).
set -euo pipefail
bin=$1 out=$2
here=$(cd "$(dirname "$0")" && pwd)
source "$here/../figure-helpers.sh"
group=forcing.eq_2_1.phi_deg q=net_flux_kg_m_s x=forcing.eq_2_1.u_max_m_s
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
for y in mean_u_cubed_m3_s3 a_spike_m_s2 impulse_m_s $q total_transport_kg_m; do
  "$bin" campaign --summarise "$out" --x $x --group $group --y $y --table "$tmp/$y.csv" >/dev/null
done
# One row a point: the wave's statistics are the same in every seed's run (their mean is
# kept), the transport's mean, CI and n are the runs'.
{
  echo "phi_deg,u_max_m_s,mean_u_cubed_m3_s3,a_spike_m_s2,impulse_m_s,net_flux_mean_kg_m_s,net_flux_ci95_kg_m_s,total_transport_mean_kg_m,total_transport_ci95_kg_m,n,seed_eq_3_18_kg_m_s"
  tail -n +2 "$tmp/$q.csv" | sort -t, -k1,1g -k2,2g | while IFS=, read -r phi u mean ci n; do
    at() { awk -F, -v p="$phi" -v u="$u" -v f="$2" '$1 == p && $2 == u { print $f }' "$tmp/$1.csv"; }
    u3=$(at mean_u_cubed_m3_s3 3) a=$(at a_spike_m_s2 3)
    seed=$("$bin" formula modified-bailard --u3 "$u3" --a-spike "$a" | jq .q_kg_m_s)
    echo "$phi,$u,$u3,$a,$(at impulse_m_s 3),$mean,$ci,$(at total_transport_kg_m 3),$(at total_transport_kg_m 4),$n,$seed"
  done
} > "$here/summary.csv"
awk -F, '
  function num(v, f) { return v == "" ? "" : sprintf(f, v) }
  NR == 1 {
    print "| φ | U_max (m/s) | ⟨u³⟩ (m³ s⁻³) | a_spike (m s⁻²) | impulse (m/s) | net flux (kg m⁻¹ s⁻¹), mean ± 95 % CI (n) | eq 3.18, seed constants | total transport (kg/m) |"
    print "|---|---|---|---|---|---|---|---|"
    next
  }
  { ci = $7 == "" ? "" : " ± " num($7, "%.4f")
    print "| " $1 "° | " $2 " | " num($3, "%.4f") " | " num($4, "%.3f") " | " num($5, "%.3f") " | " \
      num($6, "%.4f") ci " (" $10 ") | " num($11, "%.4f") " | " num($8, "%.4f") " |" }
' "$here/summary.csv" > "$here/table.md"
runs=$(tail -n +2 "$here/summary.csv" | awk -F, '{ n += $10 } END { print n + 0 }')
if [ "$runs" -lt 4 ]; then
  echo "figure.sh: $runs runs in $out; the fit and the figures need 4" >&2
  exit 0
fi
"$bin" campaign --summarise "$out" --x $x --group $group --y $q \
  --fit eq-3.18 | jq '.fit' > "$here/fit.json"
{
  echo
  echo "| eq 3.18 by least squares over $runs runs | value ± 95 % CI | seed |"
  echo "|---|---|---|"
  jq -r '
    def cell: "\(.value * 1e4 | round / 1e4)" + (if .ci95 then " ± \(.ci95 * 1e4 | round / 1e4)" else "" end);
    "| k (kg s² m⁻⁴) | \(.k | cell) | 0.8 |",
    "| K_a (kg s m⁻²) | \(.k_a | cell) | 0.07 |",
    "| a_crit (m s⁻²) | \(.a_crit | cell) | 1 |"' "$here/fit.json"
} >> "$here/table.md"
# Fig. 3.7: the line of total transport against impulse over the runs with I ≥ 1 m/s, where
# the seed calls it linear; it crosses zero at the minimum impulse (seed: ≈ 1 m/s).
"$bin" campaign --summarise "$out" --x impulse_m_s --y total_transport_kg_m --fit zero-crossing \
  --fit-x-range 1,1000 | jq '.fit' > "$here/fit-3.7.json"
{
  echo
  echo "| Fig. 3.7: total transport = slope (I − I₀) over the runs with I ≥ 1 m/s | value ± 95 % CI | seed |"
  echo "|---|---|---|"
  jq -r '.lines[0] | if .x0 then
      "| minimum impulse I₀ (m/s), n = \(.n) | \(.x0.value * 1e3 | round / 1e3)\(if .x0.ci95 then " ± \(.x0.ci95 * 1e3 | round / 1e3)" else "" end) | ≈ 1 |",
      "| slope (kg s m⁻²) | \(.slope * 1e3 | round / 1e3) | — |"
    else "| minimum impulse I₀ (m/s) | — (\(.skipped)) | ≈ 1 |" end' "$here/fit-3.7.json"
} >> "$here/table.md"
draw "$bin" "$out" "$here" fig-3.8-u3 --x mean_u_cubed_m3_s3 --y $q --group $group \
  --reference "modified-bailard --u3 {x} --a-spike 0" --reference-field velocity_term_kg_m_s \
  --reference-label "seed eq 3.18 without the acceleration term: 0.8 ⟨u³⟩" \
  --title "Net flux against ⟨u³⟩, eq 2.1, T = 6 s (seed Fig. 3.8)" \
  --x-label "⟨u³⟩ (m³ s⁻³)" --y-label "net flux of the second period (kg m⁻¹ s⁻¹)"
draw "$bin" "$out" "$here" fig-3.8-a-spike --x a_spike_m_s2 --y $q --group $group \
  --reference "modified-bailard --u3 0 --a-spike {x}" --reference-field acceleration_term_kg_m_s \
  --reference-label "seed eq 3.18 at ⟨u³⟩ = 0: 0.07 (a_spike − 1)⁺" \
  --title "Net flux against a_spike, eq 2.1, T = 6 s (seed Fig. 3.8)" \
  --x-label "a_spike, eq 3.17 (m s⁻²)" --y-label "net flux of the second period (kg m⁻¹ s⁻¹)"
draw "$bin" "$out" "$here" fig-3.7 --x impulse_m_s --y total_transport_kg_m --group $group \
  --reference-vline 1 --reference-label "seed: linear above a minimum impulse ≈ 1 m/s" \
  --title "Total transport against impulse, eq 2.1, T = 6 s (seed Fig. 3.7)" \
  --x-label "impulse, eq 3.15 (m s⁻¹)" --y-label "total transport ∫|q_x| dt of the second period (kg m⁻¹)"
