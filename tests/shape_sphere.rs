//! Sphere mass properties against independent quadratures (spec/shape-sphere.md).

use std::f64::consts::PI;
use surfdem::shape::sphere::Sphere;

const RADII: [f64; 4] = [1e-4, 5.5e-4, 2.5e-3, 1.7];
const QUARTZ: f64 = surfdem::constants::QUARTZ_DENSITY;

/// ∫_{-R}^{R} f(z) dz by 3-point Gauss–Legendre, exact for polynomials of degree ≤ 5.
fn gauss3(r: f64, f: impl Fn(f64) -> f64) -> f64 {
    let x = (0.6f64).sqrt();
    r * (8.0 / 9.0 * f(0.0) + 5.0 / 9.0 * (f(-x * r) + f(x * r)))
}

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs()
}

#[test]
fn volume_and_mass_equal_disc_integral() {
    for r in RADII {
        let s = Sphere::new(r).unwrap();
        // dV = π (R² − z²) dz, a quadratic: the quadrature is exact, only rounding remains.
        let v = gauss3(r, |z| PI * (r * r - z * z));
        assert!(rel(s.volume(), v) < 1e-14, "r = {r}: {} vs {v}", s.volume());
        assert!(rel(s.mass(QUARTZ), QUARTZ * v) < 1e-14);
    }
}

#[test]
fn moment_of_inertia_two_fifths_m_r2_equals_disc_integral() {
    for r in RADII {
        let s = Sphere::new(r).unwrap();
        // dI = ρ π (R² − z²)² / 2 dz (thin discs about their axis), a quartic: exact quadrature.
        let i = gauss3(r, |z| QUARTZ * PI * (r * r - z * z).powi(2) / 2.0);
        // About a diameter instead: dI = ρ π [(R² − z²)²/4 + (R² − z²) z²] dz; a sphere has one value.
        let i_perp = gauss3(r, |z| {
            let a2 = r * r - z * z;
            QUARTZ * PI * (a2 * a2 / 4.0 + a2 * z * z)
        });
        let got = s.moment_of_inertia(QUARTZ);
        println!("r = {r}: I = {got:.6e}, disc integral {i:.6e}, about a diameter {i_perp:.6e}");
        assert!(rel(got, i) < 1e-14 && rel(got, i_perp) < 1e-14);
    }
}

#[test]
fn projected_area_equals_strip_integral() {
    for r in RADII {
        let s = Sphere::new(r).unwrap();
        // Midpoint rule on the chord width 2√(R² − z²); its error is O(n^-1.5) from the
        // square-root end points, about 1e-8 relative for n = 1e5: tolerance 1e-6.
        let n = 100_000;
        let h = 2.0 * r / n as f64;
        let area: f64 = (0..n)
            .map(|k| {
                let z = -r + (k as f64 + 0.5) * h;
                2.0 * (r * r - z * z).sqrt() * h
            })
            .sum();
        assert!(
            rel(s.projected_area(), area) < 1e-6,
            "{} vs {area}",
            s.projected_area()
        );
    }
}

#[test]
fn invalid_radius_is_rejected_naming_radius_and_range() {
    for bad in [0.0, -1e-3, f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
        let err = Sphere::new(bad).unwrap_err();
        assert_eq!(err.name, "radius");
        let msg = err.to_string();
        assert!(msg.contains("radius") && msg.contains("> 0"), "{msg}");
    }
}
