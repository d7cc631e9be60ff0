//! A sphere sliding on the plane with Coulomb friction (eq 3.10) reaches pure rolling at
//! v = (5/7) v0 at t = 2 v0 / (7 μ g), whatever μ.

mod engine_support;

use engine_support::{rolling_time, sliding_sphere, ROLL_R as R, V0};
use surfdem::constants::GRAVITY;
use surfdem::engine::Stepper;

#[test]
fn sliding_sphere_reaches_rolling_at_five_sevenths_v0_for_two_mu() {
    for mu in [0.2, 0.5] {
        let mut w = sliding_sphere(mu, 50.0, Stepper::VelocityVerlet);
        let t_expected = 2.0 * V0 / (7.0 * mu * GRAVITY);
        let t = rolling_time(&mut w);
        // After the transition: average v over one more t_expected.
        let n = (t_expected / w.config().dt) as u64;
        let mut v_sum = 0.0;
        let mut slip_max: f64 = 0.0;
        for _ in 0..n {
            w.step();
            v_sum += w.velocity(0).x;
            let slip = w.velocity(0).x + w.omega(0).y * -R;
            slip_max = slip_max.max(slip.abs());
        }
        let v_mean = v_sum / n as f64;
        println!(
            "mu = {mu}: t_roll expected {t_expected:.6e} obtained {t:.6e}; v/v0 = {:.6} (5/7 = {:.6}); max slip {slip_max:.2e} m/s",
            v_mean / V0,
            5.0 / 7.0
        );
        // The tangential spring (kt = 2/7 k1) rings after the transition with a velocity
        // amplitude μ g sqrt(m/kt)·O(1) ≈ 1e-4 m/s ≈ 1e-3 v0; the crossing time moves by
        // less than that over the deceleration μ g: 1e-3 relative bounds both.
        assert!(
            (t - t_expected).abs() / t_expected < 1e-3,
            "t_roll {t} vs {t_expected}"
        );
        assert!(
            (v_mean / V0 - 5.0 / 7.0).abs() < 1e-3,
            "v/v0 = {}",
            v_mean / V0
        );
        // Pure rolling: the contact point is at rest up to the spring's ringing.
        assert!(slip_max < 2e-3 * V0, "slip {slip_max}");
    }
}
