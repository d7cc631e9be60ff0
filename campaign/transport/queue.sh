#!/usr/bin/env bash
# The transport campaigns of queue.list in priority order (issue 14), two runs at once over
# all of them (`surfdem campaign --queue`, spec/campaign.md, "Queues"), each into its folder
# in the work tree (spec/campaign.md, "Across sessions"). Finished runs are skipped, so the
# same command goes on where the last session stopped. Commit the out folders as runs
# finish (git add campaign/transport/*/out*).
#   setsid nohup bash campaign/transport/queue.sh BINARY [LIST] > LOG 2>&1 < /dev/null &
# BINARY: a copied campaign build (never target/ itself; spec/golden.md, "The campaign
# build"): RUSTFLAGS="-C target-cpu=x86-64-v3" cargo build --profile campaign, then copy
# target/campaign/surfdem (a release binary gives the same bytes, slower); LIST: lines
# CAMPAIGN.toml OUT_DIR relative to it (default queue.list beside this script). With
# DEADLINE=TIME (UTC, e.g. 2026-12-22T13:10:00Z) in the environment, only the runs that can
# end by then start (`campaign --deadline`, at the speed of each folder's slowest finished
# run, or RATE particle-steps/s when set), so the session's last hour goes to the short runs
# further down the list (RATE: 4.6e6 for seed-scale spheres, 3.0e6 for the quick-start beds,
# the campaign medians of spec/fast-path.md, "Campaign cost per period"). JOBS=N (default 2) runs N at once, e.g. JOBS=1 for two queues side
# by side, one a core. The log gets a line at each finished run.
set -euo pipefail
bin=$1
here=$(cd "$(dirname "$0")" && pwd)
list=${2:-$here/queue.list}
# An absolute list, so that the run scenes' bed paths are spelled as committed.
list=$(cd "$(dirname "$list")" && pwd)/$(basename "$list")
limit=()
[ -z "${DEADLINE:-}" ] || limit=(--deadline "$DEADLINE")
[ -z "${RATE:-}" ] || limit+=(--rate "$RATE")
echo "queue: $list ($(date -u +%FT%TZ))"
exec nice -n 10 "$bin" campaign --queue "$list" --jobs "${JOBS:-2}" "${limit[@]}"
