//! Bed-frame gravity: eqs 4.4–4.5 (seed §4.4.5.1) and the surfdem simulation frame.

use proptest::prelude::*;
use surfdem::theory::bed_frame::{seed_to_sim, sim_to_seed, Slope};
use surfdem::theory::shields::{critical_shields_ratio, max_along_flow_angle};

const G: f64 = 9.81;

fn config() -> ProptestConfig {
    ProptestConfig {
        cases: 512,
        failure_persistence: None,
        ..ProptestConfig::default()
    }
}

fn angle() -> impl Strategy<Value = f64> {
    -1.5..1.5f64
}

fn dot(a: [f64; 3], b: [f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

fn det(m: [[f64; 3]; 3]) -> f64 {
    dot(m[0], cross(m[1], m[2]))
}

proptest! {
    #![proptest_config(config())]

    #[test]
    fn eq_4_5_gravity_keeps_its_magnitude(alpha in angle(), beta in angle()) {
        let s = Slope::new(alpha, beta).unwrap();
        for g in [s.gravity_seed_frame(G), s.gravity_sim_frame(G)] {
            // Rotation of a 9.81 vector: a few ulps of 9.81² in the squared norm.
            prop_assert!((dot(g, g).sqrt() - G).abs() <= 1e-13 * G);
        }
    }

    #[test]
    fn eq_4_4_matrix_is_a_proper_rotation(alpha in angle(), beta in angle()) {
        let a = Slope::new(alpha, beta).unwrap().euler_matrix();
        for i in 0..3 {
            for j in 0..3 {
                let expected = if i == j { 1.0 } else { 0.0 };
                // Products of sines and cosines: rounding ~1e-16 per term.
                prop_assert!((dot(a[i], a[j]) - expected).abs() <= 1e-14);
            }
        }
        prop_assert!((det(a) - 1.0).abs() <= 1e-14);
    }

    #[test]
    fn eq_4_5_matches_its_closed_form(alpha in angle(), beta in angle()) {
        let s = Slope::new(alpha, beta).unwrap();
        let (sa, ca) = alpha.sin_cos();
        let (sb, cb) = beta.sin_cos();
        // Eq 4.5: g′ = −g (sin β, cos α cos β, −sin α cos β); simulation frame (x′, −z′, y′).
        let seed = [-G * sb, -G * ca * cb, G * sa * cb];
        let sim = [-G * sb, -G * sa * cb, -G * ca * cb];
        for k in 0..3 {
            // Same products in a different order: a few ulps of g.
            prop_assert!((s.gravity_seed_frame(G)[k] - seed[k]).abs() <= 1e-14 * G);
            prop_assert!((s.gravity_sim_frame(G)[k] - sim[k]).abs() <= 1e-14 * G);
        }
    }

    #[test]
    fn sim_frame_mapping_is_a_proper_rotation(
        a in prop::array::uniform3(-10.0..10.0f64),
        b in prop::array::uniform3(-10.0..10.0f64),
    ) {
        // A proper rotation preserves cross products: map(a × b) = map(a) × map(b) exactly
        // (the map only permutes and negates components, so no rounding enters).
        prop_assert_eq!(seed_to_sim(cross(a, b)), cross(seed_to_sim(a), seed_to_sim(b)));
        prop_assert_eq!(sim_to_seed(seed_to_sim(a)), a);
    }

    #[test]
    fn beta_only_keeps_gravity_in_the_x_z_plane(beta in angle()) {
        let g = Slope::new(0.0, beta).unwrap().gravity_sim_frame(G);
        // sin 0 = 0 exactly, so the transverse component is exactly zero.
        prop_assert_eq!(g[1], 0.0);
        // Positive β (waves propagate up-slope): gravity opposes onshore (+x) flow.
        prop_assert!(g[0] * beta <= 0.0);
    }

    /// Eqs 4.6–4.8 with the vectors of eq 4.5: at θc/θc0 from eq 4.11 the drag (offshore,
    /// along −x′, magnitude W tan Φ θc/θc0) plus gravity W ĝ′ has a bed-plane magnitude equal
    /// to the stabilising force W tan Φ cos α cos β (eq 4.6), the force normal to the bed.
    #[test]
    fn eq_4_8_force_balance_holds_at_eq_4_11(a in -0.99..0.99f64, b in -0.99..0.99f64) {
        let phi = 26f64.to_radians();
        let alpha = a * phi;
        let beta = b * max_along_flow_angle(alpha, phi).unwrap();
        let slope = Slope::new(alpha, beta).unwrap();
        let ratio = critical_shields_ratio(&slope, phi).unwrap();
        let w = 1.0; // immersed weight; the balance is linear in W
        let g_hat = slope.gravity_seed_frame(1.0);
        let drag = [-w * phi.tan() * ratio, 0.0, 0.0];
        let total = [drag[0] + w * g_hat[0], drag[1] + w * g_hat[1], drag[2] + w * g_hat[2]];
        let in_plane = (total[0] * total[0] + total[2] * total[2]).sqrt();
        let stabilising = w * phi.tan() * alpha.cos() * beta.cos();
        // Eq 4.6 is W tan Φ times the normal load: −g′_y′ / g = cos α cos β.
        prop_assert!((stabilising - w * phi.tan() * -g_hat[1]).abs() <= 1e-14);
        // Both sides O(1); the ratio's rounding carries through a square root: 1e-12.
        prop_assert!((in_plane - stabilising).abs() <= 1e-12, "{} vs {}", in_plane, stabilising);
    }
}

#[test]
fn alpha_positive_points_gravity_along_minus_y() {
    let g = Slope::from_degrees(10.0, 0.0).unwrap().gravity_sim_frame(G);
    assert!(g[1] < 0.0 && g[0] == 0.0 && g[2] < 0.0, "{g:?}");
    // In the seed frame the same component is along +z′ (eq 4.5: +g sin α cos β).
    let seed = Slope::from_degrees(10.0, 0.0)
        .unwrap()
        .gravity_seed_frame(G);
    assert!((seed[2] - G * 10f64.to_radians().sin()).abs() <= 1e-15 * G);
}

#[test]
fn flat_bed_gravity_is_minus_z() {
    assert_eq!(
        Slope::new(0.0, 0.0).unwrap().gravity_sim_frame(G),
        [0.0, 0.0, -G]
    );
}

#[test]
fn slope_rejects_vertical_or_overturned_beds() {
    assert_eq!(
        Slope::new(std::f64::consts::FRAC_PI_2, 0.0)
            .unwrap_err()
            .name,
        "alpha"
    );
    assert_eq!(Slope::new(0.0, -2.0).unwrap_err().name, "beta");
    assert_eq!(Slope::new(f64::NAN, 0.0).unwrap_err().name, "alpha");
    let e = Slope::from_degrees(0.0, 95.0).unwrap_err();
    assert_eq!((e.name.as_ref(), e.value.as_str()), ("beta", "95"), "{e}");
}
