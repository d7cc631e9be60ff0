#!/usr/bin/env bash
# Seed Fig. 3.3 / 4.2 (top) from its campaigns: summary.csv (κ_l = 0.41, the default) and
# summary-kappa-1.csv (κ_l = 1), reference.csv (the quasi-steady King stand-ins and the
# ratio simulated / Ribberink per U_max: spec/transport-laws.md), fit-ribberink.json
# (Φ = m (θ′ − θc)^1.65 fitted to each reading: `campaign --fit ribberink`). The plots
# (fig-3.3.{svg,png} and series.{svg,png}) are `surfdem figure campaign/transport/fig-3.3`'s
# (figure.toml).
#   bash campaign/transport/fig-3.3/figure.sh BINARY OUT [OUT_KAPPA_1]
# OUT, OUT_KAPPA_1: the --out folders of campaign.toml and kappa-1.toml (running or
# finished). Without OUT_KAPPA_1, or before it has a finished run, summary-kappa-1.csv is
# the first runs' table (first-runs/summary-kappa-1.csv: κ_l = 1, seed 1, folders lost),
# so reference.csv keeps its ratio.
set -euo pipefail
bin=$1 out=$2 k1=${3:-}
[ -n "$k1" ] && [ -s "$k1/results.csv" ] || k1=""
here=$(cd "$(dirname "$0")" && pwd)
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
