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

# over_flat RESULTS DIR SLOPE GROUP PERIOD COLUMN…: writes DIR/results.csv, one row a run
# of RESULTS (a campaign's results.csv) with each COLUMN (the run's mean over its
# non-transient periods, or its period PERIOD alone when PERIOD is not empty) over that of
# the run at SLOPE = 0 with the same seed and GROUP value (GROUP empty: the seed alone), as
# COLUMN_over_flat, so that `campaign --summarise DIR --x SLOPE [--group GROUP]` gives each
# ratio's mean and 95 % CI over seeds. A seed shifts the bed the same way on every slope, so
# each ratio is of two runs on one bed: the pairing takes out the bed-to-bed scatter that a
# ratio of two means carries.
over_flat() {
  local results=$1 dir=$2 slope=$3 group=$4 period=$5
  shift 5
  mkdir -p "$dir"
  awk -F, -v slope="$slope" -v group="$group" -v period="$period" -v columns="$*" '
    # The run name, first, is quoted and holds commas: it is not needed, so it is dropped.
    { sub(/^"[^"]*",/, "-,") }
    NR == 1 {
      for (i = 1; i <= NF; i++) c[$i] = i
      n = split(columns, col, " ")
      next
    }
    period == "" ? $c["transient"] != "true" : $c["period"] == period {
      g = group == "" ? "" : $c[group]
      k = g SUBSEP ($c[slope] + 0) SUBSEP $c["seed"]  # + 0: "0.0" is the flat bed too
      for (j = 1; j <= n; j++)
        if ($c[col[j]] != "") { sum[k, j] += $c[col[j]]; cnt[k, j]++ }
      runs[k] = 1
    }
    END {
      head = "name," slope (group == "" ? "" : "," group) ",seed,period,transient"
      for (j = 1; j <= n; j++) head = head "," col[j] "_over_flat"
      print head
      for (k in runs) {
        split(k, f, SUBSEP)
        flat = f[1] SUBSEP 0 SUBSEP f[3]
        line = "group=" f[1] ";slope=" f[2] ";seed=" f[3] "," f[2] (group == "" ? "" : "," f[1]) "," f[3] ",1,false"
        for (j = 1; j <= n; j++) {
          r = ""
          if (cnt[k, j] && cnt[flat, j] && sum[flat, j] != 0)
            r = (sum[k, j] / cnt[k, j]) / (sum[flat, j] / cnt[flat, j])
          line = line "," r
        }
        print line
      }
    }
  ' "$results" > "$dir/results.csv"
}

# over_flat_summary BINARY DIR SLOPE GROUP Y TABLE COLUMNS: the mean and 95 % CI over seeds
# of over_flat's ratio Y (`BINARY campaign --summarise DIR`, grouped by GROUP unless it is
# empty) into TABLE, headed COLUMNS; TABLE is left empty when no run has that ratio (no
# flat-bed run yet, or a value no run reaches, e.g. φ = 0's offshore onset).
over_flat_summary() {
  local bin=$1 dir=$2 slope=$3 group=$4 y=$5 table=$6 columns=$7
  if awk -F, -v y="$y" 'NR == 1 { for (i = 1; i <= NF; i++) if ($i == y) c = i; next }
      c && $c != "" { found = 1 } END { exit !found }' "$dir/results.csv"; then
    "$bin" campaign --summarise "$dir" --x "$slope" ${group:+--group "$group"} --y "$y" \
      --table "$table" --columns "$columns" >/dev/null
  else
    : > "$table"
  fi
}
