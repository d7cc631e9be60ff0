#!/bin/bash
# run.sh BIN NAME BASE.toml REPEATS key=value ... : one `surfdem repose` run of a variant of a
# bundled scene, into campaign/out/NAME (scene copy kept there). One process at a time, nice 10.
bin=$1; name=$2; base=$3; reps=$4; shift 4
cd "$(dirname "$0")/.."
out=campaign/out/$name
mkdir -p "$out"
campaign/make_scene.sh "$base" "$@" > "$out/scene.toml"
nice -n 10 "$bin" repose "$out/scene.toml" --out "$out" --repeats "$reps" --threads 2 > "$out/stdout.json" 2> "$out/log.txt"
echo "$name rc=$? $(date +%T)" >> campaign/out/done.txt
