#!/usr/bin/env python3
"""Issue 34's screening table (VALIDATION.md, "Transport level") from the run folders.

Each factor folder is set against the reference folder of its case: the mean over seeds
and its 95 % half-width come from `surfdem campaign --summarise` (tested Rust); this
script only divides. The ratio's half-width combines the two relative half-widths in
quadrature (first-order propagation; a factor at n = 1 contributes none, so its interval
is the reference's scatter alone, and is marked n = 1). Wall time is the mean of the
runs' summary.json wall_time_s (one core each, two runs at a time, so a ratio of wall
times is the cost ratio).

    python3 campaign/transport/level/table.py BINARY > campaign/transport/level/table.md
"""
import csv
import json
import math
import subprocess
import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent
BIN = sys.argv[1]

# case: (reference folder, x key, y column, period or None, label)
CASES = {
    "king": ("out-protocol-b", "forcing.sine.u_max_m_s", "half_period_transport_kg_m", None,
             "King's waves, U_max 1.1 m/s, mean of 3 half periods (kg/m)"),
    "phi0": ("out-phi0", "forcing.eq_2_1.u_max_m_s", "net_flux_kg_m_s", None,
             "eq 2.1 φ = 0, U_max 1.0 m/s, second-period net flux (kg m⁻¹ s⁻¹)"),
}
HIGH = {"king": "1.1", "phi0": "1"}
FACTORS = [
    ("drag-1.5", "drag × 1.5"),
    ("di-felice", "hindered drag (Di Felice)"),
    ("per-slab", "drag per slab"),
    ("zuber", "added mass (Zuber)"),
    ("fresh", "fresh water"),
    ("mass-median", "bed median by weight"),
    ("z0-interpolated", "z0 interpolated"),
    ("z0-centre", "z0 at slab centre"),
    ("chapter-2", "chapter 2: Di Felice + Zuber + per slab"),
]


def summarise(folder, x, y, period):
    args = [BIN, "campaign", "--summarise", str(HERE / folder), "--x", x, "--y", y]
    if period is not None:
        args += ["--period", str(period)]
    out = subprocess.run(args, capture_output=True, text=True)
    if out.returncode != 0:
        return None
    return json.loads(out.stdout)["points"]


def wall(folder, x, value):
    """Mean wall_s of the finished runs at x = value (manifest.csv)."""
    with open(HERE / folder / "manifest.csv") as f:
        rows = [r for r in csv.DictReader(f) if r["status"] == "done" and r[x] == value]
    return sum(float(r["wall_s"]) for r in rows) / len(rows)


def fmt(m, ci, n):
    return f"{m:.4g} ± {ci:.2g} (n = {n})" if ci is not None else f"{m:.4g} (n = {n})"


# Item 5: the protocol, per U_max (kg/m of one pulse or half period).
PROTOCOLS = [
    ("pulse from rest (period 0; today's Fig. 3.3)", "out-protocol-a",
     "forcing.king_half_sine.u_max_m_s", "onshore_transport_kg_m", 0),
    ("reading A: repeated pulses, pulses 2-4", "out-protocol-a",
     "forcing.king_half_sine.u_max_m_s", "half_period_transport_kg_m", None),
    ("reading B: a continuous sine, half periods 2-4", "out-protocol-b",
     "forcing.sine.u_max_m_s", "half_period_transport_kg_m", None),
]
rows = {}
for name, folder, x, y, period in PROTOCOLS:
    if (HERE / folder / "results.csv").exists():
        rows[name] = {p["x"]: p for p in summarise(folder, x, y, period) or []}
if rows:
    base = rows.get(PROTOCOLS[0][0], {})
    print("| protocol | U_max 0.8 m/s (kg/m) | ratio to the pulse from rest | U_max 1.1 m/s (kg/m) | ratio |")
    print("|---|---|---|---|---|")
    for name, points in rows.items():
        cells = []
        for u in ["0.8", "1.1"]:
            p, b = points.get(u), base.get(u)
            if p is None:
                cells += ["—", "—"]
                continue
            cells.append(fmt(p["mean"], p["ci95"], p["n"]))
            r = p["mean"] / b["mean"]
            rel = math.hypot((p["ci95"] or 0) / p["mean"], (b["ci95"] or 0) / b["mean"])
            cells.append(f"×{r:.3f} ± {r * rel:.3f}" if name != PROTOCOLS[0][0] else "1")
        print(f"| {name} | " + " | ".join(cells) + " |")
    print()

print("| factor | case | transport (95 % CI, n) | ratio to default (95 % CI) | wall s/run |")
print("|---|---|---|---|---|")
for case, (ref, x, y, period, label) in CASES.items():
    ref_points = summarise(ref, x, y, period)
    if not ref_points:
        continue
    ref_point = next((p for p in ref_points if p["x"] == HIGH[case]), None)
    if ref_point is None:
        continue
    m0, c0, n0 = ref_point["mean"], ref_point["ci95"], ref_point["n"]
    w0 = wall(ref, x, HIGH[case])
    print(f"| default | {label} | {fmt(m0, c0, n0)} | 1 | {w0:.0f} |")
    for key, name in FACTORS:
        folder = f"out-{case}-{key}"
        if not (HERE / folder / "results.csv").exists():
            continue
        points = summarise(folder, x, y, period)
        if not points:
            continue
        p = points[0]
        m, c, n = p["mean"], p["ci95"], p["n"]
        r = m / m0
        rel = math.hypot((c or 0.0) / m if m else 0.0, (c0 or 0.0) / m0)
        w = wall(folder, x, p["x"])
        print(f"| {name} | {label} | {fmt(m, c, n)} | ×{r:.3f} ± {r * rel:.3f} | {w:.0f} |")
