#!/usr/bin/env python3
"""Markdown rows from campaign/out/*/ (repose.csv + scene.toml): one row per variant."""
import csv, glob, os, statistics as st, sys, re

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

names = sys.argv[1:] or sorted(os.path.basename(d) for d in glob.glob("campaign/out/*") if os.path.isdir(d))
print("| variant | k1 (N/m) | steps/t_c | θ0, Δθ, t_h | rate (°/s) | shape | S | runs | angle (1 d) | angle (0.5 d) | angle (2 d) | per-run angles (1 d) | wall s/run | simulated s/run |")
print("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|")
for n in names:
    d = f"campaign/out/{n}"
    if not os.path.exists(f"{d}/repose.csv"):
        continue
    sc = scene_vals(f"{d}/scene.toml")
    rows = list(csv.DictReader(open(f"{d}/repose.csv")))
    keys = sorted({(r["shape"], r["ratio"], r["gamma2_rad"]) for r in rows}, key=lambda k: float(k[2]))
    for k in keys:
        rs = [r for r in rows if (r["shape"], r["ratio"], r["gamma2_rad"]) == k]
        f = lambda c: [float(r[c]) if r[c] else None for r in rs]
        rate = float(sc["step_deg"]) / float(sc["hold_s"])
        shape = "sphere" if k[0] == "sphere" else f"γ2 = {float(k[2])/3.141592653589793*8:.0f}π/8"
        print(f"| {n} | {sc['k1_n_m']} | {sc['steps_per_collision']} | {sc['start_deg']}°, {sc['step_deg']}°, {sc['hold_s']} s | {rate:g} | {shape} | {float(rs[0]['sphericity']):.3f} | {len(rs)} | "
              f"{ms(f('angle_at_1d'))} | {ms(f('angle_at_0.5d'))} | {ms(f('angle_at_2d'))} | "
              f"{', '.join('—' if a is None else f'{a:g}' for a in f('angle_at_1d'))} | "
              f"{st.mean(f('wall_s')):.0f} | {st.mean(f('simulated_s')):.1f} |")
