#!/usr/bin/env bash
# `surfdem campaign --emit slurm` on a real single-node Slurm (spec/campaign.md):
# a three-run campaign is submitted as a job array, collected, and its final-state
# hashes compared with the same campaign run directly. Needs a running Slurm
# (campaign/slurm/start-local-slurm.sh) and a surfdem binary (argument 1).
#   bash campaign/slurm/demo.sh /tmp/surfdem
set -eu
surfdem=$(realpath "$1")
root=$(cd "$(dirname "$0")/../.." && pwd)
work=$(mktemp -d)
cd "$work"
cat > c.toml <<TOML
base = "$root/scenes/quickstart.toml"
[sweep]
"domain.beta_deg" = [0.0, 5.0, 10.0]
"run.duration_s" = [0.006]
"run.checkpoint_interval_s" = [0.001]
TOML
"$surfdem" campaign c.toml --out array --emit slurm
sbatch --wait array/campaign.slurm
"$surfdem" campaign --collect array
"$surfdem" campaign c.toml --out local --quiet >/dev/null
hashes() { tail -n +2 "$1/manifest.csv" | awk -F, '{print $NF}'; }
if diff <(hashes array) <(hashes local); then
  echo "Slurm array and direct campaign: the same final-state hashes ($work)"
  hashes array
else
  echo "hashes differ ($work)" >&2
  exit 1
fi
