//! Composite particle (seed §5.2, eqs 5.1–5.9; §5.4 sphericity) against closed-form
//! limits, the seed's printed values, and independent numerical integration of the
//! union of two balls (spec/shape-composite.md).

use approx::{abs_diff_eq, assert_abs_diff_eq, assert_relative_eq, relative_eq};
use proptest::prelude::*;
use std::f64::consts::PI;
use surfdem::shape::composite::Composite;
use surfdem::shape::sphere::Sphere;

const QUARTZ: f64 = surfdem::constants::QUARTZ_DENSITY;

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs()
}

/// Geometry derived in the test from (R1, ratio, γ2) alone: radii and the z of the
/// two centres in the body frame (intersection circle of radius a = R2 sin γ2 at z = 0,
/// sphere 1 on the negative side).
struct Balls {
    r: [f64; 2],
    c: [f64; 2],
}

impl Balls {
    fn new(r1: f64, ratio: f64, gamma2: f64) -> Balls {
        let r2 = ratio * r1;
        // |c1| = √(R1² − a²) with a² = R2² − R2² cos² γ2, written without cancellation.
        let c2 = -r2 * gamma2.cos();
        Balls {
            r: [r1, r2],
            c: [-((r1 - r2) * (r1 + r2) + c2 * c2).sqrt(), c2],
        }
    }

    /// Squared radius of the cross-section of the UNION of the two balls at height z.
    fn section2(&self, z: f64) -> f64 {
        (0..2)
            .map(|i| self.r[i] * self.r[i] - (z - self.c[i]).powi(2))
            .fold(0.0, f64::max)
    }

    /// Lowest and highest points of the union.
    fn extent(&self) -> (f64, f64) {
        let lo = (self.c[0] - self.r[0]).min(self.c[1] - self.r[1]);
        let hi = (self.c[0] + self.r[0]).max(self.c[1] + self.r[1]);
        (lo, hi)
    }

    /// ∫ f(z, r(z)²) dz over the union. `section2` is a polynomial of degree 2 between
    /// the breakpoints (ball ends and the plane where the two sections are equal), so
    /// 4-point Gauss–Legendre on each piece is exact for integrands of degree ≤ 7.
    fn integrate(&self, f: impl Fn(f64, f64) -> f64) -> f64 {
        let (lo, hi) = self.extent();
        let mut cuts = vec![lo, hi];
        cuts.extend(self.c.iter().zip(self.r).flat_map(|(c, r)| [c - r, c + r]));
        let dc = self.c[1] - self.c[0];
        if dc.abs() > 1e-9 * self.r[0] {
            // R1² − (z − c1)² = R2² − (z − c2)² is linear in z.
            let [r1, r2] = self.r;
            let [c1, c2] = self.c;
            cuts.push((r1 * r1 - r2 * r2 - c1 * c1 + c2 * c2) / (2.0 * dc));
        }
        cuts.retain(|z| (lo..=hi).contains(z));
        cuts.sort_by(f64::total_cmp);
        let (x, w) = (
            [0.339_981_043_584_856, 0.861_136_311_594_053],
            [0.652_145_154_862_546, 0.347_854_845_137_454],
        );
        cuts.windows(2)
            .map(|p| {
                let (m, h) = ((p[0] + p[1]) / 2.0, (p[1] - p[0]) / 2.0);
                (0..2)
                    .map(|k| {
                        let (zm, zp) = (m - h * x[k], m + h * x[k]);
                        w[k] * h * (f(zm, self.section2(zm)) + f(zp, self.section2(zp)))
                    })
                    .sum::<f64>()
            })
            .sum()
    }

    /// Silhouette perpendicular to the axis: midpoint rule on the width of the union of
    /// the two discs, 2 max_i √(Ri² − (z − ci)²), with `n` strips.
    fn silhouette_area(&self, n: usize) -> f64 {
        let (lo, hi) = self.extent();
        let h = (hi - lo) / n as f64;
        (0..n)
            .map(|k| {
                let z = lo + (k as f64 + 0.5) * h;
                2.0 * self.section2(z).sqrt() * h
            })
            .sum()
    }
}

