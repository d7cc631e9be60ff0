#!/usr/bin/env python3
"""pool.py OUT DIR... : one repose folder OUT whose repose.csv holds the rows of every DIR's
repose.csv (same columns), so that `surfdem plot OUT` draws all shapes in one Fig. 5.4."""
import csv, os, sys

out, dirs = sys.argv[1], sys.argv[2:]
header, rows = None, []
for d in dirs:
    with open(os.path.join(d, "repose.csv")) as f:
        r = csv.reader(f)
        h = next(r)
        if header is None:
            header = h
        elif h != header:
            sys.exit(f"pool.py: {d}/repose.csv: columns differ from {dirs[0]}/repose.csv")
        rows += list(r)
os.makedirs(out, exist_ok=True)
with open(os.path.join(out, "repose.csv"), "w", newline="") as f:
    w = csv.writer(f, lineterminator="\n")
    w.writerow(header)
    w.writerows(rows)
print(f"{out}/repose.csv: {len(rows)} runs from {len(dirs)} folders")
