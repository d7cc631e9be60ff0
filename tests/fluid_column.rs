//! The slab fluid (spec/fluid.md): tridiagonal solver, Stokes' second problem,
//! steady laminar flow, the law of the wall under eq 3.11, momentum budget, and the two
//! tops (stress-free, held at the free stream) against their finite-depth solutions.
use approx::{assert_abs_diff_eq, assert_relative_eq};
use surfdem::fluid::column::{FluidProperties, SlabColumn};
use surfdem::fluid::eddy_viscosity::MixingLength;
use surfdem::fluid::tridiagonal;
use surfdem::observe::fit;

const WATER: FluidProperties = FluidProperties {
    density: 1000.0,
    kinematic_viscosity: 1.0e-6,
};

#[test]
fn thomas_algorithm_matches_dense_lu_from_faer() {
    use faer::prelude::*;
    let n = 30;
    // Diagonally dominant like the fluid matrices: mass term + Laplacian.
    let lower: Vec<f64> = (0..n).map(|i| -0.3 - 0.01 * (i % 7) as f64).collect();
    let upper: Vec<f64> = (0..n).map(|i| -0.2 - 0.02 * (i % 5) as f64).collect();
    let diag: Vec<f64> = (0..n)
        .map(|i| 1.0 + lower[i].abs() + upper[i].abs())
        .collect();
    let rhs0: Vec<f64> = (0..n).map(|i| (i as f64 * 0.7).sin()).collect();
    let a = faer::Mat::<f64>::from_fn(n, n, |i, j| {
        if i == j {
            diag[i]
        } else if j + 1 == i {
            lower[i]
        } else if i + 1 == j {
            upper[i]
        } else {
            0.0
        }
    });
    let b = faer::Mat::<f64>::from_fn(n, 1, |i, _| rhs0[i]);
    let dense = a.partial_piv_lu().solve(&b);
    let mut x = rhs0.clone();
    let mut scratch = vec![0.0; n];
    tridiagonal::solve_in_place(&lower, &diag, &upper, &mut x, &mut scratch);
    for i in 0..n {
        // Both solvers are backward stable on a well-conditioned (cond < 10) matrix.
        assert_abs_diff_eq!(x[i], dense[(i, 0)], epsilon = 1e-13);
    }
}

/// Stokes' second problem: u = U0[cos ωt − e^(−z/δ) cos(ωt − z/δ)], δ = √(2ν/ω).
fn stokes_exact(u0: f64, omega: f64, nu: f64, z: f64, t: f64) -> f64 {
    let delta = (2.0 * nu / omega).sqrt();
    u0 * ((omega * t).cos() - (-z / delta).exp() * (omega * t - z / delta).cos())
}

/// Max error over slabs and over the second period, relative to U0, for slab thickness h.
fn stokes_error(h: f64) -> f64 {
    let (u0, period, nu) = (1.0, 6.0, WATER.kinematic_viscosity);
    let omega = 2.0 * std::f64::consts::PI / period;
    let height = 0.024; // 17 δ: e^(−17) is far below any tolerance here.
    let n = (height / h).round() as usize;
    let mut col = SlabColumn::new(n, h, WATER, None, 0.5).unwrap();
    for i in 0..n {
        col.velocity_mut(0)[i] = stokes_exact(u0, omega, nu, col.z_centre(i), 0.0);
    }
    let steps = 4000; // per period; Crank–Nicolson's time error (ω dt)² ≈ 2.5e-6 is negligible.
    let dt = period / steps as f64;
    let mut worst: f64 = 0.0;
    for s in 0..2 * steps {
        let t_mid = (s as f64 + 0.5) * dt;
        col.step(dt, [-u0 * omega * (omega * t_mid).sin(), 0.0]);
        if s >= steps {
            let t = (s + 1) as f64 * dt;
            for i in 0..n {
                let e =
                    (col.velocity(0)[i] - stokes_exact(u0, omega, nu, col.z_centre(i), t)).abs();
                worst = worst.max(e / u0);
            }
        }
    }
    worst
}

