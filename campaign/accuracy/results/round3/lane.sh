#!/usr/bin/env bash
# Round 3 of the accuracy campaign (spec/accuracy.md): lane a or b.
bin=/tmp/surfdem-top out=/work/campaign-out/accuracy-3 A=/work/main/campaign/accuracy
mkdir -p $out
case $1 in
  a) list="/tmp/round3/k1-ref.toml" ;;
  b) list="/tmp/round3/k1-rest.toml $A/cheap.toml $A/sawtooth-cheap.toml $A/sawtooth-base.toml" ;;
esac
for c in $list; do
  n=$(basename $c .toml)
  nice -n 19 $bin campaign $c --out $out/$n --jobs 1 --quiet > $out/$n.json 2> $out/$n.err || echo "$n failed" >&2
done
