#!/usr/bin/env python3
"""fit-ribberink.py BINARY TABLE... : Ribberink's form Φ = m (θ′ − θc)^1.65 (spec/transport-laws.md)
fitted to each Fig. 3.3 table (summary.csv, summary-kappa-1.csv: u_max_m_s and
transport_mean_kg_m), as JSON on stdout keyed by the table's file name (figure.sh writes
fit-ribberink.json). Over a grid of θc (0.020 to 0.300 by 0.001) each
U_max's pulse transport is `BINARY formula half-sine-transport --theta-c θc` (Ribberink's
m = 11, Swart's f_w), which scales with m, so the best m for that θc is the least-squares
one on the relative misfit (y − m R) / y, every U_max weighted alike whatever its size.
Reports the θc and m of least relative rms, that rms, the per-U_max ratio of the runs to
the fit, and the best θc with m held at Ribberink's 11: whether the shortfall against
Ribberink is a higher threshold, a smaller coefficient, or both."""
import csv, json, os, subprocess, sys

binary, tables = sys.argv[1], sys.argv[2:]


def pulse(u, theta_c):
    out = subprocess.run(
        [binary, "formula", "half-sine-transport", "--u-max", str(u), "--theta-c", str(theta_c)],
        capture_output=True, text=True, check=True).stdout
    return json.loads(out)["transport_kg_m"]


def rms(values):
    return (sum(v * v for v in values) / len(values)) ** 0.5


fits = {}
for table in tables:
    with open(table) as f:
        rows = [(float(r["u_max_m_s"]), float(r["transport_mean_kg_m"])) for r in csv.DictReader(f)]
    best = best_11 = None
    for k in range(20, 301):
        theta_c = k / 1000
        ref = [pulse(u, theta_c) for u, _ in rows]
        # Least squares on (y − m R) / y: m = Σ R/y / Σ (R/y)².
        q = [r / y for r, (_, y) in zip(ref, rows)]
        m = sum(q) / sum(v * v for v in q)
        misfit = rms([1 - m * v for v in q])
        if best is None or misfit < best["relative_rms"]:
            best = {"theta_c": theta_c, "m": 11 * m, "relative_rms": misfit,
                    "runs_over_fit": [round(1 / (m * v), 3) for v in q]}
        misfit_11 = rms([1 - v for v in q])
        if best_11 is None or misfit_11 < best_11["relative_rms"]:
            best_11 = {"theta_c": theta_c, "relative_rms": misfit_11}
    fits[os.path.basename(table)] = {"u_max_m_s": [u for u, _ in rows], "best": best, "m_11": best_11}
json.dump(fits, sys.stdout, indent=2)
print()