#[test]
fn stokes_second_problem_converges_with_slab_thickness() {
    // 1 mm (the seed's slabs) and three finer thicknesses for the asymptotic order.
    let hs = [1.0e-3, 0.5e-3, 0.25e-3, 0.125e-3];
    let errors: Vec<f64> = hs.iter().map(|&h| stokes_error(h)).collect();
    let order = fit::power_law(&hs[1..], &errors[1..]).unwrap().exponent;
    println!("Stokes layer: h = {hs:?} m, max |u − u_exact|/U0 = {errors:?}, order {order:.3}");
    // Cell-centred finite volumes with a half-cell wall flux: second order in h once h ≪ δ.
    assert!(order > 1.8 && order < 2.3, "order {order}");
    // The leading error is the discrete Laplacian's (kh)²/12 with |k|² = 2/δ²: ≈ 9 % of U0 at the
    // seed's 1 mm slabs (δ = 1.38 mm), a laminar Stokes layer being under-resolved there.
    let estimate = 2.0 * (1.0e-3f64 / 1.38e-3).powi(2) / 12.0;
    assert!(
        errors[0] < 1.5 * estimate,
        "error at 1 mm: {} (estimate {estimate})",
        errors[0]
    );
    assert!(errors[3] < 0.002, "error at 0.125 mm: {}", errors[3]);
}

#[test]
fn steady_laminar_flow_reaches_the_parabolic_profile() {
    // Constant pressure gradient (free-stream acceleration a), no slip at z = 0, no stress at z = H:
    // ν u'' = −a  →  u = (a/ν)(H z − z²/2).
    let (h, n, a) = (1.0e-3, 40, 1.0e-5);
    let height = h * n as f64;
    let mut col = SlabColumn::new(n, h, WATER, None, 1.0).unwrap();
    // Backward Euler with steps of 20 s: the slowest mode decays over 4H²/(π²ν) ≈ 650 s.
    for _ in 0..1500 {
        col.step(20.0, [a, 0.0]);
    }
    let nu = WATER.kinematic_viscosity;
    let u_max = a * height * height / (2.0 * nu);
    for i in 0..n {
        let z = col.z_centre(i);
        let exact = a / nu * (height * z - z * z / 2.0);
        // The interior stencil is exact for a parabola; the half-cell wall flux shifts the whole
        // profile by a h²/(8ν), i.e. (h/H)²/4 of u_max (1.6e-4 here), plus time-stepping residue.
        let tol = 0.25 * (h / height).powi(2) * u_max + 1e-6 * u_max;
        assert_abs_diff_eq!(col.velocity(0)[i], exact, epsilon = tol);
    }
    // Force balance: the wall carries the whole pressure-gradient force ρ a H.
    let tau = col.bottom_stress()[0];
    assert_relative_eq!(
        tau,
        -WATER.density * a * height,
        epsilon = 0.0,
        max_relative = 1e-9
    );
}

/// Steady pressure-driven flow with eddy viscosity; returns the fitted slope of u against ln(z − z0)
/// over the near-bed band and the friction velocity.
fn log_layer_slope(kappa: f64) -> (f64, f64) {
    let (h, n) = (1.0e-3, 100);
    let height = h * n as f64;
    let u_star: f64 = 0.05;
    let a = u_star * u_star / height; // τ_b = ρ a H = ρ u*²
    let z0 = 0.0;
    let mixing = MixingLength { kappa, z0 };
    let mut col = SlabColumn::new(n, h, WATER, Some(mixing), 1.0).unwrap();
    // Spin-up takes ~ū/a ≈ 70 s; Newton-linearised backward Euler converges with 1 s steps.
    for _ in 0..1500 {
        col.step(1.0, [a, 0.0]);
    }
    // The discrete steady state balances each interface flux against the pressure-gradient force
    // above it: (κz)²(Δu/h)² = u*²(1 − z/H) at every interface where the eddy viscosity wins.
    for j in 1..n / 2 {
        let z = j as f64 * h;
        let du = col.velocity(0)[j] - col.velocity(0)[j - 1];
        let expected = h * u_star * (1.0 - z / height).sqrt() / (kappa * z);
        // Converged to round-off (e-folding time ~70 s, run 1500 s).
        assert_relative_eq!(du, expected, epsilon = 0.0, max_relative = 1e-9);
    }
    let (mut lz, mut u) = (Vec::new(), Vec::new());
    for i in 0..n {
        let z = col.z_centre(i);
        if (0.003..=0.008).contains(&z) {
            lz.push((z - z0).ln());
            u.push(col.velocity(0)[i]);
        }
    }
    (fit::line(&lz, &u).unwrap().slope, u_star)
}

