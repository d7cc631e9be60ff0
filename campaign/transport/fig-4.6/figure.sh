#!/usr/bin/env bash
# Seed Fig. 4.6 from Fig. 2.3's runs (campaign/transport/fig-2.3): the figures
# fig-4.6-sawtooth.{svg,png} (top, φ = 90) and fig-4.6-skewed.{svg,png} (bottom, φ = 0): u∞
# and q_x over the second period, one line a slope (seed 1). The table (offshore onset and
# peak onshore flux per waveform and slope, against eq 4.13 and the seed's values in
# seed.csv) is made by `surfdem figure campaign/transport/fig-4.6` from figure.toml
# (spec/figures.md).
#   bash campaign/transport/fig-4.6/figure.sh BINARY OUT [DEST]
# OUT: the --out folder of fig-2.3/campaign.toml or of sawtooth-1.25.toml (running or
# finished); DEST: where the figures go (default: beside this script). A waveform without
# runs in OUT gets no figure.
set -euo pipefail
bin=$1 out=$2
here=$(cd "$(dirname "$0")" && pwd)
dest=${3:-$here}
source "$here/../figure-helpers.sh"
umax=$(scene_value "$out" u_max_m_s)
for case in "90 sawtooth" "0 skewed"; do
  set -- $case
  "$bin" campaign --summarise "$out" --x domain.beta_deg --group forcing.eq_2_1.phi_deg \
    --y peak_onshore_flux_kg_m_s | jq -e --arg p "$1" 'any(.points[]; .group == $p)' >/dev/null ||
    continue
  draw "$bin" "$out" "$dest" "fig-4.6-$2" --series domain.beta_deg \
    --select forcing.eq_2_1.phi_deg="$1" --period 1 \
    --title "Eq 2.1 at φ = $1°, U_max = $umax m/s, over slopes β, second period (seed 1; seed Fig. 4.6)"
done
