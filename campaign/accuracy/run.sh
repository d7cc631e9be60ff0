#!/usr/bin/env bash
# Runs the accuracy-cost campaigns (spec/accuracy.md) in two lanes, one scene per core:
#   bash campaign/accuracy/run.sh BINARY OUT a &   bash campaign/accuracy/run.sh BINARY OUT b &
# BINARY is a copied release build (cp target/release/surfdem /tmp/surfdem); OUT/<campaign>/
# gets each campaign's runs, manifest.csv and results.csv. Rerunning resumes (checkpoints).
# Lane a: k1 (its 1e4 runs are the base; the seed's 1e5 is the reference); lane b: the
# column height, the cheaper settings, then the larger domains.
set -euo pipefail
bin=$1 out=$2 lane=$3
here=$(cd "$(dirname "$0")" && pwd)
case $lane in
  a) list="k1 steps-60 length" ;;
  b) list="height steps-15 depth slab-2mm slab-0.5mm width" ;;
  *) echo "lane a or b" >&2; exit 2 ;;
esac
for c in $list; do
  mkdir -p "$out"
  nice -n 19 "$bin" campaign "$here/$c.toml" --out "$out/$c" --jobs 1 --quiet >"$out/$c.json" 2>"$out/$c.err" || echo "$c failed: see $out/$c.err" >&2
done
