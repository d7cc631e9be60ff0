#!/usr/bin/env bash
# The transport campaigns in priority order (issue 14), two runs at once, each into its
# folder in the work tree (spec/campaign.md, "Across sessions"): FIG/NAME.toml runs into
# FIG/out, or FIG/out-NAME when NAME is not "campaign", or FIG/OUT when the line names OUT
# after the file (a part of a campaign run into its folder). A campaign starts as soon as
# the one before it has started its last run and a core is free, so no core waits for a
# campaign's last run (for that run's length, three runs share the two cores). Finished
# runs are skipped, so the same command goes on where the last session stopped. Commit the
# out folders as runs finish (git add campaign/transport/*/out*).
#   setsid nohup bash campaign/transport/queue.sh BINARY [LIST] > LOG 2>&1 < /dev/null &
# BINARY: a copied release binary (never target/release itself); LIST: campaign files, one a
# line, optionally followed by its out folder, '#' comments (default queue.list beside
# this script). With DEADLINE=TIME (UTC, e.g. 2026-12-22T13:10:00Z) in the environment,
# each campaign starts only the runs that can end by then (`campaign --deadline`, at the
# speed of its folder's slowest finished run, or RATE particle-steps/s when set), so the
# session's last hour goes to the short runs further down the list.
set -uo pipefail
bin=$1
here=$(cd "$(dirname "$0")" && pwd)
list=${2:-$here/queue.list}
jobs=2
limit=()
[ -z "${DEADLINE:-}" ] || limit=(--deadline "$DEADLINE")
[ -z "${RATE:-}" ] || limit+=(--rate "$RATE")
# rows OUT STATUS: the runs of OUT's manifest with that status (0 before it exists).
rows() {
  local n
  n=$(grep -c ",$2," "$1/manifest.csv" 2>/dev/null)
  echo "${n:-0}"
}
grep -v '^\s*\(#\|$\)' "$list" | {
  outs=() pids=() stamp=$(mktemp)
  trap 'rm -f "$stamp"' EXIT
  while read -r file folder _; do
    toml=$here/$file
    name=$(basename "$toml" .toml)
    out=$(dirname "$toml")/out
    [ "$name" = campaign ] || out=$out-$name
    case $folder in '' | '#'*) ;; *) out=$(dirname "$toml")/$folder ;; esac
    # Wait until the campaign before has no pending run and the live ones leave a core free.
    while [ ${#pids[@]} -gt 0 ]; do
      running=0 last=$((${#pids[@]} - 1))
      for k in "${!pids[@]}"; do
        kill -0 "${pids[$k]}" 2>/dev/null && running=$((running + $(rows "${outs[$k]}" running)))
      done
      kill -0 "${pids[$last]}" 2>/dev/null || break
      # Its manifest is its own once written after the runner started (stamp).
      [ "${outs[$last]}/manifest.csv" -nt "$stamp" ] && [ "$(rows "${outs[$last]}" pending)" -eq 0 ] &&
        [ "$running" -lt $jobs ] && break
      sleep 20
    done
    echo "queue: $file -> ${out#"$here"/} ($(date -u +%FT%TZ))"
    touch "$stamp"
    sleep 1
    { nice -n 10 "$bin" campaign "$toml" --out "$out" --jobs $jobs --quiet "${limit[@]}" ||
        echo "queue: $file exited with $? ($(date -u +%FT%TZ))"; } &
    outs+=("$out") pids+=($!)
  done
  wait
}
