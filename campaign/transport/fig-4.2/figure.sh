#!/usr/bin/env bash
# Seed Fig. 4.2 (bottom) from its campaign (campaign/transport/fig-4.2): the onshore
# transport of one King half-sine pulse from rest (U_max = 1.1 m/s, T = 5 s) against the
# along-flow bed slope β (> 0: the pulse runs uphill), mean, 95 % CI and n over seeds.
# King's sloping-bed runs are not available here, so the stand-in is Fig. 3.3's:
# Ribberink (1998) with Swart's f_w (k_s = 2.5 D), its θc = 0.05 moved by the slope as
# eq 4.13 moves it (`surfdem formula critical-shields`, Φ = 26°). Eq 4.13 is written for
# offshore flow (β > 0 lowers θc), so an onshore pulse over β takes θc at −β: uphill
# raises it. Writes summary.csv (beta_deg,tan_beta,transport_mean_kg_m,transport_ci95_kg_m,n),
# reference.csv (per β: θc, Ribberink, ours over Ribberink, ours over our flat bed, the
# same per seed with its 95 % CI (each run over the flat-bed run of its seed and bed:
# figure-helpers.sh, over_flat) and Ribberink over its flat bed), table.md (the same as
# Markdown, for VALIDATION.md) and fig-4.2.{svg,png}: every run, the means with their CIs, and the stand-in every degree
# (ribberink.csv).
# The title names the runs' κ_l (eq 3.11's mixing_length_constant: 0.41 unless the scenes
# set it; spec/fluid.md).
#   bash campaign/transport/fig-4.2/figure.sh BINARY OUT [DEST]
# OUT: the --out folder of campaign.toml or kappa-1.toml (running or finished); DEST: where
# the tables and figure go (default: beside this script).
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
flat=$(awk -F, 'NR > 1 && $1 == 0 { print $3 }' "$dest/summary.csv")
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
over_flat "$out/results.csv" "$tmp/paired" $x "" 0 $y
paired=$tmp/paired.csv
over_flat_summary "$bin" "$tmp/paired" $x "" ${y}_over_flat "$paired" beta_deg,tan_beta,mean,ci95,n
flat_ribberink=$(ribberink 0)
{
  echo "beta_deg,theta_c,ribberink_kg_m,over_ribberink,over_flat,over_flat_per_seed_mean,over_flat_per_seed_ci95,ribberink_over_flat"
  tail -n +2 "$dest/summary.csv" | while IFS=, read -r beta _ mean _; do
    r=$(ribberink "$beta")
    p=$(awk -F, -v b="$beta" '$1 == b { printf "%.3f,%s", $3, ($4 == "" ? "" : sprintf("%.3f", $4)) }' "$paired")
    awk -v b="$beta" -v t="$(theta_c "$beta")" -v r="$r" -v m="$mean" -v f="$flat" -v fr="$flat_ribberink" -v p="${p:-,}" 'BEGIN {
      printf "%s,%.4f,%.4f,%.3f,%s,%s,%.3f\n", b, t, r, m / r, (f == "" ? "" : sprintf("%.3f", m / f)), p, r / fr }'
  done
} > "$dest/reference.csv"
# table.md: summary.csv and reference.csv side by side, as Markdown.
awk -F, 'NR == FNR { if (FNR > 1) cell[$1] = sprintf("%.4f", $3) ($4 == "" ? "" : sprintf(" ± %.4f", $4)) " (" $5 ")"; next }
  FNR == 1 {
    print "| β | onshore transport (kg/m), mean ± 95 % CI (n) | θc (eq 4.13, onshore) | Ribberink (kg/m) | ours / Ribberink | ours / our flat bed | the same per seed, mean ± 95 % CI | Ribberink / its flat bed |"
    print "|---|---|---|---|---|---|---|---|"
    next
  }
  { print "| " $1 "° | " cell[$1] " | " $2 " | " $3 " | " $4 " | " ($5 == "" ? "—" : $5) " | " \
      ($6 == "" ? "—" : $6 ($7 == "" ? "" : " ± " $7)) " | " $8 " |" }
' "$dest/summary.csv" "$dest/reference.csv" > "$dest/table.md"
{ echo x,y; for beta in $(seq -10 10); do echo "$beta,$(ribberink "$beta")"; done; } > "$dest/ribberink.csv"
kappa=$(scene_value "$out" mixing_length_constant 0.41)
draw "$bin" "$out" "$dest" fig-4.2 --x $x --y $y --period 0 \
  --reference-csv "$dest/ribberink.csv" \
  --reference-label "Ribberink (1998), Swart f_w, θc(β) of eq 4.13" \
  --title "King pulse on a slope, U_max = $u m/s, T = 5 s, κ_l = $kappa (seed Fig. 4.2 bottom)" \
  --x-label "bed slope β (degrees; > 0: the pulse runs uphill)" --y-label "onshore transport of the pulse (kg/m)"