/// Mass properties of the union by quadrature: V, z_cm, I1 about the CM, I3 (density ρ).
fn quadrature(b: &Balls, rho: f64) -> (f64, f64, f64, f64) {
    let v = b.integrate(|_, s| PI * s);
    let zcm = b.integrate(|z, s| PI * s * z) / v;
    let i1 = b.integrate(|z, s| rho * PI * (s * s / 4.0 + s * (z - zcm).powi(2)));
    let i3 = b.integrate(|_, s| rho * PI * s * s / 2.0);
    (v, zcm, i1, i3)
}

fn sphere_checks(p: &Composite, r: f64, z_centre: f64) {
    let s = Sphere::new(r).unwrap();
    // A handful of roundings per quantity; the parallel-axis subtraction I − M z² with
    // |z| ≤ R loses at most a factor (1 + 5/2) of that: 1e-13 relative.
    assert_relative_eq!(p.volume(), s.volume(), epsilon = 0.0, max_relative = 1e-13);
    for i in p.inertia_cm(QUARTZ) {
        assert_relative_eq!(
            i,
            s.moment_of_inertia(QUARTZ),
            epsilon = 0.0,
            max_relative = 1e-13
        );
    }
    assert_abs_diff_eq!(p.cm_offset(), z_centre, epsilon = 1e-13 * r);
    assert_abs_diff_eq!(p.sphere_centres_from_cm()[0], 0.0, epsilon = 1e-13 * r);
    assert_abs_diff_eq!(p.sphericity(), 1.0, epsilon = 1e-13);
    assert_relative_eq!(
        p.projected_area_max(),
        s.projected_area(),
        epsilon = 0.0,
        max_relative = 1e-13
    );
    assert_relative_eq!(
        p.projected_area_min(),
        s.projected_area(),
        epsilon = 0.0,
        max_relative = 1e-13
    );
}

#[test]
fn eq_5_2_gamma2_zero_is_sphere_of_r1() {
    for ratio in [0.1, 0.5, 0.9, 1.0] {
        let p = Composite::new(2.5e-3, ratio, 0.0).unwrap();
        // Sphere 2 degenerates to an internally tangent ball; the CM is sphere 1's centre, z = −R1.
        sphere_checks(&p, 2.5e-3, -2.5e-3);
    }
}

#[test]
fn eq_5_2_ratio_one_gamma2_up_to_half_pi_is_sphere() {
    let r = 1e-3;
    for gamma2 in [0.0, 0.1, 0.7, 1.2, PI / 2.0] {
        let p = Composite::new(r, 1.0, gamma2).unwrap();
        // Both centres coincide at z = −R cos γ2.
        sphere_checks(&p, r, -r * gamma2.cos());
        let c = p.sphere_centres_from_cm();
        assert_abs_diff_eq!(c[1], 0.0, epsilon = 1e-13 * r);
    }
}

