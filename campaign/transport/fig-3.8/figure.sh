#!/usr/bin/env bash
# Seed Figs 3.7 and 3.8 from the waveform suite (campaign.toml), the fits as JSON:
# fit.json (eq 3.18's k, K_a and a_crit by least squares over every run, with 95 %
# intervals), which fig-4.7/table.sh reads for its fitted column, and fit-3.7.json (the
# line of Fig. 3.7 over I ≥ 1 m/s and its zero, the minimum impulse). The tables (both fits
# against the seed's values too) and the plots are made by `surfdem figure
# campaign/transport/fig-3.8` from figure.toml (spec/figures.md).
#   bash campaign/transport/fig-3.8/figure.sh BINARY OUT
# OUT: the --out folder of campaign.toml (running or finished: ≥ 4 runs for the fit).
set -euo pipefail
bin=$1 out=$2
here=$(cd "$(dirname "$0")" && pwd)
group=forcing.eq_2_1.phi_deg q=net_flux_kg_m_s x=forcing.eq_2_1.u_max_m_s
"$bin" campaign --summarise "$out" --x $x --group $group --y $q --fit eq-3.18 |
  jq '.fit' > "$here/fit.json"
# Fig. 3.7: the line of total transport against impulse over the runs with I ≥ 1 m/s, where
# the seed calls it linear; it crosses zero at the minimum impulse (seed: ≈ 1 m/s).
"$bin" campaign --summarise "$out" --x impulse_m_s --y total_transport_kg_m --fit zero-crossing \
  --fit-x-range 1,1000 | jq '.fit' > "$here/fit-3.7.json"
