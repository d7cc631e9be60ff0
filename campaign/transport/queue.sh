#!/usr/bin/env bash
# The transport campaigns in priority order (issue 14), one after another, two runs at once,
# each into its folder in the work tree (spec/campaign.md, "Across sessions"): FIG/NAME.toml
# runs into FIG/out, or FIG/out-NAME when NAME is not "campaign". Finished runs are skipped,
# so the same command goes on where the last session stopped. Commit the out folders as runs
# finish (git add campaign/transport/*/out*).
#   setsid nohup bash campaign/transport/queue.sh BINARY [LIST] > LOG 2>&1 < /dev/null &
# BINARY: a copied release binary (never target/release itself); LIST: campaign files, one a
# line, '#' comments (default queue.list beside this script).
set -uo pipefail
bin=$1
here=$(cd "$(dirname "$0")" && pwd)
list=${2:-$here/queue.list}
grep -v '^\s*\(#\|$\)' "$list" | while read -r file _; do
  toml=$here/$file
  name=$(basename "$toml" .toml)
  out=$(dirname "$toml")/out
  [ "$name" = campaign ] || out=$out-$name
  echo "queue: $file -> ${out#"$here"/} ($(date -u +%FT%TZ))"
  nice -n 10 "$bin" campaign "$toml" --out "$out" --jobs 2 --quiet ||
    echo "queue: $file exited with $? ($(date -u +%FT%TZ))"
done
