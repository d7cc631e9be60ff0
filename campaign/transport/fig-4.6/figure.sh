#!/usr/bin/env bash
# Seed Fig. 4.6 and §4.3.2.2–3 from Fig. 2.3's runs (campaign/transport/fig-2.3): per
# waveform φ and bed slope β, the offshore incipient-motion velocity (§4.4.2: u∞ at the
# first offshore flux beyond 0.1 kg m⁻¹ s⁻¹) and the peak onshore flux (the largest q_x,
# `peak_onshore_flux_kg_m_s`; results.csv recomputes every run's periods from its flux.csv,
# so runs made before that statistic existed carry it, spec/campaign.md), each as mean,
# 95 % CI and n over seeds; beside them eq 4.13's onset, the flat bed's measured onset times
# u_c/u_c0 = √(θc/θc0) (`surfdem formula critical-shields`, Φ = 26° as the seed), the
# seed's onsets (0.80 m/s flat, 0.64 at β = +10°, 0.96 at −10°; sawtooth), the peak over
# the flat bed's, and the seed's (+50 % at −10°, −25 % at +10°). The onset and the peak
# over the flat bed are also taken per seed (each run over the flat-bed run of its φ and
# seed, whose bed it shares), with their mean and 95 % CI over seeds: the pairing removes
# the bed-to-bed scatter that the ratio of two means carries. Writes summary.csv,
# table.md (the same as Markdown) and the figures fig-4.6-sawtooth.{svg,png} (top) and
# fig-4.6-skewed.{svg,png} (bottom, φ = 0): u∞ and q_x over the second period, one line a
# slope (seed 1).
#   bash campaign/transport/fig-4.6/figure.sh BINARY OUT [DEST]
# OUT: the --out folder of fig-2.3/campaign.toml or of sawtooth-1.25.toml (running or
# finished); DEST: where the table and figures go (default: beside this script). A waveform
# without runs in OUT gets no figure.
set -euo pipefail
bin=$1 out=$2
here=$(cd "$(dirname "$0")" && pwd)
dest=${3:-$here}
source "$here/../figure-helpers.sh"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
# Per run over the flat-bed run of its φ and seed (figure-helpers.sh, over_flat).
over_flat "$out/results.csv" "$tmp/paired" domain.beta_deg forcing.eq_2_1.phi_deg "" \
  onset_offshore_u_m_s peak_onshore_flux_kg_m_s
for y in onset_offshore_u_m_s peak_onshore_flux_kg_m_s; do
  "$bin" campaign --summarise "$out" --x domain.beta_deg --group forcing.eq_2_1.phi_deg --y $y \
    --table "$tmp/$y.csv" --columns phi_deg,beta_deg,tan_beta,mean,ci95,n >/dev/null
done
for y in onset_offshore_u_m_s_over_flat peak_onshore_flux_kg_m_s_over_flat; do
  over_flat_summary "$bin" "$tmp/paired" domain.beta_deg forcing.eq_2_1.phi_deg $y \
    "$tmp/$y.csv" phi_deg,beta_deg,tan_beta,mean,ci95,n
