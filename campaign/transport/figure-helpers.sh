# Sourced by the figure scripts.

# draw BINARY OUT DEST NAME PLOT-OPTIONS…: runs `BINARY plot OUT PLOT-OPTIONS…` and copies
# the SVG and PNG it wrote to DEST/NAME.svg and DEST/NAME.png.
draw() {
  local bin=$1 out=$2 dest=$3 name=$4 written f
  shift 4
  # Assigned apart from `local`, so that a failing plot stops the script (set -e).
  written=$("$bin" plot "$out" "$@" | jq -r '.written[]')
  for f in $written; do
    cp "$f" "$dest/$name.${f##*.}"
  done
}

# scene_value OUT KEY [DEFAULT]: KEY's value (the bare key, e.g. u_max_m_s) in the scene of
# the first run folder of the campaign folder OUT, DEFAULT when that scene leaves it out.
scene_value() {
  local first value
  first=$(ls -d "$1"/runs/*/ | head -n 1)
  value=$(sed -n "s/^$2 = //p" "$first/scene.toml")
  echo "${value:-${3:-}}"
}

# table_and_fit BINARY OUT DEST X GROUP Y COLUMNS FIT: DEST/summary.csv (one row a point,
# headed COLUMNS) and DEST/fit.json (`--fit FIT`) of `BINARY campaign --summarise OUT`.
table_and_fit() {
  "$1" campaign --summarise "$2" --x "$4" --group "$5" --y "$6" --table "$3/summary.csv" \
    --columns "$7" --fit "$8" | jq '.fit' > "$3/fit.json"
}
