#!/usr/bin/env bash
# Round 3, second half: lane a waits for k1 = 1e5 seed 2, stops its campaign (seed 3 is
# left for a later session) and runs the sawtooth at the base settings; lane b waits for
# the cheap King campaign and runs the sawtooth at the cheap settings.
bin=/tmp/surfdem-top out=/work/campaign-out/accuracy-3 A=/work/main/campaign/accuracy
case $1 in
  a) until grep -q '"k1_n_m=100000,seed=2",100000,2,done' $out/k1-ref/manifest.csv; do sleep 20; done
     sleep 5; pkill -f "k1-ref.toml --out"; sleep 5
     list="$A/sawtooth-base.toml" ;;
  b) while pgrep -f "cheap.toml --out $out/cheap " >/dev/null; do sleep 20; done
     list="$A/sawtooth-cheap.toml" ;;
esac
for c in $list; do
  n=$(basename $c .toml)
  nice -n 19 $bin campaign $c --out $out/$n --jobs 1 --quiet > $out/$n.json 2> $out/$n.err || echo "$n failed" >&2
done
