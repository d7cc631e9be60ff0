#!/usr/bin/env python3
"""Markdown rows from campaign/out/*/ (holds.csv, repose.csv, scene.toml): one row per variant
and shape. Critical angles are recomputed from holds.csv with the final failure rule (first
hold after the θ0 hold with mean down-slope displacement D > threshold), which is what the
final binary writes: runs made by the earlier binary (which also tested the θ0 hold) stopped
at the same hold unless their θ0 hold already exceeded the largest threshold; such runs are
flagged '!'."""
import csv, glob, os, statistics as st, sys, re

THRESH = [2.0, 1.0, 0.5]

def scene_vals(path):
    v = {}
    for line in open(path):
        m = re.match(r"^(\w+) = ([^#]*)", line)
        if m:
            v[m.group(1)] = m.group(2).strip()
    return v

def ms(xs):
    xs = [x for x in xs if x is not None]
    if not xs:
        return "—"
    if len(xs) == 1:
        return f"{xs[0]:.1f}"
    return f"{st.mean(xs):.1f} ± {st.stdev(xs):.1f}"

def angles(holds, t):
    for k, (a, d) in enumerate(holds):
        if k > 0 and d > t:
            return a
    return None

names = sys.argv[1:] or sorted(os.path.basename(d) for d in glob.glob("campaign/out/*") if os.path.isdir(d))
print("| variant | k1 (N/m) | steps/t_c | θ0, Δθ, t_h | rate (°/s) | shape | S | runs | angle, 2 d (°) | 1 d (°) | 0.5 d (°) | per-run, 2 d (°) | wall s/run | sim. s/run |")
print("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|")
for n in names:
    # "a+b" pools variants a and b (same protocol, different seeds) into one row.
    parts = n.split("+")
    ds = [f"campaign/out/{p}" for p in parts]
    if not all(os.path.exists(f"{d}/repose.csv") for d in ds):
        continue
    sc = scene_vals(f"{ds[0]}/scene.toml")
    rows = [r for d in ds for r in csv.DictReader(open(f"{d}/repose.csv"))]
    hrows = [r for d in ds for r in csv.DictReader(open(f"{d}/holds.csv"))]
    keys = sorted({(r["shape"], r["ratio"], r["gamma2_rad"]) for r in rows}, key=lambda k: float(k[2]))
    for k in keys:
        rs = [r for r in rows if (r["shape"], r["ratio"], r["gamma2_rad"]) == k]
        per = {}
        flag = ""
        for r in rs:
            h = [(float(x["angle_deg"]), float(x["mean_downslope_d"])) for x in hrows
                 if (x["shape"], x["ratio"], x["gamma2_rad"], x["seed"]) == k + (r["seed"],)]
            if h and h[0][1] > max(THRESH):
                flag = " !"
            per[r["seed"]] = [angles(h, t) for t in THRESH]
        col = lambda i: [per[r["seed"]][i] for r in rs]
        rate = float(sc["step_deg"]) / float(sc["hold_s"])
        shape = "sphere" if k[0] == "sphere" else f"γ2 = {round(float(k[2])/3.141592653589793*8)}π/8"
        print(f"| {n}{flag} | {sc['k1_n_m']} | {sc['steps_per_collision']} | {float(sc['start_deg']):g}°, {float(sc['step_deg']):g}°, {float(sc['hold_s']):g} s | {rate:g} | {shape} | {float(rs[0]['sphericity']):.3f} | {len(rs)} | "
              f"{ms(col(0))} | {ms(col(1))} | {ms(col(2))} | "
              f"{', '.join('—' if a is None else f'{a:g}' for a in col(0))} | "
              f"{st.mean(float(r['wall_s']) for r in rs):.0f} | {st.mean(float(r['simulated_s']) for r in rs):.1f} |")
