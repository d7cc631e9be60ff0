//! Closed-form union-of-balls slab volumes (`BallPair::for_each_slab`, eq 5.2 cut by the
//! slab faces; the volume weights of eq 3.12 and the concentrations N_i) against two
//! references that share no code with it: a committed mpmath fixture (40- and 60-digit
//! tanh-sinh of the exact cross-section, `tests/data/composite_slab_volumes.py`) and an
//! adaptive Gauss–Kronrod quadrature written here. spec/coupling.md, "Composite
//! particles".

mod coupling_support;
use proptest::prelude::*;
use std::f64::consts::PI;
use surfdem::coupling::slab_volume::{ball_pair_volume, BallPair};

/// The requirement: every slab, and the sum, within 1e-12 of the grain's volume.
const TOLERANCE: f64 = 1e-12;

/// All n slab volumes (0 where a slab is not visited), checking the visit order.
fn slab_volumes(p: &BallPair, h: f64, n: usize) -> Vec<f64> {
    let mut out = vec![0.0; n];
    let mut last = None;
    p.for_each_slab(h, n, |i, v| {
        assert!(last.is_none_or(|l| l < i), "increasing slab order");
        assert!(v > 0.0);
        last = Some(i);
        out[i] = v;
    });
    out
}

/// Union volume from the two balls (eq 5.2 in the engine's terms).
fn union_volume(p: &BallPair) -> f64 {
    let d = p.horizontal.hypot(p.z[1] - p.z[0]);
    ball_pair_volume(d, p.r[0], p.r[1])
}

/// Area of the union of two discs (radii a, b ≥ 0, centres s apart), written here: the
/// two circular segments either side of the common chord, a²·atan2(y, x) − x·y with x
/// the signed distance from a centre to the chord and y the half-chord, y by Heron's
/// formula in factored form.
fn union_of_discs(s: f64, a: f64, b: f64) -> f64 {
    let lens = if a <= 0.0 || b <= 0.0 || s >= a + b {
        0.0
    } else if s <= (a - b).abs() {
        PI * a.min(b) * a.min(b)
    } else {
        let heron = (a + b + s) * (a + b - s) * (s + a - b) * (s - a + b);
        let y = heron.max(0.0).sqrt() / (2.0 * s);
        let xa = (s * s + (a - b) * (a + b)) / (2.0 * s);
        let xb = s - xa;
        a * a * y.atan2(xa) - xa * y + b * b * y.atan2(xb) - xb * y
    };
    PI * (a * a + b * b) - lens
}

/// The cross-section A(z) of the union at height z.
fn cross_section(p: &BallPair, z: f64) -> f64 {
    let rho = |k: usize| {
        let dz = z - p.z[k];
        ((p.r[k] - dz) * (p.r[k] + dz)).max(0.0).sqrt()
    };
    union_of_discs(p.horizontal, rho(0), rho(1))
}

/// Heights where A(z) is not smooth: the poles, and the top and bottom of the circle
/// where the spheres meet (centre at distance m/(2D) from c1 along the axis, radius
/// √(r1² − (m/2D)²), tilted so that its height range is ± radius · s/D).
fn breakpoints(p: &BallPair) -> Vec<f64> {
    let ([z1, z2], [r1, r2], s) = (p.z, p.r, p.horizontal);
    let mut k = vec![z1 - r1, z1 + r1, z2 - r2, z2 + r2];
    let d = s.hypot(z2 - z1);
    if d > (r1 - r2).abs() && d < r1 + r2 {
        let along = (d * d + r1 * r1 - r2 * r2) / (2.0 * d);
        let radius = (r1 * r1 - along * along).max(0.0).sqrt();
        let centre = z1 + (z2 - z1) * along / d;
        k.push(centre - radius * s / d);
        k.push(centre + radius * s / d);
    }
    k.sort_by(f64::total_cmp);
    k
}

