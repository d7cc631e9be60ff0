//! Checks of the rigid-body rotation module (seed §5.3.2) against closed-form
//! torque-free motion (Goldstein 1980 §5.6), conservation laws, an independent RK4
//! integration of Euler's equations written here, and time reversal.

use std::f64::consts::PI;

use nalgebra::{Quaternion, UnitQuaternion, Vector3};
use proptest::prelude::*;
use surfdem::rigid_body::{
    angular_momentum_space, angular_velocity_space, body_to_space, check_inertia, euler_rhs,
    free_rotation_step, quaternion_rate, rotational_energy, space_to_body, splitting_step,
    symmetric_axis, RigidBodyError,
};

type Stepper = fn(&mut UnitQuaternion<f64>, &Vector3<f64>, &Vector3<f64>, f64);

/// Principal moments about the CM of a composite particle of uniform density,
/// written here from seed eqs 5.2, 5.5, 5.7, 5.8 and 5.9 (factor ρπ restored in
/// 5.5, see spec/rigid-rotation.md), with sin γ1 = (R2/R1) sin γ2 (shared circle).
fn composite_inertia(r1: f64, ratio: f64, gamma2: f64, rho: f64) -> Vector3<f64> {
    let r2 = ratio * r1;
    let c2 = gamma2.cos();
    let c1 = (ratio * gamma2.sin()).asin().cos();
    let m1 = rho * PI / 3.0 * r1.powi(3) * (2.0 + 3.0 * c1 - c1.powi(3));
    let m2 = rho * PI / 3.0 * r2.powi(3) * (2.0 - 3.0 * c2 + c2.powi(3));
    let k1 = rho * PI * r1.powi(5);
    let k2 = rho * PI * r2.powi(5);
    let i1 = k1 / 60.0
        * (1.0 + c1)
        * (16.0 + 29.0 * c1 + 11.0 * c1.powi(2) - c1.powi(3) + c1.powi(4))
        + k2 / 60.0 * (1.0 - c2) * (16.0 - 29.0 * c2 + 11.0 * c2.powi(2) + c2.powi(3) + c2.powi(4));
    let i3 = k1 / 30.0
        * (1.0 + c1)
        * (8.0 + 7.0 * c1 - 7.0 * c1.powi(2) - 3.0 * c1.powi(3) + 3.0 * c1.powi(4))
        + k2 / 30.0
            * (1.0 - c2)
            * (8.0 - 7.0 * c2 - 7.0 * c2.powi(2) + 3.0 * c2.powi(3) + 3.0 * c2.powi(4));
    let z1 =
        -rho * PI * r1.powi(4) / m1 * (0.25 + 2.0 / 3.0 * c1 + 0.5 * c1 * c1 - c1.powi(4) / 12.0);
    let z2 =
        rho * PI * r2.powi(4) / m2 * (0.25 - 2.0 / 3.0 * c2 + 0.5 * c2 * c2 - c2.powi(4) / 12.0);
    let zcm = (m1 * z1 + m2 * z2) / (m1 + m2);
    let i1_cm = i1 - (m1 + m2) * zcm * zcm;
    Vector3::new(i1_cm, i1_cm, i3)
}

/// The composite of the brief: R1 = 1.25 mm, R2:R1 = 0.5, γ2 = 5π/8, quartz 2650 kg/m³.
fn composite() -> Vector3<f64> {
    composite_inertia(1.25e-3, 0.5, 5.0 * PI / 8.0, 2650.0)
}

/// A generic initial orientation, so no test relies on body and space axes coinciding.
fn tilted() -> UnitQuaternion<f64> {
    UnitQuaternion::from_scaled_axis(Vector3::new(0.3, -0.7, 1.1))
}

/// Space-frame L of a body at orientation q spinning with body-frame ω.
fn l_from_body(
    q: &UnitQuaternion<f64>,
    omega_body: &Vector3<f64>,
    inertia: &Vector3<f64>,
) -> Vector3<f64> {
    body_to_space(q, &omega_body.component_mul(inertia))
}