#[test]
fn eq_5_9_perfect_dumbbell_is_two_touching_spheres() {
    let r = 2.5e-3;
    let p = Composite::new(r, 1.0, PI).unwrap();
    let s = Sphere::new(r).unwrap();
    let (m, i0) = (s.mass(QUARTZ), s.moment_of_inertia(QUARTZ));
    let [i1, i2, i3] = p.inertia_cm(QUARTZ);
    println!(
        "dumbbell: V/V_sphere = {}, I3/I_sphere = {}, I1_cm/(2(I+mR²)) = {}, S = {}",
        p.volume() / s.volume(),
        i3 / i0,
        i1 / (2.0 * (i0 + m * r * r)),
        p.sphericity()
    );
    // sin π ≈ 1.2e-16 makes γ1 ≈ 1e-16, a relative perturbation far below 1e-13.
    assert_relative_eq!(
        p.volume(),
        2.0 * s.volume(),
        epsilon = 0.0,
        max_relative = 1e-13
    );
    assert_relative_eq!(i3, 2.0 * i0, epsilon = 0.0, max_relative = 1e-13);
    // Parallel-axis theorem about the contact point, which is the CM by symmetry.
    assert_relative_eq!(
        i1,
        2.0 * (i0 + m * r * r),
        epsilon = 0.0,
        max_relative = 1e-13
    );
    assert_eq!(i1, i2);
    assert_abs_diff_eq!(p.cm_offset(), 0.0, epsilon = 1e-13 * r);
    let c = p.sphere_centres_from_cm();
    assert_abs_diff_eq!(c[0], -r, epsilon = 1e-13 * r);
    assert_abs_diff_eq!(c[1], r, epsilon = 1e-13 * r);
    // Exact value (1/2)^(2/3) = 0.6299605249474366 (V = 2 spheres, L = 4R); seed Fig. 5.2
    // prints 0.63 (2 s.f.), asserted separately within its rounding ±0.005.
    assert_abs_diff_eq!(p.sphericity(), 0.5f64.powf(2.0 / 3.0), epsilon = 1e-14);
    assert_abs_diff_eq!(p.sphericity(), 0.63, epsilon = 0.005);
    assert_relative_eq!(
        p.projected_area_max(),
        2.0 * s.projected_area(),
        epsilon = 0.0,
        max_relative = 1e-13
    );
}

#[test]
fn fig_5_3_sphericity_ratio_half() {
    // Exact S = (6V/π)^(1/3) / L with V from eq 5.2 and L = R1(1 + cos γ1) + R2(1 − cos γ2),
    // cos γ1 = √(1 − (R2/R1)² sin² γ2), evaluated with mpmath at 30 digits (independently of the
    // library's code). The library's f64 route is a few dozen roundings and a cube root, so
    // 1e-13 relative has two orders of magnitude of headroom. Seed Fig. 5.3 and §5.5.1 print
    // S to 2 s.f.: the printed value must be within ±0.005 (its rounding) of the result.
    let cases = [
        (PI / 4.0, 0.962_020_795_226_455_9, 0.96),
        (PI / 2.0, 0.859_060_898_554_186_9, 0.86),
        (3.0 * PI / 4.0, 0.743_538_477_717_635_8, 0.74),
        (PI, 0.693_361_274_350_634_7, 0.69),
        (5.0 * PI / 8.0, 0.797_688_947_683_783_2, 0.80),
    ];
    for (gamma2, exact, printed) in cases {
        let got = Composite::new(2.5e-3, 0.5, gamma2).unwrap().sphericity();
        println!(
            "ratio 0.5, gamma2/pi = {}: S = {got:.16} (exact {exact}, seed {printed}), relative deviation {:.1e}",
            gamma2 / PI,
            got / exact - 1.0
        );
        assert_relative_eq!(got, exact, epsilon = 0.0, max_relative = 1e-13);
        assert_abs_diff_eq!(got, printed, epsilon = 0.005);
    }
}

#[test]
fn fig_5_4_sphericity_decreases_as_gamma2_increases() {
    // Seed Fig. 5.4: "γ2 increasing smoothly from π/8 to π with decreasing sphericity".
    let s: Vec<f64> = (0..=200)
        .map(|k| {
            let gamma2 = PI * k as f64 / 200.0;
            Composite::new(2.5e-3, 0.5, gamma2).unwrap().sphericity()
        })
        .collect();
    assert!(s.windows(2).all(|w| w[1] < w[0]), "{s:?}");
}

/// Every surface point of both balls lies in the sphere whose diameter is the axial
/// length, centred mid-way along the axis; the two axial extremes are points of the
/// particle on that sphere, so no smaller sphere encloses the particle.
fn assert_axial_length_is_circumscribed_diameter(r1: f64, ratio: f64, gamma2: f64) {
    let p = Composite::new(r1, ratio, gamma2).unwrap();
    let b = Balls::new(r1, ratio, gamma2);
    let (lo, hi) = b.extent();
    let l = p.axial_length();
    assert_relative_eq!(hi - lo, l, epsilon = 0.0, max_relative = 1e-13);
    let mid = (lo + hi) / 2.0;
    for (r, c) in b.r.iter().zip(b.c) {
        for k in 0..=720 {
            let t = PI * k as f64 / 720.0;
            let (x, z) = (r * t.sin(), c + r * t.cos());
            // Rounding of a distance of order L.
            assert!(
                x.hypot(z - mid) <= l / 2.0 * (1.0 + 1e-13),
                "{ratio} {gamma2}"
            );
        }
    }
}