/// Gauss–Kronrod 7–15 nodes on [0, 1] (symmetric) and weights (QUADPACK's qk15).
const XGK: [f64; 8] = [
    0.991_455_371_120_812_6,
    0.949_107_912_342_758_5,
    0.864_864_423_359_769_1,
    0.741_531_185_599_394_4,
    0.586_087_235_467_691_1,
    0.405_845_151_377_397_2,
    0.207_784_955_007_898_5,
    0.0,
];
const WGK: [f64; 8] = [
    0.022_935_322_010_529_22,
    0.063_092_092_629_978_55,
    0.104_790_010_322_250_2,
    0.140_653_259_715_525_9,
    0.169_004_726_639_267_9,
    0.190_350_578_064_785_4,
    0.204_432_940_075_298_9,
    0.209_482_141_084_727_8,
];
/// Gauss 7-point weights, for the nodes XGK[1], XGK[3], XGK[5], XGK[7].
const WG: [f64; 4] = [
    0.129_484_966_168_869_7,
    0.279_705_391_489_276_7,
    0.381_830_050_505_118_9,
    0.417_959_183_673_469_4,
];

/// (Kronrod, Gauss) estimates of ∫_a^b f.
fn gk15(f: &impl Fn(f64) -> f64, a: f64, b: f64) -> (f64, f64) {
    let (mid, half) = (0.5 * (a + b), 0.5 * (b - a));
    let (mut k, mut g) = (0.0, 0.0);
    for j in 0..8 {
        let vals = if j == 7 {
            f(mid)
        } else {
            f(mid - half * XGK[j]) + f(mid + half * XGK[j])
        };
        k += WGK[j] * vals;
        if j % 2 == 1 {
            g += WG[j / 2] * vals;
        }
    }
    (k * half, g * half)
}

/// Adaptive bisection until the Kronrod and Gauss estimates agree to `tol` (absolute)
/// on each piece, or the piece is 2⁻⁶⁰ of the grain's height (the remaining error of
/// such a piece next to a (z − t)^{3/2} kink is far below `tol`).
fn adaptive(f: &impl Fn(f64) -> f64, a: f64, b: f64, tol: f64, min_len: f64) -> f64 {
    let (k, g) = gk15(f, a, b);
    if (k - g).abs() <= tol || b - a <= min_len {
        return k;
    }
    let m = 0.5 * (a + b);
    adaptive(f, a, m, tol, min_len) + adaptive(f, m, b, tol, min_len)
}

/// Reference slab volumes: the adaptive quadrature of A(z) over each slab, split at the
/// breakpoints (slab 0 from the grain's bottom, the top slab to its top).
fn quadrature_slab_volumes(p: &BallPair, h: f64, n: usize) -> Vec<f64> {
    let ks = breakpoints(p);
    let (lo, hi) = (ks[0], ks[ks.len() - 1]);
    let tol = 1e-17 * union_volume(p);
    let min_len = (hi - lo) * 2f64.powi(-60);
    let f = |z: f64| cross_section(p, z);
    (0..n)
        .map(|i| {
            let a = if i == 0 { lo } else { lo.max(i as f64 * h) };
            let b = if i == n - 1 {
                hi
            } else {
                hi.min((i + 1) as f64 * h)
            };
            if b <= a {
                return 0.0;
            }
            let mut cuts = vec![a];
            cuts.extend(ks.iter().copied().filter(|&k| k > a && k < b));
            cuts.push(b);
            cuts.windows(2)
                .map(|w| adaptive(&f, w[0], w[1], tol, min_len))
                .sum()
        })
        .collect()
}

/// Worst |closed form − reference| / V over the slabs and for the sum; asserts the sum
/// equals `ball_pair_volume` (a conservation law: the weights are the whole grain).
fn compare(p: &BallPair, h: f64, n: usize, reference: &[f64], what: &str) -> f64 {
    let got = slab_volumes(p, h, n);
    let v = union_volume(p);
    let mut worst: f64 = 0.0;
    for (i, (g, r)) in got.iter().zip(reference).enumerate() {
        let err = (g - r).abs() / v;
        assert!(
            err <= TOLERANCE,
            "{what}: {p:?}, h {h:e}, slab {i}: {g:e} vs {r:e} ({err:.1e} of V)"
        );
        worst = worst.max(err);
    }
    let (sum, ref_sum) = (got.iter().sum::<f64>(), reference.iter().sum::<f64>());
    let err = (sum - ref_sum).abs() / v;
    assert!(err <= TOLERANCE, "{what}: {p:?}: Σ {sum:e} vs {ref_sum:e}");
    assert!(
        (sum / v - 1.0).abs() <= 1e-14,
        "{what}: {p:?}: Σ V_i = {sum:e}, ball_pair_volume = {v:e}"
    );
    worst.max(err)
}

