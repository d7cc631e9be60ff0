#!/usr/bin/env bash
# Seed Fig. 2.3 / 4.5 from its campaign: summary.csv (the issue's columns
# phi_deg,beta_deg,tan_beta,net_flux_mean,net_flux_ci95,n, in kg m⁻¹ s⁻¹), fit.json (per
# waveform the runs' line against tan β and where it crosses zero: the equilibrium slope
# with its 95 % interval, in degrees too) and fig-2.3.{svg,png}: every run and the mean
# with its 95 % CI per waveform, divided by the φ = 0 flat-bed mean as the seed does, with
# the seed's sawtooth equilibrium slope (≈ 7°) drawn; each line's `brackets` give the
# crossing interpolated between the two slopes whose means change sign. fit-within-7.json:
# the same fit over the runs with |β| ≤ 7° only (`--fit-x-range`), where the seed calls the
# response close to linear (its line extrapolates where no run on that range changes sign).
# The y label names the runs' κ_l (eq 3.11's mixing_length_constant: 0.41 unless the scenes
# set it; spec/fluid.md). table.md (both as Markdown, for VALIDATION.md) is made by `surfdem
# figure campaign/transport/fig-2.3` from figure.toml (spec/figures.md).
#   bash campaign/transport/fig-2.3/figure.sh BINARY OUT [DEST]
# OUT: the --out folder of campaign.toml, or of a sweep of the same keys such as
# fig-4.6/sawtooth-1.25.toml (running or finished; a β = 0 point must have finished: φ = 0's,
# else the flat bed of the smallest φ in OUT divides instead, as the seed's Fig. 4.5
# divides by a constant); DEST: where the tables and figure go (default: beside this script).
set -euo pipefail
bin=$1 out=$2
here=$(cd "$(dirname "$0")" && pwd)
dest=${3:-$here}
source "$here/../figure-helpers.sh"
x=domain.beta_deg group=forcing.eq_2_1.phi_deg y=net_flux_kg_m_s
table_and_fit "$bin" "$out" "$dest" $x $group $y \
  phi_deg,beta_deg,tan_beta,net_flux_mean,net_flux_ci95,n zero-crossing
"$bin" campaign --summarise "$out" --x $x --group $group --y $y --fit zero-crossing \
  --fit-x-range=-7,7 | jq '.fit' > "$dest/fit-within-7.json"
flat=$(awk -F, 'NR > 1 && $2 == 0 { print $1, $4 }' "$dest/summary.csv" | sort -g | head -n 1)
[ -n "$flat" ] || { echo "figure.sh: no finished beta = 0 run in $out" >&2; exit 2; }
read -r phi0 q0 <<< "$flat"
umax=$(scene_value "$out" u_max_m_s)
# The mixing-length reading of eq 3.11 (spec/fluid.md): 0.41 unless the scene sets it.
kappa=$(scene_value "$out" mixing_length_constant 0.41)
draw "$bin" "$out" "$dest" fig-2.3 --x $x --y $y --group $group --normalise-by "$q0" \
  --reference-vline 7 --reference-label "seed: sawtooth equilibrium slope ≈ 7°" \
  --title "Net flux against bed slope (eq 2.1, T = 6 s, U_max = $umax m/s; seed Fig. 2.3)" \
  --x-label "bed slope β (°; positive: onshore flow runs uphill)" \
  --y-label "net flux / flat-bed net flux of φ = $phi0° (κ_l = $kappa)"