fn omega_body(q: &UnitQuaternion<f64>, l: &Vector3<f64>, inertia: &Vector3<f64>) -> Vector3<f64> {
    space_to_body(q, l).component_div(inertia)
}

/// A torque-free run: `n` steps of `step` of length `dt` from orientation tilted() with
/// body-frame ω `w0`, which fixes the space-frame L.
struct Spin {
    step: Stepper,
    inertia: Vector3<f64>,
    w0: Vector3<f64>,
    dt: f64,
    n: usize,
}

impl Spin {
    fn new(step: Stepper, inertia: Vector3<f64>, w0: Vector3<f64>, dt: f64, n: usize) -> Self {
        Self {
            step,
            inertia,
            w0,
            dt,
            n,
        }
    }

    /// The initial (q, L).
    fn start(&self) -> (UnitQuaternion<f64>, Vector3<f64>) {
        let q = tilted();
        (q, l_from_body(&q, &self.w0, &self.inertia))
    }

    /// Runs the steps, calling `each(i, q, L)` after step i; returns the final (q, L).
    fn each(
        &self,
        mut each: impl FnMut(usize, &UnitQuaternion<f64>, &Vector3<f64>),
    ) -> (UnitQuaternion<f64>, Vector3<f64>) {
        let (mut q, l) = self.start();
        for i in 0..self.n {
            (self.step)(&mut q, &l, &self.inertia, self.dt);
            each(i, &q, &l);
        }
        (q, l)
    }

    /// Precession rate of the body-frame (ω1, ω2) phase over the run: net phase =
    /// final − initial atan2 plus 2π per counted wrap. (Summing the per-step increments
    /// instead would add a systematic rounding of up to ulp(phase)/2 per step, ~1e-11
    /// relative here, because every increment is the same number.)
    fn precession_rate(&self) -> f64 {
        let first = self.w0.y.atan2(self.w0.x);
        let mut last = first;
        let mut wraps = 0_i64;
        self.each(|_, q, l| {
            let w = omega_body(q, l, &self.inertia);
            let now = w.y.atan2(w.x);
            // One step turns the phase by Ω dt ≪ π, so a jump > π is a wrap.
            if now - last > PI {
                wraps -= 1;
            } else if last - now > PI {
                wraps += 1;
            }
            last = now;
        });
        (last - first + 2.0 * PI * wraps as f64) / (self.n as f64 * self.dt)
    }
}

/// Body-frame ω (ω1, 0, ω3) with ω3 = 100 rad/s and ω⊥ = 40 rad/s.
fn top_spin() -> Vector3<f64> {
    Vector3::new(40.0, 0.0, 100.0)
}