/// The fixture's lines: (pose, h, n, reference slab volumes, label).
fn fixture() -> Vec<(BallPair, f64, usize, Vec<f64>, String)> {
    include_str!("data/composite_slab_volumes.txt")
        .lines()
        .filter(|l| !l.starts_with('#'))
        .map(|line| {
            let (data, label) = line.split_once('#').unwrap();
            let f: Vec<f64> = data
                .split_whitespace()
                .map(|x| x.parse().unwrap())
                .collect();
            let pair = BallPair {
                r: [f[0], f[1]],
                z: [f[2], f[3]],
                horizontal: f[4],
            };
            let n = f[6] as usize;
            assert_eq!(f.len(), 7 + n);
            (pair, f[5], n, f[7..].to_vec(), label.trim().to_string())
        })
        .collect()
}

#[test]
fn eq_5_2_slab_volumes_match_the_mpmath_reference() {
    let cases = fixture();
    assert_eq!(cases.len(), 198, "the whole fixture");
    for label in [
        "random",
        "tangent",
        "nearly tangent 1e-12",
        "nearly nested",
        "nested",
        "nearly coincident",
        "coincident centres",
        "thin slabs",
        "through bottom and top",
    ] {
        assert!(cases.iter().any(|c| c.4 == label), "{label} covered");
    }
    let mut worst: f64 = 0.0;
    let mut worst_by_label = std::collections::BTreeMap::<String, f64>::new();
    let mut cut = 0;
    for (pair, h, n, reference, label) in &cases {
        let err = compare(pair, *h, *n, reference, label);
        worst = worst.max(err);
        let e = worst_by_label.entry(label.clone()).or_default();
        *e = e.max(err);
        // The check can fail: lifting the pose by 1e-9 of its radius moves A(face) × 1e-9 r
        // across every face that cuts it, more than the tolerance wherever a face leaves at
        // least 1e-3 V on both of its sides.
        let v = union_volume(pair);
        if reference.iter().filter(|&&x| x > 1e-3 * v).count() >= 2 {
            let mut lifted = *pair;
            lifted.z = [pair.z[0] + 1e-9 * pair.r[0], pair.z[1] + 1e-9 * pair.r[0]];
            let moved = slab_volumes(&lifted, *h, *n)
                .iter()
                .zip(reference)
                .any(|(g, r)| (g - r).abs() > TOLERANCE * v);
            assert!(moved, "{label}: a 1e-9 r lift of {pair:?} passes the check");
            cut += 1;
        }
    }
    println!(
        "worst |closed form − mpmath| / V over {} poses: {worst:.2e}",
        cases.len()
    );
    for (label, w) in &worst_by_label {
        println!("  {label}: {w:.2e}");
    }
    println!("{cut} poses cut by a face: a 1e-9 r lift fails each of them");
    assert!(cut >= 150, "most poses straddle a face ({cut})");
}

#[test]
fn test_quadrature_is_exact_for_polynomials_and_converges_at_a_three_halves_kink() {
    // G7 is exact to degree 13, K15 to degree 22: both integrate x^13 on [0, 1] exactly.
    let (k, g) = gk15(&|x: f64| x.powi(13), 0.0, 1.0);
    assert!((k - 1.0 / 14.0).abs() < 1e-15 && (g - 1.0 / 14.0).abs() < 1e-15);
    // (1 − x)^{3/2} on [0, 1]: 2/5, the singularity type of A(z) at a tangency height.
    let v = adaptive(
        &|x: f64| (1.0 - x).max(0.0).powf(1.5),
        0.0,
        1.0,
        1e-17,
        1e-18,
    );
    assert!((v - 0.4).abs() < 1e-15, "{v}");
}

