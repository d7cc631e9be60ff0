#!/usr/bin/env python3
"""Reference slab volumes of unions of two balls (tests/coupling_composite_volumes.rs).

Independent of src/coupling/slab_volume.rs: each slab's volume is mpmath.quad of the
exact cross-section A(z) = pi rho1^2 + pi rho2^2 - lens(s, rho1, rho2), split at the
kinks of A (the poles z_k +- r_k and the top and bottom of the spheres' intersection
circle, where the discs are tangent), by tanh-sinh at 40 digits and again at 60 (other
nodes, other precision); a case is kept only if the two agree to 1e-25 of r1^3 + r2^3.

Usage: pip install mpmath; python3 tests/data/composite_slab_volumes.py \
           > tests/data/composite_slab_volumes.txt
Each output line: r1 r2 z1 z2 horizontal h n V_0 .. V_{n-1} (metres, m^3). The inputs
are binary64 values printed to round-trip; the reference volumes have 25 digits. Slab
0 holds the volume below z = 0 and slab n - 1 the volume above n h (the library's
convention).
"""
import math
import random
import sys

import mpmath as mp

mp.mp.dps = 40


def cross_section(z, zs, rs, s):
    """A(z): area of the union of the two discs cut at height z."""
    sq = [max(mp.mpf(0), rs[k] ** 2 - (z - zs[k]) ** 2) for k in range(2)]
    a, b = mp.sqrt(sq[0]), mp.sqrt(sq[1])
    if a == 0 or b == 0 or s >= a + b:
        lens = mp.mpf(0)
    elif s <= abs(a - b):
        lens = mp.pi * min(a, b) ** 2
    else:
        # the two circular segments either side of the common chord
        x = (s * s + a * a - b * b) / (2 * s)
        y = mp.sqrt(max(a * a - x * x, mp.mpf(0)))
        lens = a * a * mp.atan2(y, x) + b * b * mp.atan2(y, s - x) - s * y
    return mp.pi * (sq[0] + sq[1]) - lens


def kinks(zs, rs, s):
    (z1, z2), (r1, r2) = zs, rs
    k = [z1 - r1, z1 + r1, z2 - r2, z2 + r2]
    dz = z2 - z1
    d2 = s * s + dz * dz
    d = mp.sqrt(d2)
    if abs(r1 - r2) < d < r1 + r2:
        m = d2 + r1 * r1 - r2 * r2
        centre = z1 + dz * m / (2 * d2)
        half = s * mp.sqrt(4 * d2 * r1 * r1 - m * m) / (2 * d2)
        k += [centre - half, centre + half]
    return sorted(k)


def slab_volumes(pose, h, n):
    r1, r2, z1, z2, s = (mp.mpf(x) for x in pose)
    zs, rs, h = (z1, z2), (r1, r2), mp.mpf(h)
    ks = kinks(zs, rs, s)
    lo, hi = ks[0], ks[-1]
    out = []
    for dps in (40, 60):
        mp.mp.dps = dps
        vs = []
        for i in range(n):
            a = lo if i == 0 else max(lo, i * h)
            b = hi if i == n - 1 else min(hi, (i + 1) * h)
            if b <= a:
                vs.append(mp.mpf(0))
                continue
            pts = [a] + [k for k in ks if a < k < b] + [b]
            vs.append(mp.quad(lambda z: cross_section(z, zs, rs, s), pts))
        out.append(vs)
    mp.mp.dps = 40
    return out


def pose(rng, r1, ratio, d, theta, zc):
    r2 = r1 * ratio
    if rng.random() < 0.3:
        r1, r2 = r2, r1
    s, dz = d * math.sin(theta), d * math.cos(theta)
    if theta == 0.0 or theta == math.pi:
        s = 0.0
    return (r1, r2, zc, zc + dz, abs(s))


def cases(rng):
    """(pose, h, n, label): random poses, then the special ones."""
    out = []
    for _ in range(110):
        r1 = rng.uniform(0.3e-3, 1.5e-3)
        ratio = rng.uniform(0.05, 1.0)
        r2 = r1 * ratio
        d = rng.uniform(0.0, r1 + r2)
        theta = rng.choice([rng.uniform(0, math.pi)] * 4 + [0.0, math.pi, 0.5 * math.pi])
        h = rng.uniform(0.2e-3, 1.5e-3)
        zc = rng.uniform(-1.0e-3, 6 * h + 1.0e-3)
        out.append((pose(rng, r1, ratio, d, theta, zc), h, 6, "random"))
    # Special separations, each at a random orientation and a few fixed ones.
    for ratio in (1.0, 0.6, 0.05):
        r1 = 0.5e-3
        r2 = r1 * ratio
        for d, label in (
            (r1 + r2, "tangent"),
            ((r1 + r2) * (1 - 1e-12), "nearly tangent 1e-12"),
            ((r1 + r2) * (1 - 1e-6), "nearly tangent 1e-6"),
            (abs(r1 - r2) * (1 + 1e-10) + (1e-15 if ratio == 1.0 else 0.0), "nearly nested"),
            (abs(r1 - r2) * 0.5, "nested"),
            (r1 * 1e-9, "nearly coincident"),
            (0.0, "coincident centres"),
        ):
            for theta in (rng.uniform(0, math.pi), 0.5 * math.pi, 1e-9, 0.0):
                out.append((pose(rng, r1, ratio, d, theta, rng.uniform(0.2e-3, 2.2e-3)), 0.4e-3, 6, label))
    # Slabs much thinner than the grain, and a grain through the bottom and the top.
    for theta in (0.3, 0.5 * math.pi, 2.0):
        out.append((pose(rng, 0.6e-3, 0.7, 0.7e-3, theta, 0.5e-3), 0.02e-3, 60, "thin slabs"))
    out.append((pose(rng, 0.6e-3, 0.8, 0.5e-3, 1.1, 0.1e-3), 0.3e-3, 3, "through bottom and top"))
    return out


def main():
    rng = random.Random(20261224)
    w = sys.stdout.write
    w("# r1 r2 z1 z2 horizontal h n V_0 .. V_{n-1}: tests/data/composite_slab_volumes.py\n")
    for p, h, n, label in cases(rng):
        ts, gl = slab_volumes(p, h, n)
        r1, r2 = p[0], p[1]
        scale = mp.mpf(r1) ** 3 + mp.mpf(r2) ** 3
        worst = max(abs(a - b) for a, b in zip(ts, gl)) / scale
        if worst > 1e-25:
            sys.stderr.write(f"skipped ({label}): methods differ by {mp.nstr(worst, 3)}\n")
            continue
        fields = [repr(x) for x in p] + [repr(h), str(n)] + [mp.nstr(v, 25, min_fixed=1, max_fixed=0) for v in ts]
        w(" ".join(fields) + f"  # {label}\n")


if __name__ == "__main__":
    main()