fn symmetric_tops() -> [(&'static str, Vector3<f64>); 3] {
    [
        ("composite", composite()),
        ("I3/I1=0.6", Vector3::new(1.0, 1.0, 0.6)),
        ("I3/I1=1.4", Vector3::new(1.0, 1.0, 1.4)),
    ]
}

#[test]
fn goldstein_5_6_symmetric_top_precession_rate_exact_step() {
    let w0 = top_spin();
    let dt = 1e-3 / w0.norm(); // |ω| dt = 1e-3
    for (name, inertia) in symmetric_tops() {
        assert_eq!(
            symmetric_axis(&inertia),
            Some(2),
            "{name}: symmetric about body axis 3"
        );
        let expected = (inertia.z - inertia.x) / inertia.x * w0.z;
        let periods = 20.0;
        let n = (periods * 2.0 * PI / expected.abs() / dt) as usize;
        let got = Spin::new(free_rotation_step, inertia, w0, dt, n).precession_rate();
        let rel = (got - expected).abs() / expected.abs();
        println!("precession exact {name}: Ω = {got:.15e}, expected {expected:.15e}, rel err {rel:.2e}, {n} steps");
        // The step is the exact flow: only round-off, ~1e-16 rad per step over
        // ≤ 1e6 steps on a phase of 20·2π rad, i.e. < 1e-10 / 125 relative. 1e-11 leaves margin.
        assert!(rel < 1e-11, "{name}: relative error {rel:e}");
    }
}

#[test]
fn goldstein_5_6_symmetric_top_precession_rate_splitting_is_second_order() {
    let w0 = top_spin();
    for (name, inertia) in symmetric_tops() {
        let expected = (inertia.z - inertia.x) / inertia.x * w0.z;
        let t = 20.0 * 2.0 * PI / expected.abs();
        let mut errors = Vec::new();
        for h in [4e-3, 2e-3, 1e-3] {
            let dt = h / w0.norm();
            let n = (t / dt) as usize;
            let got = Spin::new(splitting_step, inertia, w0, dt, n).precession_rate();
            let rel = (got - expected).abs() / expected.abs();
            println!(
                "precession splitting {name}: |ω|dt = {h:e}, Ω = {got:.12e}, rel err {rel:.3e}"
            );
            // A second-order splitting shifts the rate by c (|ω| dt)² with c the
            // size of the nested commutators of the axis terms, O(1) here (measured
            // c ≤ 0.21); a bound of 1·(|ω|dt)² would fail for any first-order error.
            assert!(rel < h * h, "{name}: rel err {rel:e} at |ω|dt = {h:e}");
            errors.push(rel);
        }
        for pair in errors.windows(2) {
            let p = (pair[0] / pair[1]).log2();
            println!("precession splitting {name}: measured order {p:.3}");
            // Second order: halving dt divides the error by 4 (p = 2 ± 0.2 allowing
            // for the O(dt⁴) term and the phase read-out error).
            assert!((1.8..2.2).contains(&p), "{name}: order {p}");
        }
    }
}

impl Spin {
    /// Runs the steps and returns the maximum relative deviations of energy, of |π| =
    /// |Rᵀ L| and of L rebuilt from body components, and the drift of the energy
    /// (mean over the last 1 % of steps minus mean over the first 1 %).
    fn conservation(&self) -> [f64; 4] {
        let (n, inertia) = (self.n, &self.inertia);
        let (q0, l0) = self.start();
        let e0 = rotational_energy(&q0, &l0, inertia);
        let window = n / 100;
        let (mut de, mut dpi, mut dl, mut head, mut tail) = (0.0_f64, 0.0_f64, 0.0_f64, 0.0, 0.0);
        self.each(|i, q, l| {
            let e = rotational_energy(q, l, inertia);
            de = de.max((e - e0).abs() / e0);
            dpi = dpi.max((space_to_body(q, l).norm() - l.norm()).abs() / l.norm());
            let rebuilt =
                angular_momentum_space(q, &angular_velocity_space(q, l, inertia), inertia);
            dl = dl.max((rebuilt - l).amax() / l.norm());
            if i < window {
                head += e / window as f64;
            } else if i >= n - window {
                tail += e / window as f64;
            }
        });
        [de, dpi, dl, (tail - head).abs() / e0]
    }
}

#[test]
fn energy_and_l_conserved_over_1e6_steps() {
    let w0 = Vector3::new(40.0, -25.0, 100.0);
    let dt = 1e-3 / w0.norm();
    let cases = [
        ("symmetric composite", composite()),
        ("asymmetric (1, 2, 2.5)", Vector3::new(1.0, 2.0, 2.5)),
    ];
    for (name, inertia) in cases {
        let [de, dpi, dl, drift] =
            Spin::new(free_rotation_step, inertia, w0, dt, 1_000_000).conservation();
        println!("conservation {name}: max|ΔE|/E {de:.2e}, drift {drift:.2e}, max|Δ|π||/|L| {dpi:.2e}, max|ΔL_i|/|L| {dl:.2e}");
        // Energy: exact flow (symmetric) or a splitting whose modified Hamiltonian
        // is within O((|ω|dt)²) = O(1e-6)·c of H (asymmetric; bounded, no drift).
        assert!(de < 1e-6, "{name}: energy error {de:e}");
        assert!(drift < 1e-6, "{name}: energy drift {drift:e}");
        // |π| and L: rotations only, so round-off (~1e-16 per step, random walk over
        // 1e6 steps ~1e-13) as long as q stays unit; 1e-11 would catch a |q| drift.
        assert!(dpi < 1e-11, "{name}: |π| error {dpi:e}");
        assert!(dl < 1e-11, "{name}: L component error {dl:e}");
    }
}

/// Classical RK4 (written here, independent of the stepper) of Euler's equations
/// and the quaternion rate, state (q, ω_body), torque-free. Returns (q, ω_body).
fn rk4(
    q0: UnitQuaternion<f64>,
    w0: Vector3<f64>,
    inertia: &Vector3<f64>,
    dt: f64,
    n: usize,
) -> (UnitQuaternion<f64>, Vector3<f64>) {
    let zero = Vector3::zeros();
    let rate = |q: &Quaternion<f64>, w: &Vector3<f64>| {
        // quaternion_rate is linear in q, so an RK4 stage value need not be unit.
        (
            quaternion_rate(&UnitQuaternion::new_unchecked(*q), w),
            euler_rhs(w, &zero, inertia),
        )
    };
    let (mut q, mut w) = (q0.into_inner(), w0);
    for _ in 0..n {
        let (a1, b1) = rate(&q, &w);
        let (a2, b2) = rate(&(q + a1 * (dt / 2.0)), &(w + b1 * (dt / 2.0)));
        let (a3, b3) = rate(&(q + a2 * (dt / 2.0)), &(w + b2 * (dt / 2.0)));
        let (a4, b4) = rate(&(q + a3 * dt), &(w + b3 * dt));
        q += (a1 + a2 * 2.0 + a3 * 2.0 + a4) * (dt / 6.0);
        w += (b1 + b2 * 2.0 + b3 * 2.0 + b4) * (dt / 6.0);
    }
    (UnitQuaternion::new_normalize(q), w)
}

impl Spin {
    /// Runs the steps; returns the final (q, ω_body).
    fn end(&self) -> (UnitQuaternion<f64>, Vector3<f64>) {
        let (q, l) = self.each(|_, _, _| {});
        (q, omega_body(&q, &l, &self.inertia))
    }
}

#[test]
fn dlm_1997_splitting_orientation_error_is_second_order() {
    let inertia = Vector3::new(1.0, 2.0, 2.5);
    let w0 = Vector3::new(0.7, -1.1, 0.5);
    let t = 3.0; // several tumbling periods' worth of body motion (|ω| ≈ 1.4 rad/s)
                 // Reference: RK4 with dt = 1e-4, error O(dt⁴) ≈ 1e-15, far below the
                 // splitting errors (≥ 1e-6) it is compared with.
    let (q_ref, w_ref) = rk4(tilted(), w0, &inertia, t / 30_000.0, 30_000);
    let errors: Vec<f64> = [75, 150, 300, 600]
        .iter()
        .map(|&n| {
            let (q, w) = Spin::new(free_rotation_step, inertia, w0, t / n as f64, n).end();
            let e = q.angle_to(&q_ref);
            println!(
                "order: dt = {:.4e}, orientation error {e:.4e} rad, ω error {:.4e}",
                t / n as f64,
                (w - w_ref).norm()
            );
            e
        })
        .collect();
    for pair in errors.windows(2) {
        let p = (pair[0] / pair[1]).log2();
        println!("order: measured p = {p:.4}");
        // Second order, p = 2 up to the O(dt⁴) term: ±0.2.
        assert!((1.8..2.2).contains(&p), "order {p}");
    }
}

#[test]
fn euler_rhs_rk4_matches_exact_symmetric_step_and_splitting() {
    let w0 = Vector3::new(30.0, -10.0, 80.0);
    let t = 0.2;
    for (name, inertia) in [
        ("composite", composite()),
        ("asymmetric", Vector3::new(1.0, 2.0, 2.5)),
    ] {
        let (q_ref, w_ref) = rk4(tilted(), w0, &inertia, t / 200_000.0, 200_000);
        let n = 20_000; // |ω| dt ≈ 8.6e-4
        let (q, w) = Spin::new(free_rotation_step, inertia, w0, t / n as f64, n).end();
        let dw = (w - w_ref).norm() / w0.norm();
        let dq = q.angle_to(&q_ref);
        println!("rk4 vs step {name}: |Δω|/|ω| {dw:.3e}, orientation {dq:.3e} rad");
        let tol = if symmetric_axis(&inertia).is_some() {
            // Exact step: only RK4's error (|ω| dt_rk4 ≈ 8.6e-5, error ~ (·)⁴ per
            // unit time ≈ 1e-14) and round-off over 2e5 steps: 1e-10 leaves margin.
            1e-10
        } else {
            // Splitting error c (|ω| dt)² with c ≤ 10 over |ω| t ≈ 17 rad: ≤ 1e-5.
            1e-5
        };
        assert!(
            dw < tol && dq < tol,
            "{name}: Δω {dw:e}, Δq {dq:e} > {tol:e}"
        );
    }
}

#[test]
fn sphere_spins_about_fixed_axis_exactly() {
    let inertia = Vector3::repeat(3.3e-12);
    let axis = Vector3::new(1.0, 2.0, -2.0).normalize();
    let omega = 250.0;
    let dt = 4e-6;
    let n = 100_000;
    let q0 = tilted();
    let l = axis * (omega * inertia.x);
    let mut q = q0;
    for _ in 0..n {
        free_rotation_step(&mut q, &l, &inertia, dt);
    }
    let expected = UnitQuaternion::from_scaled_axis(axis * (omega * dt * n as f64)) * q0;
    let err = q.angle_to(&expected);
    let w = angular_velocity_space(&q, &l, &inertia);
    println!(
        "sphere: angle error {err:.3e} rad after {:.1} rad; ω drift {:.2e}",
        omega * dt * n as f64,
        (w - axis * omega).norm() / omega
    );
    // Exact flow: round-off only, ≤ 1e5 steps × 1e-16 rad.
    assert!(err < 1e-11, "angle error {err:e}");
    assert!((w - axis * omega).norm() < 1e-12 * omega);
}

#[test]
fn goldstein_5_6_intermediate_axis_unstable_extremes_stable() {
    let inertia = Vector3::new(1.0, 2.0, 3.0);
    let eps = 1e-6;
    let dt = 1e-3;
    let n = 40_000; // t = 40 for ω ≈ 1 rad/s
    for axis in 0..3 {
        let mut w0 = Vector3::repeat(eps);
        w0[axis] = 1.0;
        let mut max_off = 0.0_f64;
        Spin::new(free_rotation_step, inertia, w0, dt, n).each(|_, q, l| {
            let w = omega_body(q, l, &inertia);
            max_off = max_off.max(((w.norm_squared() - w[axis] * w[axis]).max(0.0)).sqrt());
        });
        println!(
            "stability axis {}: max transverse |ω| {max_off:.3e} from {eps:e}",
            axis + 1
        );
        if axis == 1 {
            // Intermediate axis: linear growth rate √((I2−I1)(I3−I2)/(I1 I3)) ω = 0.58/s,
            // 1e-6·e^(0.58·40) ≫ 1: the body tumbles, transverse ω becomes O(1).
            assert!(max_off > 0.5, "intermediate axis did not tumble");
        } else {
            // Min/max axis a: the linearised Euler equations keep the transverse ω on
            // the ellipse Σ_j I_j (I_j − I_a) ω_j² = const (energy and |L|² combined);
            // from (ε, ε) that bounds the transverse |ω| by 2ε (axis 1) and 2ε (axis 3);
            // 10ε leaves room for O(ε²) nonlinear terms and the splitting's O(dt²).
            assert!(
                max_off < 10.0 * eps,
                "axis {} not stable: {max_off:e}",
                axis + 1
            );
        }
    }
}

#[test]
fn time_reversal_recovers_orientation() {
    let w0 = Vector3::new(40.0, -25.0, 100.0);
    let dt = 1e-3 / w0.norm();
    for (name, inertia) in [
        ("composite", composite()),
        ("asymmetric", Vector3::new(1.0, 2.0, 2.5)),
    ] {
        let q0 = tilted();
        let l = l_from_body(&q0, &w0, &inertia);
        let mut q = q0;
        for _ in 0..10_000 {
            free_rotation_step(&mut q, &l, &inertia, dt);
        }
        for _ in 0..10_000 {
            free_rotation_step(&mut q, &(-l), &inertia, dt);
        }
        let err = q.angle_to(&q0);
        println!("reversal {name}: {err:.3e} rad after 2×10⁴ steps");
        // Symmetric composition of exact sub-flows: the reversed run retraces the
        // forward one; only round-off (~1e-16 rad/step) remains.
        assert!(err < 1e-12, "{name}: {err:e}");
    }
}

#[test]
fn check_inertia_rejects_bad_moments() {
    assert!(check_inertia(&composite()).is_ok());
    assert!(check_inertia(&Vector3::new(1.0, 1.0, 2.0)).is_ok()); // thin disc: I3 = I1 + I2
    assert_eq!(
        check_inertia(&Vector3::new(1.0, -1.0, 1.0)),
        Err(RigidBodyError::NonPositiveMoment {
            axis: 2,
            value: -1.0
        })
    );
    assert!(matches!(
        check_inertia(&Vector3::new(1.0, 1.0, f64::NAN)),
        Err(RigidBodyError::NonPositiveMoment { axis: 3, .. })
    ));
    assert!(matches!(
        check_inertia(&Vector3::new(1.0, 1.0, 2.1)),
        Err(RigidBodyError::TriangleInequality { axis: 3, .. })
    ));
}

fn arb_vec(scale: f64) -> impl Strategy<Value = Vector3<f64>> {
    prop::array::uniform3(-scale..scale).prop_map(Vector3::from)
}

fn arb_inertia() -> impl Strategy<Value = Vector3<f64>> {
    // Moments in [1, 2]: always satisfy the triangle inequality.
    prop::array::uniform3(1.0..2.0f64).prop_map(Vector3::from)
}

fn arb_q() -> impl Strategy<Value = UnitQuaternion<f64>> {
    arb_vec(3.0).prop_map(UnitQuaternion::from_scaled_axis)
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 256, failure_persistence: None, ..ProptestConfig::default() })]

    // Round-off bounds below: a few operations on O(10) numbers, ≤ 1e-12 absolute.

    #[test]
    fn frames_are_inverse_rotations(q in arb_q(), v in arb_vec(10.0)) {
        let s = body_to_space(&q, &v);
        prop_assert!((s.norm() - v.norm()).abs() < 1e-12);
        prop_assert!((space_to_body(&q, &s) - v).norm() < 1e-12);
    }

    #[test]
    fn goldstein_5_1_omega_and_l_inverse_and_energy_half_omega_dot_l(
        q in arb_q(), l in arb_vec(10.0), inertia in arb_inertia()
    ) {
        let w = angular_velocity_space(&q, &l, &inertia);
        prop_assert!((angular_momentum_space(&q, &w, &inertia) - l).norm() < 1e-12);
        prop_assert!((rotational_energy(&q, &l, &inertia) - 0.5 * w.dot(&l)).abs() < 1e-12);
    }

    #[test]
    fn goldstein_5_5_euler_rhs_power_and_momentum_balance(
        w in arb_vec(10.0), tau in arb_vec(10.0), inertia in arb_inertia()
    ) {
        // dT/dt = ω·τ and d|Iω|²/dt /2 = (Iω)·τ: the gyroscopic term does no work
        // and only turns the body-frame momentum.
        let dw = euler_rhs(&w, &tau, &inertia);
        let l = w.component_mul(&inertia);
        prop_assert!((w.dot(&dw.component_mul(&inertia)) - w.dot(&tau)).abs() < 1e-10);
        prop_assert!((l.dot(&dw.component_mul(&inertia)) - l.dot(&tau)).abs() < 1e-10);
    }

    #[test]
    fn quaternion_rate_is_tangent_and_matches_space_rate(q in arb_q(), w in arb_vec(10.0)) {
        let dq = quaternion_rate(&q, &w);
        prop_assert!(q.quaternion().dot(&dq).abs() < 1e-12);
        // ½ q ⊗ (0, ω_b) = ½ (0, ω_s) ⊗ q with ω_s = R ω_b.
        let space = Quaternion::from_imag(body_to_space(&q, &w)) * q.into_inner() * 0.5;
        prop_assert!((dq - space).norm() < 1e-12);
    }

    #[test]
    fn free_step_matches_splitting_limit_for_any_symmetric_body(
        q in arb_q(), l in arb_vec(1.0), i1 in 1.0..2.0f64, i3 in 1.0..2.0f64
    ) {
        // Exact step vs 64 splitting sub-steps over |ω|dt ≤ 2e-2: splitting error
        // ≤ c (|ω|dt/64)²·64 ≈ 1e-7; a wrong exact flow would differ by O(|ω|dt).
        let inertia = Vector3::new(i1, i1, i3);
        let dt = 0.02 / 1.8;
        let mut exact = q;
        free_rotation_step(&mut exact, &l, &inertia, dt);
        let mut split = q;
        for _ in 0..64 {
            splitting_step(&mut split, &l, &inertia, dt / 64.0);
        }
        prop_assert!(exact.angle_to(&split) < 1e-7);
    }
}

