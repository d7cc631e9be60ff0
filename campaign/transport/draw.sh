# Sourced by the figure scripts: draw BINARY OUT DEST NAME PLOT-OPTIONS… runs
# `BINARY plot OUT PLOT-OPTIONS…` and copies the SVG and PNG it wrote to DEST/NAME.svg and
# DEST/NAME.png.
draw() {
  local bin=$1 out=$2 dest=$3 name=$4
  shift 4
  local f
  for f in $("$bin" plot "$out" "$@" | jq -r '.written[]'); do
    cp "$f" "$dest/$name.${f##*.}"
  done
}
