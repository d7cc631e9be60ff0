#!/bin/bash
# run.sh BIN NAME BASE.toml REPEATS KEY=VALUE ... : one `surfdem repose` run of a variant of a
# bundled scene (each KEY=VALUE a `--set`, KEY dotted as the scene nests it), into
# campaign/out/NAME, where surfdem writes the scene as run. One process at a time, nice 10.
bin=$1; name=$2; base=$3; reps=$4; shift 4
cd "$(dirname "$0")/.."
out=campaign/out/$name
mkdir -p "$out"
set_args=(); for kv in "$@"; do set_args+=(--set "$kv"); done
nice -n 10 "$bin" repose "$base" "${set_args[@]}" --out "$out" --repeats "$reps" --threads 2 > "$out/stdout.json" 2> "$out/log.txt"
echo "$name rc=$? $(date +%T)" >> campaign/out/done.txt