#[test]
fn eq_5_2_tangent_nested_and_coincident_spheres() {
    // Independent closed forms where they exist: tangent balls have no lens (the slabs
    // hold the two balls' cap differences), nested or coincident ones are the larger
    // ball. Nearly tangent and nearly coincident ones against the test quadrature.
    let cap = |r: f64, zc: f64, c: f64| {
        let d = (c - zc).clamp(-r, r);
        PI * (r + d) * (r + d) * (2.0 * r - d) / 3.0
    };
    let (h, n) = (0.3e-3, 8);
    let slabs_of = |balls: &[(f64, f64)]| -> Vec<f64> {
        (0..n)
            .map(|i| {
                let (a, b) = coupling_support::slab_bounds(i, h, n);
                balls
                    .iter()
                    .map(|&(r, z)| cap(r, z, b) - cap(r, z, a))
                    .sum()
            })
            .collect()
    };
    let mut worst: f64 = 0.0;
    for &(r1, r2) in &[(0.5e-3, 0.5e-3), (0.5e-3, 0.3e-3), (0.05e-3, 0.6e-3)] {
        for &theta in &[0.0, 0.4, 0.5 * PI, 2.5, PI] {
            let at = |d: f64| {
                let (s, dz) = (d * f64::sin(theta), d * f64::cos(theta));
                BallPair {
                    z: [1.1e-3, 1.1e-3 + dz],
                    r: [r1, r2],
                    horizontal: if theta == 0.0 || theta == PI {
                        0.0
                    } else {
                        s.abs()
                    },
                }
            };
            let tangent = at(r1 + r2);
            let exact = slabs_of(&[(r1, tangent.z[0]), (r2, tangent.z[1])]);
            worst = worst.max(compare(&tangent, h, n, &exact, "tangent"));
            let big = r1.max(r2);
            for d in [0.0, 0.5 * (r1 - r2).abs()] {
                let nested = at(d);
                let k = usize::from(r2 > r1);
                let exact = slabs_of(&[(big, nested.z[k])]);
                worst = worst.max(compare(&nested, h, n, &exact, "nested"));
            }
            for d in [
                (r1 + r2) * (1.0 - 1e-12),
                (r1 + r2) * (1.0 - 1e-7),
                (r1 - r2).abs() * (1.0 + 1e-10) + 1e-12 * big,
                1e-9 * big,
            ] {
                let p = at(d);
                let reference = quadrature_slab_volumes(&p, h, n);
                worst = worst.max(compare(&p, h, n, &reference, "near-degenerate"));
            }
        }
    }
    println!("tangent, nested, coincident and near them: worst error / V {worst:.2e}");
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 256, failure_persistence: None, ..ProptestConfig::default() })]

    /// Random poses (R2:R1 in [0.05, 1], separation from coincident through nested to
    /// tangent, any axis direction, the grain anywhere from through the bottom to above
    /// the top of a 6-slab stack) against the test quadrature: every slab and the sum
    /// within 1e-12 of V, the sum equal to `ball_pair_volume`.
    #[test]
    fn eq_5_2_slab_volumes_match_an_adaptive_quadrature(
        r1 in 0.2e-3..1.5e-3f64, ratio in 0.05..=1.0f64, separation in 0.0..=1.0f64,
        cos_theta in -1.0..=1.0f64, z in -1.0e-3..8.0e-3f64, h in 0.1e-3..1.5e-3f64,
    ) {
        let r2 = r1 * ratio;
        let d = separation * (r1 + r2);
        let sin_theta = (1.0 - cos_theta * cos_theta).sqrt();
        let p = BallPair { z: [z, z + d * cos_theta], r: [r1, r2], horizontal: d * sin_theta };
        let reference = quadrature_slab_volumes(&p, h, 6);
        compare(&p, h, 6, &reference, "proptest");
    }
}
