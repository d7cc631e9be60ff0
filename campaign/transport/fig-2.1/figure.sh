#!/usr/bin/env bash
# Seed Fig. 2.1-style snapshot from campaign.toml: a side view of the grains at t = 1.0 s
# of the King pulse, grains wider than 1.5 mm shaded, slab velocities as arrows
# (snapshot.{svg,png}), and the run's profiles (profiles.{svg,png}).
#   bash campaign/transport/fig-2.1/figure.sh BINARY WORK
# WORK: a scratch folder (created; the run and its VTK frames stay there, uncommitted).
set -euo pipefail
bin=$1 work=$2
here=$(cd "$(dirname "$0")" && pwd)
"$bin" campaign "$here/campaign.toml" --out "$work/expanded" --emit slurm > /dev/null
scene=$(ls -d "$work"/expanded/runs/*/ | head -1)scene.toml
[ -f "$work/run/summary.json" ] || "$bin" run "$scene" --out "$work/run" --vtk --quiet > /dev/null
for f in $("$bin" plot "$work/run" --snapshot --time 1.0 | jq -r '.written[]'); do
  case $f in *snapshot.*|*profiles.*) cp "$f" "$here/${f##*/}" ;; esac
done
