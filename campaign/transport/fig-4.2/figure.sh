#!/usr/bin/env bash
# Seed Fig. 4.2 (bottom), the drawing: fig-4.2.{svg,png} with every run, the means with their
# CIs, and the stand-in every degree (ribberink.csv: Ribberink (1998) with Swart's f_w,
# θc of eq 4.13 at −β, `surfdem formula`), and summary.csv (beta_deg,tan_beta,
# transport_mean_kg_m,transport_ci95_kg_m,n). The tables (table.md, kappa-1/table.md) are
# made by `surfdem figure campaign/transport/fig-4.2` from figure.toml (spec/figures.md).
# The title names the runs' κ_l (eq 3.11's mixing_length_constant: 0.41 unless the scenes
# set it; spec/fluid.md).
#   bash campaign/transport/fig-4.2/figure.sh BINARY OUT [DEST]
# OUT: the --out folder of campaign.toml or kappa-1.toml (running or finished); DEST: where
# the figure goes (default: beside this script).
set -euo pipefail
bin=$1 out=$2
here=$(cd "$(dirname "$0")" && pwd)
dest=${3:-$here}
source "$here/../figure-helpers.sh"
x=domain.beta_deg y=onshore_transport_kg_m u=1.1
"$bin" campaign --summarise "$out" --x $x --y $y --period 0 --table "$dest/summary.csv" \
  --columns beta_deg,tan_beta,transport_mean_kg_m,transport_ci95_kg_m,n >/dev/null
theta_c() { "$bin" formula critical-shields --beta-deg "$(awk -v b="$1" 'BEGIN { print -b }')" | jq .theta_c; }
ribberink() { "$bin" formula half-sine-transport --u-max $u --theta-c "$(theta_c "$1")" | jq .transport_kg_m; }
{ echo x,y; for beta in $(seq -10 10); do echo "$beta,$(ribberink "$beta")"; done; } > "$dest/ribberink.csv"
kappa=$(scene_value "$out" mixing_length_constant 0.41)
draw "$bin" "$out" "$dest" fig-4.2 --x $x --y $y --period 0 \
  --reference-csv "$dest/ribberink.csv" \
  --reference-label "Ribberink (1998), Swart f_w, θc(β) of eq 4.13" \
  --title "King pulse on a slope, U_max = $u m/s, T = 5 s, κ_l = $kappa (seed Fig. 4.2 bottom)" \
  --x-label "bed slope β (degrees; > 0: the pulse runs uphill)" --y-label "onshore transport of the pulse (kg/m)"