/// Heavy symmetric top about a fixed pivot (moments about the pivot, m g d = 1,
/// g along −z), advanced with the module-doc recipe: half kick, free step, half
/// kick. Returns the maximum relative energy error and the maximum changes of
/// L_z and of π3 = ẑ'·L over `n` steps.
fn heavy_top(dt: f64, n: usize) -> [f64; 3] {
    let inertia = Vector3::new(1.0, 1.0, 0.5);
    let mgd = 1.0;
    let torque = |q: &UnitQuaternion<f64>| {
        body_to_space(q, &Vector3::z()).cross(&Vector3::new(0.0, 0.0, -mgd))
    };
    let energy = |q: &UnitQuaternion<f64>, l: &Vector3<f64>| {
        rotational_energy(q, l, &inertia) + mgd * body_to_space(q, &Vector3::z()).z
    };
    let mut q = UnitQuaternion::from_scaled_axis(Vector3::new(0.5, 0.0, 0.0));
    let mut l = l_from_body(&q, &Vector3::new(0.3, -0.2, 10.0), &inertia);
    let (e0, lz0, pi30) = (energy(&q, &l), l.z, space_to_body(&q, &l).z);
    let mut tau = torque(&q);
    let (mut de, mut dlz, mut dpi3) = (0.0_f64, 0.0_f64, 0.0_f64);
    for _ in 0..n {
        l += tau * (dt / 2.0);
        free_rotation_step(&mut q, &l, &inertia, dt);
        tau = torque(&q);
        l += tau * (dt / 2.0);
        de = de.max((energy(&q, &l) - e0).abs() / e0.abs());
        dlz = dlz.max((l.z - lz0).abs() / l.norm());
        dpi3 = dpi3.max((space_to_body(&q, &l).z - pi30).abs() / l.norm());
    }
    [de, dlz, dpi3]
}

