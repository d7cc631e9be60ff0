#!/usr/bin/env bash
# Seed Fig. 4.7 from its campaigns (t-3.toml, t-12.toml): per period T and waveform φ the
# second period's net flux (mean, 95 % CI, n over seeds), the runs' mean ⟨u³⟩ and a_spike,
# and eq 3.18's net flux at them with the seed's k = 0.8, K_a = 0.07, a_crit = 1 (fitted to
# 6 s waves) and, when fig-3.8/fit.json exists, with ours; then simulated / eq 3.18.
# Writes summary.csv.
#   bash campaign/transport/fig-4.7/table.sh BINARY OUT_T3 OUT_T12
set -euo pipefail
bin=$1
shift
here=$(cd "$(dirname "$0")" && pwd)
fit="$here/../fig-3.8/fit.json"
ours=()
if [ -f "$fit" ]; then
  ours=(--k "$(jq .k.value "$fit")" --k-a "$(jq .k_a.value "$fit")" --a-crit "$(jq .a_crit.value "$fit")")
fi
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
{
  echo "period_s,phi_deg,net_flux_mean_kg_m_s,net_flux_ci95_kg_m_s,n,mean_u_cubed_m3_s3,a_spike_m_s2,eq_3_18_seed_kg_m_s,over_eq_3_18_seed,eq_3_18_fitted_kg_m_s,over_eq_3_18_fitted"
  for out in "$@"; do
    for y in net_flux_kg_m_s mean_u_cubed_m3_s3 a_spike_m_s2; do
      "$bin" campaign --summarise "$out" --x forcing.eq_2_1.phi_deg --y $y \
        --table "$tmp/$y.csv" --columns phi_deg,tan_phi,mean,ci95,n >/dev/null
    done
    period=$(awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) if ($i == "forcing.eq_2_1.period_s") c = i } NR == 2 { print $c }' "$out/results.csv")
    tail -n +2 "$tmp/net_flux_kg_m_s.csv" | while IFS=, read -r phi _ q ci n; do
      u3=$(awk -F, -v p="$phi" '$1 == p { print $3 }' "$tmp/mean_u_cubed_m3_s3.csv")
      a=$(awk -F, -v p="$phi" '$1 == p { print $3 }' "$tmp/a_spike_m_s2.csv")
      seed=$("$bin" formula modified-bailard --u3 "$u3" --a-spike "$a" | jq .q_kg_m_s)
      fitted="" over_fitted=""
      if [ ${#ours[@]} -gt 0 ]; then
        fitted=$("$bin" formula modified-bailard --u3 "$u3" --a-spike "$a" "${ours[@]}" | jq .q_kg_m_s)
        over_fitted=$(awk -v q="$q" -v m="$fitted" 'BEGIN { if (m != 0) printf "%.3f", q / m }')
      fi
      # No ratio where eq 3.18 predicts nothing (a_spike < a_crit and ⟨u³⟩ = 0).
      over_seed=$(awk -v q="$q" -v m="$seed" 'BEGIN { if (m != 0) printf "%.3f", q / m }')
      echo "$period,$phi,$q,$ci,$n,$u3,$a,$seed,$over_seed,$fitted,$over_fitted"
    done
  done
} > "$here/summary.csv"
