# Sourced by the figure scripts.

# draw BINARY OUT DEST NAME PLOT-OPTIONS…: runs `BINARY plot OUT PLOT-OPTIONS…` and copies
# the SVG and PNG it wrote to DEST/NAME.svg and DEST/NAME.png.
draw() {
  local bin=$1 out=$2 dest=$3 name=$4
  shift 4
  local f
  for f in $("$bin" plot "$out" "$@" | jq -r '.written[]'); do
    cp "$f" "$dest/$name.${f##*.}"
  done
}

# table_and_fit BINARY OUT DEST X GROUP Y COLUMNS FIT: DEST/summary.csv (one row a point,
# headed COLUMNS) and DEST/fit.json (`--fit FIT`) of `BINARY campaign --summarise OUT`.
table_and_fit() {
  "$1" campaign --summarise "$2" --x "$4" --group "$5" --y "$6" --table "$3/summary.csv" \
    --columns "$7" --fit "$8" | jq '.fit' > "$3/fit.json"
}
