#!/usr/bin/env bash
# The speed comparisons of spec/fast-path.md ("Targets"), as run on 2026-12-16:
# LAMMPS (../shared/benchmarks/run-lammps.sh) alternated with both surfdem engines on the
# dry benchmark beds, then both engines on the seed-scale coupled scene and on the
# inert-fluid pair. Ratios within one run are the figures to quote (spec/fast-path.md).
#   usage: bash benches/interleaved.sh SURFDEM_BINARY [BED_32000.csv]
# Copy the release binary elsewhere first (a build must not replace it mid-run).
set -eu
S=$1
root=$(cd "$(dirname "$0")/.." && pwd)
B=$root/../shared/benchmarks
j() { python3 -c "import json,sys; d=json.load(sys.stdin); print(d['engine'], '%.3e' % d['particle_steps_per_s'], d['bytes_per_grain'])"; }
for n in 2000 8000; do
  if [ $n = 2000 ]; then ls=20000; ss=10000; else ls=5000; ss=3000; fi
  for r in 1 2 3; do
    echo "N=$n round $r $(bash "$B/run-lammps.sh" $n $ls)"
    for e in reference fast; do
      echo "N=$n round $r surfdem $("$S" bench --bed "$B/bed-$n.csv" --steps $ss --engine $e | j)"
    done
  done
done
if [ $# -ge 2 ]; then
  for r in 1 2 3; do for e in reference fast; do
    echo "N=32000 round $r surfdem $("$S" bench --bed "$2" --steps 300 --warmup 20 --engine $e | j)"
  done; done
fi
for r in 1 2 3; do for e in reference fast; do
  echo "seed-scale round $r $("$S" bench "$root/scenes/seed-scale.toml" --steps 5000 --engine $e | j)"
done; done
for r in 1 2 3; do for e in reference fast; do for f in dry inert; do
  echo "seed-scale-$f round $r $("$S" bench "$root/benches/scenes/seed-scale-$f.toml" --steps 5000 --engine $e | j)"
done; done; done
