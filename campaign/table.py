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

Usage: python3 campaign/table.py [--rules|--cost|--stops] NAME[+NAME...] ...
  ("a+b" pools runs of the same protocol). --rules (default): the angle under each rule;
  --cost: protocol, reported angle, bed height, largest overlap, wall and simulated time;
  --stops: stop angles on the way back.
  --agreement [NAME ...]: over every run (default: all of campaign/out/v2-*), how often each
  other rule gives the reported angle."""
import csv, glob, math, os, re, statistics as st, sys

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


def up_s(sc, r, holds):
    """Simulated time of settling, ramp and tilt-up holds (the run without rotate-back)."""
    n_up = sum(not h["back"] for h in holds)
    return float(r["settle_s"]) + float(sc.get("ramp_s", "0")) + n_up * float(sc["hold_s"])


def overlap(rs):
    """Largest overlap over the runs (fraction of the smaller diameter), if recorded."""
    v = [float(r["max_overlap_fraction"]) for r in rs if r.get("max_overlap_fraction")]
    if not v:
        return "—"
    return f"{max(v):.2g}" + ("" if len(v) == len(rs) else f" ({len(v)} of {len(rs)} runs)")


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


HEADERS = {
    "--rules": "| variant | shape | S | runs | **v* = 1e-2, T* = 1 s** (°) | 1e-3 (°) | 1e-4 (°) | 1e-2, T* = 0.5 s (°) | D* = 2 d (°) | 1 d (°) | 0.5 d (°) | runs equal at 1e-2 and 1e-3 | per-run, reported (°) |",
    "--cost": "| variant | k1 (N/m) | steps/t_c | θ0, Δθ, t_h | rate (°/s) | shape | runs | angle (°) | per-run (°) | bed height (d) | largest overlap (d) | wall s/run | sim. s/run | sim. s without rotate-back | wall s without rotate-back (est.) |",
    "--stops": "| variant | shape | runs | critical, v* = 1e-2 (°) | stop, 1e-2 (°) | stop, 1e-3 (°) | stop, 1e-4 (°) | per-run critical → stop (°) |",
}


def row(mode, n, sc, k, rs, hs):
    hold_s = float(sc["hold_s"])
    m1 = following(float(sc.get("sustain_s", "1.0")), hold_s)
    rep = [critical(h, SPEEDS[0], m1) for h in hs]
    per = ", ".join("—" if a is None else f"{a:g}" for a in rep)
    if mode == "--stops":
        cols = [ms([stop(h, v, m1) for h in hs]) for v in SPEEDS]
        per = ", ".join(f"{a:g} → {'—' if b is None else f'{b:g}'}" for a, b in
                        zip(rep, [stop(h, SPEEDS[0], m1) for h in hs]) if a is not None)
        return [n, shape_name(k), len(rs), ms(rep)] + cols + [per]
    if mode == "--rules":
        cols = [ms([critical(h, v, m1) for h in hs]) for v in SPEEDS[1:]]
        cols.append(ms([critical(h, SPEEDS[0], following(0.5, hold_s)) for h in hs]))
        cols += [ms([displacement(h, d) for h in hs]) for d in (2.0, 1.0, 0.5)]
        cols.append(f"{sum(critical(h, 1e-3, m1) == a for h, a in zip(hs, rep))}/{len(hs)}")
        return [n, shape_name(k), f"{float(rs[0]['sphericity']):.3f}", len(rs), ms(rep)] + cols + [per]
    rate = float(sc["step_deg"]) / hold_s
    tilt = f"{float(sc['start_deg']):g}°, {float(sc['step_deg']):g}°, {hold_s:g} s"
    return [n, sc["k1_n_m"], sc["steps_per_collision"], tilt, f"{rate:g}", shape_name(k), len(rs),
            ms(rep), per, f"{st.mean(float(r['bed_height_d']) for r in rs):.3f}", overlap(rs),
            f"{st.mean(float(r['wall_s']) for r in rs):.0f}",
            f"{st.mean(float(r['simulated_s']) for r in rs):.1f}",
            f"{st.mean(up_s(sc, r, h) for r, h in zip(rs, hs)):.1f}",
            f"{st.mean(float(r['wall_s']) * up_s(sc, r, h) / float(r['simulated_s']) for r, h in zip(rs, hs)):.0f}"]


def agreement(names):
    """How often the other rules give the reported angle, over every run of `names`."""
    same = {"v* = 1e-3": [], "v* = 1e-4": [], "T* = 0.5 s": [], "D* = 0.5 d vs 2 d": []}
    for n in names:
        sc, _, holds = load(n)
        hold_s = float(sc["hold_s"])
        m1, m05 = following(float(sc.get("sustain_s", "1.0")), hold_s), following(0.5, hold_s)
        for h in holds.values():
            a = critical(h, SPEEDS[0], m1)
            if a is None:
                continue
            for key, b in [("v* = 1e-3", critical(h, 1e-3, m1)), ("v* = 1e-4", critical(h, 1e-4, m1)),
                           ("T* = 0.5 s", critical(h, SPEEDS[0], m05))]:
                if b is not None:
                    same[key].append(a - b)
            x, y = displacement(h, 2.0), displacement(h, 0.5)
            if x is not None and y is not None:
                same["D* = 0.5 d vs 2 d"].append(x - y)
    print("| rule against the reported one | runs compared | runs with the same angle | mean difference (°) | largest (°) |")
    print("|---|---|---|---|---|")
    for key, d in same.items():
        print(f"| {key} | {len(d)} | {sum(x == 0 for x in d)} | {st.mean(d):.2f} | {max(d, key=abs):g} |")


def main(args):
    if args[:1] == ["--agreement"]:
        names = args[1:] or sorted(os.path.basename(d) for d in glob.glob("campaign/out/v2-*"))
        return agreement(n for n in names if load(n) is not None)
    mode = args[0] if args and args[0] in HEADERS else "--rules"
    names = args[1:] if args and args[0] in HEADERS else args
    print(HEADERS[mode])
    print("|" + "---|" * HEADERS[mode].count(" | ") + "---|")
    for n in names:
        got = load(n)
        if got is None:
            continue
        sc, rows, holds = got
        keys = sorted({(r["shape"], r["ratio"], r["gamma2_rad"]) for r in rows}, key=lambda k: float(k[2]))
        for k in keys:
            rs = [r for r in rows if (r["shape"], r["ratio"], r["gamma2_rad"]) == k]
            hs = [holds[k + (r["seed"],)] for r in rs]
            print("| " + " | ".join(str(c) for c in row(mode, n, sc, k, rs, hs)) + " |")


if __name__ == "__main__":
    main(sys.argv[1:])
