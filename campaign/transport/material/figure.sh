#!/usr/bin/env bash
# Seed §3.3.3.1 from its campaigns (restitution.toml, friction.toml): the onshore transport
# of King's pulse from rest (U_max = 1.1 m/s, T = 5 s; period 0) against e and against μ.
# Writes summary-restitution.csv and summary-friction.csv (the value, mean, 95 % CI, n over
# seeds), table.md (per value: the mean ± CI (n), its ratio to the baseline e = 0.6 or
# μ = 1, and the difference from the baseline with the interval √(CI² + CI_baseline²),
# which a difference inside it does not tell from zero) and fig-{restitution,friction}.{svg,png}:
# every run, the means and the baseline's mean as a line.
#   bash campaign/transport/material/figure.sh BINARY OUT_RESTITUTION OUT_FRICTION
# OUT_*: the --out folders of restitution.toml and friction.toml (running or finished).
set -euo pipefail
bin=$1 restitution=$2 friction=$3
here=$(cd "$(dirname "$0")" && pwd)
source "$here/../figure-helpers.sh"
y=onshore_transport_kg_m
{
  echo "| parameter | value | onshore transport (kg/m), mean ± 95 % CI (n) | over the baseline | difference from the baseline (kg/m) |"
  echo "|---|---|---|---|---|"
  for case in restitution friction; do
    out=${!case} base=0.6 symbol=e label="coefficient of restitution e"
    [ $case = restitution ] || { base=1 symbol=μ label="friction coefficient μ"; }
    "$bin" campaign --summarise "$out" --x material.$case --y $y --period 0 \
      --table "$here/summary-$case.csv" --columns $case,transport_mean_kg_m,transport_ci95_kg_m,n >/dev/null
    read -r bm bc < <(awk -F, -v b=$base 'NR > 1 && $1 == b { print $2, ($3 == "" ? 0 : $3) }' "$here/summary-$case.csv") || true
    awk -F, -v s="$symbol" -v b=$base -v bm="${bm:-}" -v bc="${bc:-}" 'NR > 1 {
      c = ($3 == "" ? "" : sprintf(" ± %.4f", $3))
      ratio = "—"; diff = "—"
      if (bm != "" && $1 != b) {
        if (bm != 0) ratio = sprintf("%.2f", $2 / bm)
        w = sqrt(($3 == "" ? 0 : $3) ^ 2 + bc ^ 2)
        diff = sprintf("%+.4f ± %.4f (%s)", $2 - bm, w, (($2 - bm) ^ 2 > w ^ 2) ? "beyond it" : "within it")
      }
      print "| " s " | " $1 ($1 == b ? " (baseline)" : "") " | " sprintf("%.4f", $2) c " (" $4 ") | " ratio " | " diff " |"
    }' "$here/summary-$case.csv"
    line=()
    [ -z "${bm:-}" ] || line=(--reference-hline "$bm" --reference-label "the baseline's mean, $symbol = $base")
    draw "$bin" "$out" "$here" fig-$case --x material.$case --y $y --period 0 "${line[@]}" \
      --title "King pulse (U_max = 1.1 m/s, T = 5 s) against $symbol (seed §3.3.3.1)" \
      --x-label "$label" --y-label "onshore transport of the pulse (kg/m)"
    unset bm bc
  done
} > "$here/table.md"
