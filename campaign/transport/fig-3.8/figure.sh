#!/usr/bin/env bash
# Seed Figs 3.7 and 3.8 from the waveform suite (campaign.toml): fit.json (eq 3.18's k,
# K_a and a_crit by least squares over every run, with 95 % intervals), and the figures
# fig-3.8-u3.{svg,png} (net flux against ⟨u³⟩, with the seed's k⟨u³⟩, k = 0.8),
# fig-3.8-a-spike.{svg,png} (net flux against a_spike, with the seed's acceleration term
# K_a (a_spike − a_crit)⁺, K_a = 0.07, a_crit = 1) and fig-3.7.{svg,png} (total transport
# ∫|q_x| dt against the impulse, eq 3.15), one colour a waveform φ, every run a point;
# fit-3.7.json: the line of Fig. 3.7 over I ≥ 1 m/s and its zero, the minimum impulse.
# table.md (per waveform φ and U_max the wave's statistics, the transport and eq 3.18 with
# the seed's constants, then both fits against the seed's values in seed.csv) is made by
# `surfdem figure campaign/transport/fig-3.8` from figure.toml (spec/figures.md).
#   bash campaign/transport/fig-3.8/figure.sh BINARY OUT
# OUT: the --out folder of campaign.toml (running or finished: ≥ 4 runs for the fit).
set -euo pipefail
bin=$1 out=$2
here=$(cd "$(dirname "$0")" && pwd)
source "$here/../figure-helpers.sh"
group=forcing.eq_2_1.phi_deg q=net_flux_kg_m_s x=forcing.eq_2_1.u_max_m_s
"$bin" campaign --summarise "$out" --x $x --group $group --y $q --fit eq-3.18 |
  jq '.fit' > "$here/fit.json"
# Fig. 3.7: the line of total transport against impulse over the runs with I ≥ 1 m/s, where
# the seed calls it linear; it crosses zero at the minimum impulse (seed: ≈ 1 m/s).
"$bin" campaign --summarise "$out" --x impulse_m_s --y total_transport_kg_m --fit zero-crossing \
  --fit-x-range 1,1000 | jq '.fit' > "$here/fit-3.7.json"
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