#[test]
fn sec_5_4_axial_length_is_circumscribed_sphere_diameter() {
    for k in 0..=64 {
        assert_axial_length_is_circumscribed_diameter(2.5e-3, 0.5, PI * k as f64 / 64.0);
    }
    // Ratio 1 just past γ2 = π/2, where the two centres start to separate.
    for eps in [1e-12, 1e-6, 1e-3, 0.05, 0.3] {
        assert_axial_length_is_circumscribed_diameter(1e-3, 1.0, PI / 2.0 + eps);
    }
    for ratio in [0.1, 0.3, 0.8, 0.99] {
        for k in 0..=16 {
            assert_axial_length_is_circumscribed_diameter(1e-3, ratio, PI * k as f64 / 16.0);
        }
    }
}

#[test]
fn eqs_5_2_5_5_5_7_match_printed_polynomials() {
    // The library uses factorised forms; here the expanded polynomials as printed in
    // the seed (5.5 prefactor read as ρ·π), summed as in eqs 5.8 and 5.9.
    for (ratio, gamma2) in [
        (0.5, 0.4),
        (0.5, 5.0 * PI / 8.0),
        (0.8, 2.9),
        (1.0, 2.0),
        (0.3, 1.0),
    ] {
        let r1 = 2.5e-3;
        let p = Composite::new(r1, ratio, gamma2).unwrap();
        let (r2, c1, c2) = (ratio * r1, p.gamma1.cos(), gamma2.cos());
        let v = PI / 3.0
            * (r1.powi(3) * (2.0 + 3.0 * c1 - c1.powi(3))
                + r2.powi(3) * (2.0 - 3.0 * c2 + c2.powi(3)));
        let rp = QUARTZ * PI;
        let i1 = rp * r1.powi(5) / 60.0
            * ((1.0 + c1) * (16.0 + 29.0 * c1 + 11.0 * c1 * c1 - c1.powi(3) + c1.powi(4)))
            + rp * r2.powi(5) / 60.0
                * ((1.0 - c2) * (16.0 - 29.0 * c2 + 11.0 * c2 * c2 + c2.powi(3) + c2.powi(4)));
        let i3 = rp * r1.powi(5) / 30.0
            * ((1.0 + c1) * (8.0 + 7.0 * c1 - 7.0 * c1 * c1 - 3.0 * c1.powi(3) + 3.0 * c1.powi(4)))
            + rp * r2.powi(5) / 30.0
                * ((1.0 - c2)
                    * (8.0 - 7.0 * c2 - 7.0 * c2 * c2 + 3.0 * c2.powi(3) + 3.0 * c2.powi(4)));
        // M1 z'1 + M2 z'2 from eq 5.7 (ρ π cancels against M = ρ V).
        let m1z1 = -r1.powi(4) * (0.25 + 2.0 / 3.0 * c1 + 0.5 * c1 * c1 - c1.powi(4) / 12.0);
        let m2z2 = r2.powi(4) * (0.25 - 2.0 / 3.0 * c2 + 0.5 * c2 * c2 - c2.powi(4) / 12.0);
        let zcm = PI * (m1z1 + m2z2) / v;
        // Expanded vs factorised polynomials differ only by rounding: 1e-12.
        assert_relative_eq!(p.volume(), v, epsilon = 0.0, max_relative = 1e-12);
        let io = p.inertia_origin(QUARTZ);
        for (got, want) in [(io[0], i1), (io[1], i1), (io[2], i3)] {
            assert_relative_eq!(got, want, epsilon = 0.0, max_relative = 1e-12);
        }
        assert_abs_diff_eq!(p.cm_offset(), zcm, epsilon = 1e-12 * r1);
        let ic = p.inertia_cm(QUARTZ);
        assert_relative_eq!(
            ic[0],
            i1 - QUARTZ * v * zcm * zcm,
            epsilon = 0.0,
            max_relative = 1e-12
        );
        assert_eq!(ic[2], io[2]);
    }
}

