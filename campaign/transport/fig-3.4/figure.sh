#!/usr/bin/env bash
# Seed Fig. 3.4 from its campaigns (king.toml, sawtooth.toml): the time-averaged transport
# rate (net flux, kg m⁻¹ s⁻¹) against N_z, the concentration that fixes the mixing length's
# origin (eq 3.11, fluid.mixing_threshold). Circles of the seed: King's pulse (T = 6 s,
# U_max = 1 m/s, one period from rest: period 0); triangles: the sawtooth's second period.
# Writes summary-king.csv and summary-sawtooth.csv (n_z, mean, 95 % CI, n over seeds),
# table.md (both rates per N_z and each over its value at N_z = 0.4, the default) and
# fig-3.4-{king,sawtooth}.{svg,png}: every run, the means, and the default's mean as a line.
#   bash campaign/transport/fig-3.4/figure.sh BINARY OUT_KING OUT_SAWTOOTH
# OUT_*: the --out folders of king.toml and sawtooth.toml (running or finished).
set -euo pipefail
bin=$1 king=$2 saw=$3
here=$(cd "$(dirname "$0")" && pwd)
source "$here/../figure-helpers.sh"
x=fluid.mixing_threshold y=net_flux_kg_m_s default=0.4
columns=n_z,rate_mean_kg_m_s,rate_ci95_kg_m_s,n
"$bin" campaign --summarise "$king" --x $x --y $y --period 0 --table "$here/summary-king.csv" \
  --columns $columns >/dev/null
"$bin" campaign --summarise "$saw" --x $x --y $y --table "$here/summary-sawtooth.csv" \
  --columns $columns >/dev/null
# at_default TABLE: the mean at N_z = 0.4 (empty before that run has finished).
at_default() { awk -F, -v d=$default 'NR > 1 && $1 == d { print $2 }' "$1"; }
# table.md: per N_z both rates, mean ± 95 % CI (n), and each over its N_z = 0.4 mean.
# cell TABLE NZ: "mean ± ci (n) | mean over the default's", or "— | —" without that run.
cell() {
  awk -F, -v z="$2" -v d="$(at_default "$1")" 'NR > 1 && $1 == z {
    printf "%.4f%s (%s) | %s", $2, ($3 == "" ? "" : sprintf(" ± %.4f", $3)), $4, (d == "" ? "—" : sprintf("%.2f", $2 / d)); found = 1 }
    END { if (!found) printf "— | —" }' "$1"
}
{
  echo "| N_z | King pulse, kg m⁻¹ s⁻¹ (n) | over N_z = 0.4 | sawtooth, kg m⁻¹ s⁻¹ (n) | over N_z = 0.4 |"
  echo "|---|---|---|---|---|"
  for z in $(tail -q -n +2 "$here/summary-king.csv" "$here/summary-sawtooth.csv" | cut -d, -f1 | sort -n -u); do
    echo "| $z | $(cell "$here/summary-king.csv" "$z") | $(cell "$here/summary-sawtooth.csv" "$z") |"
  done
} > "$here/table.md"
for case in king sawtooth; do
  out=$king period=(--period 0) what="King pulse from rest"
  if [ $case = sawtooth ]; then
    out=$saw period=() what="sawtooth, second period"
  fi
  line=()
  d=$(at_default "$here/summary-$case.csv")
  [ -z "$d" ] || line=(--reference-hline "$d" --reference-label "the mean at N_z = 0.4, the default (§3.3.3.3)")
  draw "$bin" "$out" "$here" fig-3.4-$case --x $x --y $y "${period[@]}" "${line[@]}" \
    --title "Rate against N_z, $what, T = 6 s, U_max = 1 m/s (seed Fig. 3.4)" \
    --x-label "N_z, the solids fraction at the mixing length's origin (eq 3.11)" \
    --y-label "time-averaged transport rate (kg m⁻¹ s⁻¹)" --y-from-zero
done
