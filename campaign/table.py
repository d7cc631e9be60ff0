#!/usr/bin/env python3
"""Markdown rows from the session-3 campaign (campaign/out/v2-*/: holds.csv, repose.csv,
scene.toml), one row per variant and shape. Every angle is recomputed from holds.csv with the
rule of src/repose/mod.rs (critical_angle, stop_angle), so the columns can vary the rule on the
same runs:

- sustained motion, the reported rule: the first tilt-up hold ending with mean down-slope
  speed > v* whose next ceil(T*/t_h) tilt-up holds also end with speed > v*; T* = 1 s, and
  T* = 0.5 s (the next hold only) for comparison;
- the displacement rule of session 2: the first tilt-up hold after the θ0 hold whose mean
  down-slope displacement exceeds D* grain diameters.

Usage: python3 campaign/table.py NAME[+NAME...] ...  ("a+b" pools runs of the same protocol).
       python3 campaign/table.py --stops NAME ...   (stop angles on the way back instead)."""
import csv, math, os, re, statistics as st, sys

SPEEDS = [1e-2, 1e-3, 1e-4]


def scene_vals(path):
    v = {}
    for line in open(path):
        m = re.match(r"^(\w+) = ([^#]*)", line)
        if m:
            v[m.group(1)] = m.group(2).strip()
    return v


def ms(xs):
    if any(x is None for x in xs):
        n = sum(x is None for x in xs)
        xs = [x for x in xs if x is not None]
        tail = f" ({n} none)"
    else:
        tail = ""
    if not xs:
        return "—" + tail
    if len(xs) == 1:
        return f"{xs[0]:.1f}" + tail
    return f"{st.mean(xs):.1f} ± {st.stdev(xs):.1f}" + tail


def following(sustain_s, hold_s):
    return max(0, math.ceil(sustain_s / hold_s - 1e-9))


def critical(holds, v, m):
    up = [h for h in holds if not h["back"]]
    for k in range(len(up) - m):
        if all(h["speed"] > v for h in up[k:k + m + 1]):
            return up[k]["angle"]
    return None


def stop(holds, v, m):
    if critical(holds, v, m) is None:
        return None
    for h in holds:
        if h["back"] and h["speed"] < v:
            return h["angle"]
    return None


def displacement(holds, d):
    up = [h for h in holds if not h["back"]]
    for h in up[1:]:
        if h["disp"] > d:
            return h["angle"]
    return None


def load(name):
    parts = name.split("+")
    ds = [f"campaign/out/{p}" for p in parts]
    if not all(os.path.exists(f"{d}/repose.csv") for d in ds):
        return None
    sc = scene_vals(f"{ds[0]}/scene.toml")
    rows = [r for d in ds for r in csv.DictReader(open(f"{d}/repose.csv"))]
    holds = {}
    for d in ds:
        for x in csv.DictReader(open(f"{d}/holds.csv")):
            key = (x["shape"], x["ratio"], x["gamma2_rad"], x["seed"])
            holds.setdefault(key, []).append({
                "angle": float(x["angle_deg"]),
                "back": x["rotating_back"] == "true",
                "disp": float(x["mean_downslope_d"]),
                "speed": float(x["end_speed_sqrt_gd"]),
            })
    return sc, rows, holds


def shape_name(k):
    return "sphere" if k[0] == "sphere" else f"γ2 = {round(float(k[2]) / math.pi * 8)}π/8"


def main(args):
    stops = args[:1] == ["--stops"]
    names = args[1:] if stops else args
    if stops:
        print("| variant | shape | runs | critical, v* = 1e-2 (°) | stop, 1e-2 (°) | stop, 1e-3 (°) | stop, 1e-4 (°) | per-run critical → stop (°) |")
        print("|---|---|---|---|---|---|---|---|")
    else:
        print("| variant | k1 (N/m) | steps/t_c | θ0, Δθ, t_h | rate (°/s) | shape | S | runs | **v* = 1e-2, T* = 1 s** (°) | 1e-3 (°) | 1e-4 (°) | 1e-2, T* = 0.5 s (°) | D* = 2 d (°) | 1 d (°) | 0.5 d (°) | per-run, reported (°) | wall s/run | sim. s/run |")
        print("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|")
    for n in names:
        got = load(n)
        if got is None:
            continue
        sc, rows, holds = got
        hold_s = float(sc["hold_s"])
        m1 = following(float(sc.get("sustain_s", "1.0")), hold_s)
        m05 = following(0.5, hold_s)
        keys = sorted({(r["shape"], r["ratio"], r["gamma2_rad"]) for r in rows}, key=lambda k: float(k[2]))
        for k in keys:
            rs = [r for r in rows if (r["shape"], r["ratio"], r["gamma2_rad"]) == k]
            hs = [holds[k + (r["seed"],)] for r in rs]
            rep = [critical(h, SPEEDS[0], m1) for h in hs]
            if stops:
                st_cols = [ms([stop(h, v, m1) for h in hs]) for v in SPEEDS]
                per = ", ".join(f"{a:g} → {'—' if b is None else f'{b:g}'}" for a, b in
                                zip(rep, [stop(h, SPEEDS[0], m1) for h in hs]) if a is not None)
                print(f"| {n} | {shape_name(k)} | {len(rs)} | {ms(rep)} | {' | '.join(st_cols)} | {per} |")
                continue
            cols = [ms(rep)]
            cols += [ms([critical(h, v, m1) for h in hs]) for v in SPEEDS[1:]]
            cols.append(ms([critical(h, SPEEDS[0], m05) for h in hs]))
            cols += [ms([displacement(h, d) for h in hs]) for d in (2.0, 1.0, 0.5)]
            rate = float(sc["step_deg"]) / hold_s
            per = ", ".join("—" if a is None else f"{a:g}" for a in rep)
            print(f"| {n} | {sc['k1_n_m']} | {sc['steps_per_collision']} | {float(sc['start_deg']):g}°, {float(sc['step_deg']):g}°, {hold_s:g} s | {rate:g} | {shape_name(k)} | {float(rs[0]['sphericity']):.3f} | {len(rs)} | "
                  + " | ".join(cols)
                  + f" | {per} | {st.mean(float(r['wall_s']) for r in rs):.0f} | {st.mean(float(r['simulated_s']) for r in rs):.1f} |")


if __name__ == "__main__":
    main(sys.argv[1:])