#[test]
fn eddy_viscosity_gives_the_law_of_the_wall_with_slope_u_star_over_kappa() {
    for kappa in [0.41, 1.0] {
        let (slope, u_star) = log_layer_slope(kappa);
        // Steady flux balance: (κz)²(du/dz)² = u*²(1 − z/H), so du/d ln z = (u*/κ)√(1 − z/H):
        // 0.96–0.985 of u*/κ over z = 3–8 mm of H = 100 mm. Expected value at the band's mean
        // height z ≈ 5.5 mm; 1 % covers the band's curvature and the stencil's Δ ln z ≈ h/z (0.5 %).
        // Measured (2026-12-16): −0.20 % (κ_l = 0.41) and −0.21 % (κ_l = 1), a fifth of the 1 %.
        let expected = u_star / kappa * (1.0f64 - 0.0055 / 0.1).sqrt();
        println!(
            "mixing-length constant {kappa}: log slope {slope:.5} m/s, expected {expected:.5}, relative deviation {:.2e}",
            slope / expected - 1.0
        );
        // Relative (max_relative is measured against the larger of the two, a 1 % band either way).
        assert_relative_eq!(slope, expected, epsilon = 0.0, max_relative = 0.01);
    }
}

#[test]
fn momentum_budget_closes_to_round_off() {
    // Under either top: the momentum changes by the pressure gradient, the grains, the wall
    // and, for a free-stream top, the stress through the top face.
    for free_stream_top in [false, true] {
        let n = 40;
        let mut col = SlabColumn::new(
            n,
            1e-3,
            FluidProperties::default(),
            Some(MixingLength {
                kappa: 0.41,
                z0: 0.004,
            }),
            1.0,
        )
        .unwrap();
        if free_stream_top {
            col.hold_top_at_free_stream([0.2, -0.1]);
        }
        for i in 0..n {
            col.concentration_mut()[i] = if i < 8 {
                0.55
            } else {
                0.3 * (-(i as f64 - 8.0) / 3.0).exp()
            };
            col.grain_force_mut(0)[i] = 0.3 * (i as f64 * 0.37).sin();
            col.grain_force_mut(1)[i] = -0.1 * (i as f64 * 0.91).cos();
        }
        let dt = 1e-4;
        for s in 0..500 {
            let a = [2.0 * (s as f64 * 0.01).cos(), 0.3];
            let before = col.momentum();
            col.step(dt, a);
            let after = col.momentum();
            assert_eq!(col.top_stress() == [0.0; 2], !free_stream_top);
            for c in 0..2 {
                let pressure: f64 = (0..n).map(|i| col.slab_mass(i) * a[c]).sum();
                let grains: f64 = (0..n)
                    .map(|i| {
                        [
                            0.3 * (i as f64 * 0.37).sin(),
                            -0.1 * (i as f64 * 0.91).cos(),
                        ][c]
                    })
                    .sum();
                let walls = col.bottom_stress()[c] + col.top_stress()[c];
                let expected = before[c] + dt * (pressure + grains + walls);
                // Round-off of a sum of ~40 terms of momentum ~1e-1 kg/(m s).
                assert_abs_diff_eq!(after[c], expected, epsilon = 1e-12);
            }
        }
    }
}

#[test]
fn free_stream_top_gives_the_linear_couette_profile() {
    // Steady free stream U, no pressure gradient, u = 0 at z = 0 and u = U at z = H:
    // u = U z / H, wall stress −ρνU/H and top stress +ρνU/H. The cell-centred stencil with
    // half-cell faces at both ends is exact for a linear profile.
    let (h, n, u_inf) = (1.0e-3, 40, 0.3);
    let height = h * n as f64;
    let mut col = SlabColumn::new(n, h, WATER, None, 1.0).unwrap();
    col.hold_top_at_free_stream([u_inf, 0.0]);
    // Backward Euler with steps of 20 s: the slowest mode decays over H²/(π²ν) ≈ 160 s.
    for _ in 0..1500 {
        col.step(20.0, [0.0, 0.0]);
    }
    for i in 0..n {
        // Exact up to round-off in the 40-slab solve.
        assert_abs_diff_eq!(
            col.velocity(0)[i],
            u_inf * col.z_centre(i) / height,
            epsilon = 1e-12
        );
    }
    let tau = WATER.density * WATER.kinematic_viscosity * u_inf / height;
    assert_relative_eq!(col.bottom_stress()[0], -tau, max_relative = 1e-9);
    assert_relative_eq!(col.top_stress()[0], tau, max_relative = 1e-9);
}