#[test]
fn eq_5_9_quadrature_matches_for_seed_shapes() {
    // The Fig. 5.3 family (R1 = 2.5 mm, ratio 0.5, γ2 = kπ/8), with the largest relative
    // deviations printed for VALIDATION.md; tolerance as in the property test below.
    let r1 = 2.5e-3;
    let mut worst = [0.0f64; 4];
    for k in 1..=8 {
        let gamma2 = PI * k as f64 / 8.0;
        let p = Composite::new(r1, 0.5, gamma2).unwrap();
        let (v, zcm, i1, i3) = quadrature(&Balls::new(r1, 0.5, gamma2), QUARTZ);
        let ic = p.inertia_cm(QUARTZ);
        let dev = [
            rel(p.volume(), v),
            (p.cm_offset() - zcm).abs() / r1,
            rel(ic[0], i1),
            rel(ic[2], i3),
        ];
        worst.iter_mut().zip(dev).for_each(|(w, d)| *w = w.max(d));
    }
    println!(
        "max deviation from quadrature: V {:.1e}, z_cm/R1 {:.1e}, I1' {:.1e}, I3 {:.1e}",
        worst[0], worst[1], worst[2], worst[3]
    );
    assert!(worst.iter().all(|&d| d < 1e-10));
}

#[test]
fn projected_areas_match_strip_integration() {
    let shapes = [
        (1.0, PI),
        (1.0, 2.0),
        (0.5, PI / 8.0),
        (0.5, PI / 2.0),
        (0.5, 5.0 * PI / 8.0),
        (0.5, PI),
        (0.1, 1.5),
        (0.9, 0.3),
    ];
    for (ratio, gamma2) in shapes {
        let r1 = 2.5e-3;
        let p = Composite::new(r1, ratio, gamma2).unwrap();
        let b = Balls::new(r1, ratio, gamma2);
        // Midpoint rule: O(n^-1.5) error from the square-root ends of each disc and
        // O(n^-2) from the kink where the discs cross, ~1e-8 relative at n = 2e5: tolerance 1e-6.
        let strips = b.silhouette_area(200_000);
        let dev = rel(p.projected_area_max(), strips);
        println!(
            "ratio {ratio}, gamma2 {gamma2:.4}: A_max = {:.8e} m², strips rel. dev. {dev:.1e}",
            p.projected_area_max()
        );
        assert!(dev < 1e-6);
        // Seen along the axis: π times the largest section radius², sampled every L/1e5;
        // the section is flat at its maximum, so the sampling error is ~1e-10: tolerance 1e-8.
        let (lo, hi) = b.extent();
        let widest = (0..=100_000)
            .map(|k| b.section2(lo + (hi - lo) * k as f64 / 1e5))
            .fold(0.0, f64::max);
        assert_relative_eq!(
            p.projected_area_min(),
            PI * widest,
            epsilon = 0.0,
            max_relative = 1e-8
        );
        assert!(p.projected_area_min() <= p.projected_area_max());
    }
}

