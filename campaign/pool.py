#!/usr/bin/env python3
"""pool.py OUT DIR... : one repose folder OUT whose repose.csv holds the rows of every DIR's
repose.csv (the columns all of them have), so that `surfdem plot OUT` draws all shapes in one
Fig. 5.4."""
import csv, os, sys

out, dirs = sys.argv[1], sys.argv[2:]
tables = []
for d in dirs:
    with open(os.path.join(d, "repose.csv")) as f:
        tables.append(list(csv.DictReader(f)))
header = [c for c in tables[0][0] if all(c in t[0] for t in tables)]
rows = [[r[c] for c in header] for t in tables for r in t]
os.makedirs(out, exist_ok=True)
with open(os.path.join(out, "repose.csv"), "w", newline="") as f:
    w = csv.writer(f, lineterminator="\n")
    w.writerow(header)
    w.writerows(rows)
print(f"{out}/repose.csv: {len(rows)} runs from {len(dirs)} folders")