/// Stokes' second problem in a column of height H: the deficit w = u − u∞ obeys
/// w_t = ν w_zz with w(0) = −u∞ = −U0 cos ωt, so w = Re{W(z) e^{iωt}} with k = (1 + i)/δ and
/// W = −U0 sinh(k(H − z))/sinh(kH) under a free-stream top (w(H) = 0) or
/// W = −U0 cosh(k(H − z))/cosh(kH) under a stress-free top (w_z(H) = 0).
fn finite_stokes(free_stream_top: bool, height: f64, omega: f64, z: f64, t: f64) -> f64 {
    use nalgebra::Complex;
    let delta = (2.0 * WATER.kinematic_viscosity / omega).sqrt();
    let k = Complex::new(1.0, 1.0) / delta;
    let w = if free_stream_top {
        -(k * (height - z)).sinh() / (k * height).sinh()
    } else {
        -(k * (height - z)).cosh() / (k * height).cosh()
    };
    (omega * t).cos() + (w * Complex::new(0.0, omega * t).exp()).re
}

#[test]
fn both_tops_match_their_finite_depth_stokes_solutions() {
    // H = 3 mm ≈ 2.2 δ (T = 6 s), where the two tops differ by tens of per cent of U0, resolved
    // by 24 slabs of 0.125 mm: the discrete Laplacian's error 2(h/δ)²/12 ≈ 1.4e-3 of U0.
    let (h, n, period) = (0.125e-3, 24, 6.0);
    let height = h * n as f64;
    let omega = 2.0 * std::f64::consts::PI / period;
    for free_stream_top in [true, false] {
        let mut col = SlabColumn::new(n, h, WATER, None, 0.5).unwrap();
        if free_stream_top {
            col.hold_top_at_free_stream([1.0, 0.0]);
        }
        for i in 0..n {
            col.velocity_mut(0)[i] =
                finite_stokes(free_stream_top, height, omega, col.z_centre(i), 0.0);
        }
        let steps = 4000;
        let dt = period / steps as f64;
        let (mut own, mut other): (f64, f64) = (0.0, 0.0);
        for s in 0..2 * steps {
            let t_mid = (s as f64 + 0.5) * dt;
            col.step(dt, [-omega * (omega * t_mid).sin(), 0.0]);
            let t = (s + 1) as f64 * dt;
            for i in 0..n {
                let (z, u) = (col.z_centre(i), col.velocity(0)[i]);
                own = own.max((u - finite_stokes(free_stream_top, height, omega, z, t)).abs());
                other = other.max((u - finite_stokes(!free_stream_top, height, omega, z, t)).abs());
            }
        }
        println!("free-stream top {free_stream_top}: max error {own:.2e} (against the other top's solution {other:.2e})");
        assert!(own < 3e-3, "max error {own}");
        assert!(
            other > 30.0 * own,
            "the two tops are not told apart: {other} vs {own}"
        );
    }
}

#[test]
fn large_steps_with_eddy_viscosity_stay_bounded_and_smooth() {
    // A hard case: 0.1 s steps (diffusion number ν_t dt/h² ~ 10⁴) under an oscillating forcing.
    let n = 40;
    let mut col = SlabColumn::new(
        n,
        1e-3,
        WATER,
        Some(MixingLength {
            kappa: 0.41,
            z0: 0.0,
        }),
        1.0,
    )
    .unwrap();
    let omega = 2.0 * std::f64::consts::PI / 6.0;
    for s in 0..600 {
        let t = (s as f64 + 0.5) * 0.1;
        col.step(0.1, [omega * (omega * t).cos(), 0.0]); // u∞ = sin ωt from rest
        for i in 0..n {
            let u = col.velocity(0)[i];
            // Backward Euler is L-stable: |u| stays near the free-stream amplitude (1 m/s); a laminar
            // Stokes layer overshoots by ≈ 7 %, and 1.2 leaves room for the start-up transient.
            assert!(u.is_finite() && u.abs() < 1.2, "step {s} slab {i}: {u}");
        }
    }
}
