# Sourced by fig-3.3/figure.sh.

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
