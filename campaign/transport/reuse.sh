#!/usr/bin/env bash
# Copies a finished run into another campaign's run folder that holds the same scene
# (spec/campaign.md, "Across sessions"), so it is made once:
#   bash campaign/transport/reuse.sh BINARY SRC_RUN DST_RUN
# SRC_RUN: a run folder with summary.json; DST_RUN: a run folder of a campaign that is not
# running now, with its scene.toml and no summary.json yet. The copy is made only if
# (1) the two scene.toml are the same text once the bed file's path and the keys written at
#     their default (beta_deg = 0.0, alpha_deg = 0.0) are left out, and
# (2) both scenes, cut to 0.02 s, end in the same final_state_hash.
# Then flux.csv (and profiles.csv if there) and summary.json are copied and the campaign's
# manifest.csv and results.csv rebuilt (`campaign --collect`).
set -euo pipefail
bin=$1 src=${2%/} dst=${3%/}
fail() { echo "reuse.sh: $*" >&2; exit 2; }
[ -f "$src/summary.json" ] || fail "$src has no summary.json (not finished)"
[ -f "$dst/scene.toml" ] || fail "$dst has no scene.toml (not a campaign's run folder)"
[ ! -f "$dst/summary.json" ] || fail "$dst is already finished"
campaign=$(dirname "$(dirname "$dst")")
if [ -f "$campaign/campaign.lock" ] && kill -0 "$(cat "$campaign/campaign.lock")" 2>/dev/null; then
  fail "$campaign is being run (campaign.lock): its runner would make the run again"
fi
essential() { grep -v -e '^file = ' -e '^beta_deg = 0\.0$' -e '^alpha_deg = 0\.0$' "$1"; }
diff <(essential "$src/scene.toml") <(essential "$dst/scene.toml") >&2 ||
  fail "the scenes differ beyond the bed path and default keys"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
for side in src dst; do
  sed -e 's/^duration_s = .*/duration_s = 0.02/' -e 's/^checkpoint_interval_s = .*/checkpoint_interval_s = 0.01/' \
    "${!side}/scene.toml" > "$tmp/$side.toml"
  "$bin" run "$tmp/$side.toml" --out "$tmp/$side" --quiet >/dev/null
done
hash() { jq -r .final_state_hash "$tmp/$1/summary.json"; }
[ "$(hash src)" = "$(hash dst)" ] || fail "0.02 s cuts end in different states: $(hash src) and $(hash dst)"
for f in flux.csv profiles.csv summary.json; do
  [ ! -f "$src/$f" ] || cp "$src/$f" "$dst/$f"
done
"$bin" campaign --collect "$campaign" >/dev/null
echo "reuse.sh: $src -> $dst (0.02 s cuts: $(hash src))"
