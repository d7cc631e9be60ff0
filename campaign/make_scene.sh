#!/bin/bash
# make_scene.sh BASE.toml key=value ... > OUT.toml : copy of a bundled scene with top-level or
# [table] keys replaced (by key name; each key name is unique in the repose scenes).
base=$1; shift
cp "$base" /tmp/make_scene.$$
for kv in "$@"; do
  k=${kv%%=*}; v=${kv#*=}
  sed -i "s|^$k = [^#]*|$k = $v   |" /tmp/make_scene.$$
done
cat /tmp/make_scene.$$; rm -f /tmp/make_scene.$$
