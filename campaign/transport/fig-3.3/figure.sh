#!/usr/bin/env bash
# Seed Fig. 3.3 / 4.2 (top) from its campaigns: summary.csv (κ_l = 0.41, the default) and
# summary-kappa-1.csv (κ_l = 1), reference.csv (the quasi-steady King stand-ins and the
# ratio simulated / Ribberink per U_max: spec/transport-laws.md), fit-ribberink.json
# (Φ = m (θ′ − θc)^1.65 fitted to each reading: `campaign --fit ribberink`) and the figure
# fig-3.3.{svg,png}: every run, the mean with its 95 % CI per reading, Ribberink (1998) and
# Wilson (1987);
# series.{svg,png}: the pulses of seed 1, u∞ and q_x against time, one line a U_max.
#   bash campaign/transport/fig-3.3/figure.sh BINARY OUT [OUT_KAPPA_1]
# OUT, OUT_KAPPA_1: the --out folders of campaign.toml and kappa-1.toml (running or
# finished). Without OUT_KAPPA_1, or before it has a finished run, summary-kappa-1.csv is
# the first runs' table (first-runs/summary-kappa-1.csv: κ_l = 1, seed 1, folders lost),
# so reference.csv keeps its ratio, and the figure leaves κ_l = 1 out (it draws run folders).
set -euo pipefail
bin=$1 out=$2 k1=${3:-}
[ -n "$k1" ] && [ -s "$k1/results.csv" ] || k1=""
here=$(cd "$(dirname "$0")" && pwd)
source "$here/../figure-helpers.sh"
x=forcing.king_half_sine.u_max_m_s y=onshore_transport_kg_m
columns=u_max_m_s,transport_mean_kg_m,transport_ci95_kg_m,n
"$bin" campaign --summarise "$out" --x $x --y $y --period 0 --table "$here/summary.csv" --columns $columns >/dev/null
if [ -n "$k1" ]; then
  "$bin" campaign --summarise "$k1" --x $x --y $y --period 0 --table "$here/summary-kappa-1.csv" --columns $columns >/dev/null
else
  cp "$here/first-runs/summary-kappa-1.csv" "$here/summary-kappa-1.csv"
fi
# Per U_max: Ribberink and Wilson for the same pulse, and each reading's mean / Ribberink.
mean_at() { awk -F, -v u="$2" 'NR > 1 && $1 == u { print $2 }' "$1"; }
{
  echo "u_max_m_s,ribberink_kg_m,wilson_kg_m,kappa_0.41_over_ribberink,kappa_1_over_ribberink"
  for u in $(tail -n +2 "$here/summary.csv" "$here/summary-kappa-1.csv" | awk -F, 'NF > 1 { print $1 }' | sort -gu); do
    r=$("$bin" formula half-sine-transport --u-max "$u" | jq .transport_kg_m)
    w=$("$bin" formula half-sine-transport --u-max "$u" --law wilson | jq .transport_kg_m)
    a=$(mean_at "$here/summary.csv" "$u") b=$(mean_at "$here/summary-kappa-1.csv" "$u")
    ratio() { [ -n "$1" ] && awk -v m="$1" -v r="$r" 'BEGIN { printf "%.3f", m / r }'; }
    printf '%s,%.4f,%.4f,%s,%s\n' "$u" "$r" "$w" "$(ratio "$a")" "$(ratio "$b")"
  done
} > "$here/reference.csv"
# Ribberink's form with its threshold and coefficient fitted to each reading's means
# (`campaign --summarise --fit ribberink`); κ_l = 1 before its remake: the first runs' fit.
fit() { "$bin" campaign --summarise "$1" --x $x --y $y --period 0 --fit ribberink | jq '.fit.lines[0]'; }
if [ -n "$k1" ]; then k1_fit=$(fit "$k1"); else k1_fit=$(cat "$here/first-runs/fit-ribberink-kappa-1.json"); fi
jq -n --argjson a "$(fit "$out")" --argjson b "$k1_fit" '{"summary.csv": $a, "summary-kappa-1.csv": $b}' > "$here/fit-ribberink.json"
draw "$bin" "$out" "$here" fig-3.3 ${k1:+--pool "$k1"} --x $x --y $y --period 0 --group fluid.mixing_length_constant \
  --reference "half-sine-transport --u-max {x}" --reference-field transport_kg_m \
  --reference-label "Ribberink (1998) with Swart f_w, k_s = 2.5 D" \
  --reference "half-sine-transport --u-max {x} --law wilson" --reference-field transport_kg_m \
  --reference-label "Wilson (1987) with Swart f_w, k_s = 2.5 D" \
  --title "King half-sine pulse from rest (T = 5 s, seed Fig. 3.3)" \
  --x-label "U_max (m/s)" --y-label "onshore transport of the pulse (kg/m)"
# The pulses themselves: u∞ and q_x of seed 1 against time, one line a U_max (κ_l = 0.41).
draw "$bin" "$out" "$here" series --series $x --select run.steps_per_collision=15 --period 0 \
  --title "King half-sine pulses from rest, κ_l = 0.41 (seed 1)"