#[test]
fn rotational_verlet_recipe_heavy_top_conserves_and_is_second_order() {
    let t = 20.0; // ≈ 30 nutation periods (nutation rate I3 ω3 / I1 = 5 rad/s)
    let mut errors = Vec::new();
    for dt in [2e-3, 1e-3, 5e-4] {
        let [de, dlz, dpi3] = heavy_top(dt, (t / dt) as usize);
        println!("heavy top dt = {dt:e}: max|ΔE|/E {de:.4e}, max|ΔL_z|/|L| {dlz:.2e}, max|Δπ3|/|L| {dpi3:.2e}");
        // The gravity torque is ⊥ ẑ' and the free step conserves π3 exactly, so π3
        // changes by round-off only (~1e-16 per step). L_z: the torque's z component
        // is identically 0 (a weak check of the kicks: any stray torque would show).
        assert!(dlz < 1e-11 && dpi3 < 1e-11, "L_z {dlz:e}, π3 {dpi3:e}");
        errors.push(de);
    }
    for pair in errors.windows(2) {
        let p = (pair[0] / pair[1]).log2();
        println!("heavy top: energy-error order {p:.3}");
        // Symplectic second-order method: bounded energy error ∝ dt²; ±0.2 for the
        // maximum over a finite run sampling the oscillation differently.
        assert!((1.8..2.2).contains(&p), "order {p}");
    }
}