#[test]
fn invalid_parameters_name_parameter_and_range() {
    let cases = [
        (0.0, 0.5, 1.0, "r1", "> 0"),
        (-1e-3, 0.5, 1.0, "r1", "> 0"),
        (f64::NAN, 0.5, 1.0, "r1", "> 0"),
        (f64::INFINITY, 0.5, 1.0, "r1", "> 0"),
        (1e-3, 0.0, 1.0, "ratio", "(0, 1]"),
        (1e-3, -0.5, 1.0, "ratio", "(0, 1]"),
        (1e-3, 1.0 + 1e-12, 1.0, "ratio", "(0, 1]"),
        (1e-3, f64::NAN, 1.0, "ratio", "(0, 1]"),
        (1e-3, 0.5, -1e-12, "gamma2", "[0, π]"),
        (1e-3, 0.5, PI + 1e-12, "gamma2", "[0, π]"),
        (1e-3, 0.5, f64::NAN, "gamma2", "[0, π]"),
    ];
    for (r1, ratio, gamma2, name, range) in cases {
        let err = Composite::new(r1, ratio, gamma2).unwrap_err();
        assert_eq!(err.name, name);
        let msg = err.to_string();
        assert!(msg.starts_with(name) && msg.contains(range), "{msg}");
    }
    // The closed ends of each range are accepted.
    for (ratio, gamma2) in [(1.0, 0.0), (1.0, PI), (1e-9, PI)] {
        assert!(Composite::new(1e-3, ratio, gamma2).is_ok());
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 96, failure_persistence: None, ..ProptestConfig::default() })]

    #[test]
    fn eqs_5_2_5_8_5_9_match_quadrature_of_union(
        r1 in 1e-4f64..5e-3, ratio in 0.1f64..=1.0, gamma2 in 0.0f64..=PI,
    ) {
        let p = Composite::new(r1, ratio, gamma2).unwrap();
        let b = Balls::new(r1, ratio, gamma2);
        let (v, zcm, i1, i3) = quadrature(&b, QUARTZ);
        // Exact quadrature of piecewise polynomials: only rounding remains (~1e-15 per
        // operation over a few hundred operations, plus the I − M z² subtraction): 1e-10.
        prop_assert!(relative_eq!(p.volume(), v, epsilon = 0.0, max_relative = 1e-10));
        prop_assert!(abs_diff_eq!(p.cm_offset(), zcm, epsilon = 1e-10 * r1));
        let ic = p.inertia_cm(QUARTZ);
        for (got, want) in [(ic[0], i1), (ic[1], i1), (ic[2], i3)] {
            prop_assert!(relative_eq!(got, want, epsilon = 0.0, max_relative = 1e-10));
        }
        // Centres seen from the CM, and their separation (the centre distance).
        let c = p.sphere_centres_from_cm();
        for (got, centre) in c.iter().zip(b.c) {
            prop_assert!(abs_diff_eq!(*got, centre - zcm, epsilon = 1e-10 * r1));
        }
        prop_assert!(abs_diff_eq!(c[1] - c[0], b.c[1] - b.c[0], epsilon = 1e-12 * r1));
    }

    #[test]
    fn eq_5_8_partial_sphere_centroids_balance_at_cm(
        r1 in 1e-4f64..5e-3, ratio in 0.1f64..=1.0, gamma2 in 0.0f64..=PI,
    ) {
        // Classical cap of height h of a ball of radius R: volume π h² (3R − h)/3, centroid
        // 3(2R − h)²/(4(3R − h)) from the centre towards the pole (independent of eq 5.7).
        let cap = |r: f64, h: f64| (PI * h * h * (3.0 * r - h) / 3.0, 3.0 * (2.0 * r - h).powi(2) / (4.0 * (3.0 * r - h)));
        let p = Composite::new(r1, ratio, gamma2).unwrap();
        let [c1, c2] = p.sphere_centres_from_cm();
        let plane = -p.cm_offset();
        let (v1, d1) = cap(p.r1, plane - (c1 - p.r1));
        let (v2, d2) = cap(p.r2, (c2 + p.r2) - plane);
        let moment = v1 * (c1 - d1) + v2 * (c2 + d2);
        // Rounding on terms of size V·R1, and the heights are differences of lengths ~R1: 1e-12.
        prop_assert!(abs_diff_eq!(moment, 0.0, epsilon = 1e-12 * p.volume() * r1), "{}", moment);
        prop_assert!(relative_eq!(v1 + v2, p.volume(), epsilon = 0.0, max_relative = 1e-12));
    }
}