done
{
  echo "phi_deg,beta_deg,onset_offshore_mean_m_s,onset_offshore_ci95_m_s,onset_n,onset_eq_4_13_m_s,seed_onset_m_s,onset_over_flat_mean,onset_over_flat_ci95,peak_onshore_flux_mean_kg_m_s,peak_onshore_flux_ci95_kg_m_s,peak_n,peak_over_flat,peak_over_flat_mean,peak_over_flat_ci95,seed_peak_over_flat"
  tail -n +2 "$tmp/peak_onshore_flux_kg_m_s.csv" | while IFS=, read -r phi beta _ peak peak_ci peak_n; do
    row() { awk -F, -v p="$1" -v b="$2" '$1 == p && $2 == b' "$3"; }
    onset=$(row "$phi" "$beta" "$tmp/onset_offshore_u_m_s.csv" | cut -d, -f4-6)
    flat_onset=$(row "$phi" 0 "$tmp/onset_offshore_u_m_s.csv" | cut -d, -f4)
    flat_peak=$(row "$phi" 0 "$tmp/peak_onshore_flux_kg_m_s.csv" | cut -d, -f4)
    ratio=$("$bin" formula critical-shields --beta-deg "$beta" | jq .velocity_ratio)
    predicted="" over_flat=""
    [ -n "$flat_onset" ] && predicted=$(awk -v u="$flat_onset" -v r="$ratio" 'BEGIN { print u * r }')
    [ -n "$flat_peak" ] && over_flat=$(awk -v p="$peak" -v f="$flat_peak" 'BEGIN { printf "%.3f", p / f }')
    seed_onset="" seed_peak=""
    if [ "$phi" = 90 ]; then
      case "$beta" in 0) seed_onset=-0.80 ;; 10) seed_onset=-0.64 ;; -10) seed_onset=-0.96 ;; esac
    fi
    case "$beta" in 0) seed_peak=1 ;; 10) seed_peak=0.75 ;; -10) seed_peak=1.5 ;; esac
    [ -n "$onset" ] || onset=",,0"
    # paired NAME: the mean and 95 % CI over seeds of that per-seed ratio (empty without).
    paired() { row "$phi" "$beta" "$tmp/$1.csv" | cut -d, -f4,5; }
    onset_ratio=$(paired onset_offshore_u_m_s_over_flat)
    peak_ratio=$(paired peak_onshore_flux_kg_m_s_over_flat)
    echo "$phi,$beta,$onset,$predicted,$seed_onset,${onset_ratio:-,},$peak,$peak_ci,$peak_n,$over_flat,${peak_ratio:-,},$seed_peak"
  done
} > "$dest/summary.csv"
# table.md: the same as Markdown for VALIDATION.md (onsets as |u∞|).
awk -F, '
  function cell(m, c, n) {
    if (m == "") return "—"
    return sprintf("%.3f", m < 0 ? -m : m) (c == "" ? "" : sprintf(" ± %.3f", c)) " (" n ")"
  }
  function plain(v) { return v == "" ? "—" : sprintf("%.3f", v < 0 ? -v : v) }
  function ratio(m, c) {
    if (m == "") return "—"
    return sprintf("%.3f", m) (c == "" ? "" : sprintf(" ± %.3f", c))
  }
  NR == 1 {
    print "| φ | β | offshore onset \\|u∞\\| (m/s), mean ± 95 % CI (n) | eq 4.13 from the flat bed | seed | onset over the flat bed, per seed | peak onshore flux (kg m⁻¹ s⁻¹) | peak over the flat bed: of the means | per seed, mean ± 95 % CI | seed |"
    print "|---|---|---|---|---|---|---|---|---|---|"
    next
  }
  { print "| " $1 "° | " $2 "° | " cell($3, $4, $5) " | " plain($6) " | " plain($7) " | " \
      ratio($8, $9) " | " cell($10, $11, $12) " | " ($13 == "" ? "—" : $13) " | " \
      ratio($14, $15) " | " ($16 == "" ? "—" : $16) " |" }
' "$dest/summary.csv" > "$dest/table.md"
umax=$(scene_value "$out" u_max_m_s)
for case in "90 sawtooth" "0 skewed"; do
  set -- $case
  awk -F, -v p="$1" 'NR > 1 && $1 == p { found = 1 } END { exit !found }' "$dest/summary.csv" ||
    continue
  draw "$bin" "$out" "$dest" "fig-4.6-$2" --series domain.beta_deg \
    --select forcing.eq_2_1.phi_deg="$1" --period 1 \
    --title "Eq 2.1 at φ = $1°, U_max = $umax m/s, over slopes β, second period (seed 1; seed Fig. 4.6)"
done
