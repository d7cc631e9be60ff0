#!/usr/bin/env bash
# Seed Fig. 4.4 (bottom) / eq 4.2 from its campaign: summary.csv (per waveform and α the
# mean transverse fraction q_t/q_c with its 95 % CI and n), fit.json (eq 4.2's k through
# the origin per waveform and over all runs, with its 95 % interval) and fig-4.4.{svg,png}:
# every run, the means, and eq 4.2 with the seed's k = 0.5.
#   bash campaign/transport/fig-4.4/figure.sh BINARY OUT
# OUT: the --out folder of campaign.toml (running or finished).
set -euo pipefail
bin=$1 out=$2
here=$(cd "$(dirname "$0")" && pwd)
source "$here/../figure-helpers.sh"
x=domain.alpha_deg group=forcing.eq_2_1.phi_deg y=transverse_fraction
table_and_fit "$bin" "$out" "$here" $x $group $y \
  phi_deg,alpha_deg,tan_alpha,transverse_fraction_mean,transverse_fraction_ci95,n eq-4.2
draw "$bin" "$out" "$here" fig-4.4 --x $x --y $y --group $group \
  --reference "transverse-flux --alpha-deg {x} --total-flux 1" --reference-field transverse_flux \
  --reference-label "seed eq 4.2, q_t = 0.5 α q_c" \
  --title "Transport down a transverse slope (eq 2.1, T = 6 s, U_max = 1 m/s; seed Fig. 4.4)" \
  --x-label "transverse bed slope α (°)" \
  --y-label "q_t / q_c (transverse over total transport)"
