//! Fluid coupling of composite particles (seed §5.6.1, eq 3.12; src/coupling/,
//! spec/coupling.md "Composite particles"): union volume per slab, projected area and
//! diameter from the elements, settling, and the coupled momentum budget.
mod coupling_support;
use coupling_support::{
    constant, down, free_flight_config, slab_bounds as bounds, step_with_budget, unsteady, FRESH,
};
use nalgebra::{UnitQuaternion, Vector3};
use proptest::prelude::*;
use std::f64::consts::PI;
use surfdem::constants::{GRAVITY, QUARTZ_DENSITY};
use surfdem::coupling::coupled::{CoupledWorld, DEFAULT_AREA_WEIGHT};
use surfdem::coupling::grain_force::{
    ball_pair_projected_areas, CompositeDragArea, FluidGeometry, ForceTerms,
};
use surfdem::coupling::slab_volume::BallPair;
use surfdem::engine::World;
use surfdem::fluid::column::SlabColumn;
use surfdem::fluid::eddy_viscosity::MixingLength;
use surfdem::forcing::Forcing;
use surfdem::particle::ParticleSet;
use surfdem::shape::composite::Composite;

/// The two balls of composite `c` with its CM at `cm` and orientation `q` (body z = axis).
fn pair(c: &Composite, q: &UnitQuaternion<f64>, cm: &Vector3<f64>) -> BallPair {
    let [z1, z2] = c.sphere_centres_from_cm();
    let axis = q * Vector3::z();
    BallPair::from_centres(&(cm + axis * z1), &(cm + axis * z2), [c.r1, c.r2])
}

/// Slab volumes as (slab, V_i), checking the visiting order.
fn slabs(p: &BallPair, h: f64, n: usize) -> Vec<(usize, f64)> {
    let mut out: Vec<(usize, f64)> = Vec::new();
    p.for_each_slab(h, n, |i, v| {
        assert!(
            out.last().is_none_or(|&(l, _)| l < i),
            "increasing slab order"
        );
        assert!(v > 0.0);
        out.push((i, v));
    });
    out
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 512, failure_persistence: None, ..ProptestConfig::default() })]

    /// Σ_i V_i = V of eq 5.2 for any shape, orientation and height: CM anywhere from
    /// below the bottom (overlap with the plane) to above the top of a 6-slab stack, so
    /// the particle straddles slab boundaries, the bottom and the top. Tolerance 1e-12
    /// relative (the requirement; tests/coupling_composite_volumes.rs checks each slab).
    #[test]
    fn eq_5_2_union_slab_volumes_sum_to_the_composite_volume(
        r1 in 0.2e-3..1.5e-3f64, ratio in 0.05..=1.0f64, gamma2 in 0.0..=PI,
        roll in -PI..PI, pitch in -PI..PI, yaw in -PI..PI,
        z in -1.0e-3..8.0e-3f64, h in 0.3e-3..1.5e-3f64,
    ) {
        let n = 6;
        let c = Composite::new(r1, ratio, gamma2).unwrap();
        let q = UnitQuaternion::from_euler_angles(roll, pitch, yaw);
        let p = pair(&c, &q, &Vector3::new(0.3e-3, -0.2e-3, z));
        let full = c.volume();
        let total: f64 = slabs(&p, h, n).iter().map(|&(_, v)| v).sum();
        prop_assert!((total / full - 1.0).abs() < 1e-12, "Σ V_i = {total:e}, V = {full:e}");
        // The closed form V1 + V2 − lens from the two balls alone (what the engine
        // knows) against eq 5.2's cap sum: round-off.
        prop_assert!((p.volume() / full - 1.0).abs() < 1e-12, "{} vs {full}", p.volume());
    }
}

/// Volume of a ball (radius r, centre height zc) below the plane z = c: the
/// spherical cap π (r + d)² (2r − d)/3, d = c − zc clamped to [−r, r].
fn cap_below(r: f64, zc: f64, c: f64) -> f64 {
    let d = (c - zc).clamp(-r, r);
    PI * (r + d) * (r + d) * (2.0 * r - d) / 3.0
}

#[test]
fn eq_5_2_vertical_axis_slab_volumes_equal_the_cap_differences() {
    // Axis along ±z. The lens ball1 ∩ ball2 is two caps on either side of the radical
    // plane z_r (the body-frame plane z = 0): on the side the axis points to (towards
    // ball 2's centre) ball 1 lies inside ball 2, so the lens is ball 1's part there and
    // ball 2's part on the other side. The union below c is
    // cap1(c) + cap2(c) − lens(c), all from the cap formula: an independent closed form.
    // The closed form's planes are parallel here (its vertical-axis branch), and these
    // caps are written independently of it: the tolerance is round-off, 1e-13 of V.
    let (h, n) = (0.4e-3, 8);
    let mut checked = 0;
    for &(ratio, gamma2) in &[
        (0.6, 1.2),
        (1.0, 3.0),
        (0.3, 2.8),
        (0.9, 0.4),
        (0.5, 0.0),
        (1.0, PI),
        (0.05, 1.6),
    ] {
        let c = Composite::new(0.5e-3, ratio, gamma2).unwrap();
        for (up, q) in [
            (true, UnitQuaternion::identity()),
            (false, UnitQuaternion::from_euler_angles(PI, 0.0, 0.0)),
        ] {
            for &z in &[-0.25e-3, 0.13e-3, 1.0e-3, 1.6e-3, 2.93e-3, 3.2e-3] {
                let cm = Vector3::new(0.0, 0.0, z);
                let p = pair(&c, &q, &cm);
                let ([z1, z2], [r1, r2]) = (p.z, p.r);
                assert!(p.horizontal.abs() < 1e-18, "vertical axis");
                let axis_z = if up { 1.0 } else { -1.0 };
                let zr = z - c.cm_offset() * axis_z;
                let lens_below = |x: f64| {
                    // (the ball whose part lies below z_r, the one whose part lies above)
                    let ((rb, zb), (ra, za)) = if up {
                        ((r2, z2), (r1, z1))
                    } else {
                        ((r1, z1), (r2, z2))
                    };
                    if x <= zr {
                        cap_below(rb, zb, x)
                    } else {
                        cap_below(rb, zb, zr) + cap_below(ra, za, x) - cap_below(ra, za, zr)
                    }
                };
                let union_below =
                    |x: f64| cap_below(r1, z1, x) + cap_below(r2, z2, x) - lens_below(x);
                let got = slabs(&p, h, n);
                let full = c.volume();
                let mut seen = 0.0;
                for i in 0..n {
                    let (a, b) = bounds(i, h, n);
                    let expected = union_below(b) - union_below(a);
                    let v = got.iter().find(|&&(k, _)| k == i).map_or(0.0, |&(_, v)| v);
                    assert!(
                        (v - expected).abs() < 1e-13 * full,
                        "ratio {ratio}, γ2 {gamma2}, up {up}, z {z}, slab {i}: {v:e} vs {expected:e}"
                    );
                    seen += expected;
                }
                assert!((seen / full - 1.0).abs() < 1e-13);
                checked += 1;
            }
        }
    }
    println!(
        "vertical axis: {checked} configurations × {n} slabs equal the cap differences to 1e-13 V"
    );
}

/// Area of the union of two discs (radii a, b, centres s apart), written independently
/// of the library: π a² + π b² − (segment_a + segment_b), segment r² acos(x/r) − x√(r² − x²)
/// with x the signed distance from the centre to the common chord.
fn union_of_discs(s: f64, a: f64, b: f64) -> f64 {
    let (a, b) = (a.max(0.0), b.max(0.0));
    let lens = if s >= a + b {
        0.0
    } else if s <= (a - b).abs() {
        PI * a.min(b).powi(2)
    } else {
        let xa = (s * s + a * a - b * b) / (2.0 * s);
        let xb = s - xa;
        let seg = |r: f64, x: f64| r * r * (x / r).acos() - x * (r * r - x * x).sqrt();
        seg(a, xa) + seg(b, xb)
    };
    PI * (a * a + b * b) - lens
}

#[test]
fn eq_5_2_horizontal_axis_slab_volumes_equal_a_brute_force_midpoint_rule() {
    // Axis horizontal: the discs at height ζ have radii √(r_k² − (ζ − z)²) and keep the
    // centre distance D. Reference: the midpoint rule with 200 000 cells per slab of the
    // independent union_of_discs(ζ). A(ζ) has (ζ − t)^{3/2} kinks and is otherwise
    // smooth, so the midpoint error is ~ (Δζ)² max|A''| ~ 1e-10 of V; tolerance 1e-8 of V.
    // Shapes include near-equal spheres (poles just outside the crossing piece).
    let (h, n) = (0.35e-3, 7);
    let q = UnitQuaternion::from_euler_angles(0.5 * PI, 0.0, 0.3);
    let mut worst: f64 = 0.0;
    for &(ratio, gamma2, z) in &[
        (0.6, 1.2, 1.2e-3),
        (1.0, 2.0, 0.9e-3),
        (0.98, 1.58, 1.05e-3),
        (0.3, 2.6, 0.2e-3),
        (0.8, 0.7, 2.3e-3),
    ] {
        let c = Composite::new(0.5e-3, ratio, gamma2).unwrap();
        let p = pair(&c, &q, &Vector3::new(0.1e-3, 0.2e-3, z));
        assert!((p.z[0] - p.z[1]).abs() < 1e-18, "horizontal axis");
        let got = slabs(&p, h, n);
        let full = c.volume();
        let (lo, hi) = (
            (p.z[0] - p.r[0]).min(p.z[1] - p.r[1]),
            (p.z[0] + p.r[0]).max(p.z[1] + p.r[1]),
        );
        for i in 0..n {
            let (a, b) = bounds(i, h, n);
            let (a, b) = (a.max(lo), b.min(hi));
            let reference = if b > a {
                let cells = 200_000;
                let dz = (b - a) / cells as f64;
                (0..cells)
                    .map(|k| {
                        let zeta = a + (k as f64 + 0.5) * dz;
                        let rho =
                            |k: usize| (p.r[k].powi(2) - (zeta - p.z[k]).powi(2)).max(0.0).sqrt();
                        union_of_discs(p.horizontal, rho(0), rho(1)) * dz
                    })
                    .sum()
            } else {
                0.0
            };
            let v = got.iter().find(|&&(k, _)| k == i).map_or(0.0, |&(_, v)| v);
            let err = (v - reference).abs() / full;
            worst = worst.max(err);
            assert!(
                err < 1e-8,
                "ratio {ratio}, γ2 {gamma2}, slab {i}: {v:e} vs {reference:e}"
            );
        }
    }
    println!("horizontal axis: worst |V_i − midpoint| / V = {worst:e}");
}

#[test]
fn eq_5_2_and_section_5_6_1_shape_from_the_elements_matches_shape_composite() {
    // What the engine knows of a composite is two radii and the distance between the
    // centres; V, A_min, A_max from those equal shape::Composite's eq 5.2 volume and
    // its projected areas (independent formulas: caps, circular segments) to round-off.
    for &(ratio, gamma2) in &[
        (0.6, 1.2),
        (1.0, PI),
        (0.3, 2.8),
        (0.9, 0.4),
        (0.5, 0.0),
        (0.05, 1.6),
        (1.0, 0.7),
    ] {
        let c = Composite::new(0.7e-3, ratio, gamma2).unwrap();
        let [z1, z2] = c.sphere_centres_from_cm();
        let d = (z2 - z1).abs();
        let [min, max] = ball_pair_projected_areas(d, c.r1, c.r2);
        let close = |a: f64, b: f64| (a / b - 1.0).abs() < 1e-12;
        assert!(
            close(min, c.projected_area_min()),
            "{ratio} {gamma2}: {min} vs {}",
            c.projected_area_min()
        );
        assert!(
            close(max, c.projected_area_max()),
            "{ratio} {gamma2}: {max} vs {}",
            c.projected_area_max()
        );
        for w in [0.0, 0.5, 1.0] {
            let s = FluidGeometry::ball_pair(c.r1, c.r2, d, CompositeDragArea::Blend, w);
            assert!(
                close(s.volume, c.volume()),
                "{ratio} {gamma2}: V {} vs {}",
                s.volume,
                c.volume()
            );
            assert!(close(s.area, min + w * (max - min)));
            // Equal-volume diameter (6V/π)^{1/3}.
            assert!(close(PI * s.diameter.powi(3) / 6.0, c.volume()));
        }
    }
    // Through CoupledWorld: the shape of a composite added by add_composite_shape, and
    // the area weight's range.
    let c = Composite::new(0.5e-3, 0.6, 1.9).unwrap();
    let world = single_composite_world(&c, UnitQuaternion::from_euler_angles(0.4, 1.1, -0.3), 0.01);
    let coupled = CoupledWorld::new(world, column(20, 1e-3), ForceTerms::ALL, still())
        .unwrap()
        .with_drag_area(CompositeDragArea::Blend);
    let s = coupled.fluid_geometry(0);
    let expected = c.projected_area_min()
        + DEFAULT_AREA_WEIGHT * (c.projected_area_max() - c.projected_area_min());
    assert!((s.volume / c.volume() - 1.0).abs() < 1e-12 && (s.area / expected - 1.0).abs() < 1e-12);
    let coupled = coupled.with_area_weight(1.0).unwrap();
    assert!((coupled.fluid_geometry(0).area / c.projected_area_max() - 1.0).abs() < 1e-12);
    assert_eq!(
        coupled.with_area_weight(1.5).err().map(|e| e.to_string()),
        Some("coupling.area_weight = 1.5 is out of range: allowed [0, 1]".to_string())
    );
}

fn column(n: usize, h: f64) -> SlabColumn {
    SlabColumn::new(n, h, FRESH, None, 1.0).unwrap()
}

fn still() -> Forcing {
    constant([0.0; 2])
}

fn single_composite_world(c: &Composite, q: UnitQuaternion<f64>, z: f64) -> World {
    let mut p = ParticleSet::new();
    p.add_composite_shape(
        c,
        QUARTZ_DENSITY,
        Vector3::new(0.005, 0.005, z),
        Vector3::zeros(),
        Vector3::zeros(),
        q,
    )
    .unwrap();
    World::new(free_flight_config(1e-4, down(), 0.01, true), p).unwrap()
}

#[test]
fn concentration_counts_the_lens_once() {
    // A composite straddling three slabs: Σ N_i Lx Ly h = V (eq 5.2), not V1 + V2.
    let c = Composite::new(0.6e-3, 0.8, 1.4).unwrap();
    let world =
        single_composite_world(&c, UnitQuaternion::from_euler_angles(0.7, 0.2, 0.0), 1.0e-3);
    let coupled = CoupledWorld::new(world, column(3, 0.7e-3), ForceTerms::ALL, still()).unwrap();
    let total: f64 =
        coupled.column().concentration().iter().sum::<f64>() * coupled.bed_area() * 0.7e-3;
    let balls = 4.0 / 3.0 * PI * (c.r1.powi(3) + c.r2.powi(3));
    println!(
        "Σ N_i Lx Ly h = {total:e}, V = {:e}, V1 + V2 = {balls:e}",
        c.volume()
    );
    assert!(
        coupled.column().concentration().iter().all(|&n| n > 0.0),
        "three slabs occupied"
    );
    // Round-off of the closed form and the scaling: 1e-12 (the lens is 5 % of V here).
    assert!((total / c.volume() - 1.0).abs() < 1e-12);
}

/// Terminal speed w of eq 3.12–3.13 in still water: (ρs − ρ) V g = ½ ρ C_d A w²,
/// C_d = 24/Re + 4/√Re + 0.4, Re = w D/ν; the balance is increasing in w, so bisection.
fn terminal_speed(s: &FluidGeometry) -> f64 {
    let (rho, nu) = (FRESH.density, FRESH.kinematic_viscosity);
    let excess = |w: f64| {
        let re = w * s.diameter / nu;
        let cd = 24.0 / re + 4.0 / re.sqrt() + 0.4;
        0.5 * rho * cd * s.area * w * w - (QUARTZ_DENSITY - rho) * s.volume * GRAVITY
    };
    let (mut lo, mut hi) = (1e-9, 10.0);
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if excess(mid) > 0.0 {
            hi = mid;
        } else {
            lo = mid;
        }
    }
    0.5 * (lo + hi)
}

#[test]
fn eq_3_13_composite_settles_at_the_drag_balance_of_its_area_and_equal_volume_diameter() {
    // One tilted composite released from rest in still water: with the fluid at rest
    // and no vertical fluid momentum, the coupled step integrates exactly
    // (ρs + c_m ρ) V dw/dt = (ρs − ρ) V g − drag, whose fixed point is the balance
    // above (the explicit drag vanishes at it). 0.5 s is ≥ 25 relaxation times
    // (k ≈ 2 g'/w ≈ 60 s⁻¹), so the remaining transient is < 1e-10: tolerance 1e-8.
    // No fluid torque (seed §3.2.3): the composite neither spins nor drifts sideways.
    let c = Composite::new(0.5e-3, 0.7, 1.9).unwrap();
    let q = UnitQuaternion::from_euler_angles(0.5, 0.9, 0.0);
    let mut speeds = Vec::new();
    for w in [0.0, DEFAULT_AREA_WEIGHT, 1.0] {
        let world = single_composite_world(&c, q, 0.27);
        let mut coupled = CoupledWorld::new(world, column(300, 1e-3), ForceTerms::ALL, still())
            .unwrap()
            .with_drag_area(CompositeDragArea::Blend)
            .with_area_weight(w)
            .unwrap();
        coupled.run(5000);
        let v = coupled.world().velocity(0);
        let shape = coupled.fluid_geometry(0);
        let expected = terminal_speed(&shape);
        let re = expected * shape.diameter / FRESH.kinematic_viscosity;
        println!(
            "w = {w}: A = {:.4e} m², D = {:.4e} m: settling {:.6} m/s, balance {expected:.6} m/s (Re {re:.1}), relative difference {:.1e}",
            shape.area, shape.diameter, -v.z, -v.z / expected - 1.0
        );
        assert!(
            (-v.z / expected - 1.0).abs() < 1e-8,
            "w = {w}: {} vs {expected}",
            -v.z
        );
        assert!(v.x == 0.0 && v.y == 0.0, "no sideways drift: {v:?}");
        assert_eq!(
            coupled.world().omega(0),
            Vector3::zeros(),
            "no fluid torque"
        );
        assert_eq!(coupled.world().orientation(0), q);
        assert!(coupled.world().position(0).z > 0.1, "stayed in the column");
        speeds.push(-v.z);
    }
    // The area weight matters: a larger area settles slower.
    assert!(speeds[0] > speeds[1] && speeds[1] > speeds[2], "{speeds:?}");
}

#[test]
fn eq_3_12_momentum_budget_closes_with_composites_suspended() {
    // As tests/coupling_engine.rs for spheres: four composites (tumbling, so their slab
    // weights change with orientation) and four spheres suspended 3–8 cm up a 10 cm
    // column, gravity + buoyancy, eddy viscosity, oscillating 2-D a∞, sheared fluid.
    // Per step, horizontally, ΔP = dt [ρ a∞ (Σ V_k + Lx Ly Σ (1 − N_i) h) + Lx Ly τ_b].
    let (n, h, lx, dt) = (100, 1e-3, 0.01, 1e-4);
    let shapes = [
        Composite::new(0.5e-3, 0.6, 1.9).unwrap(),
        Composite::new(0.45e-3, 1.0, 2.4).unwrap(),
        Composite::new(0.6e-3, 0.3, 1.0).unwrap(),
        Composite::new(0.5e-3, 0.9, 1.5).unwrap(),
    ];
    let mut p = ParticleSet::new();
    for k in 0..8 {
        let s = k as f64;
        let centre = Vector3::new(0.001 + 0.0011 * s, 0.009 - 0.001 * s, 0.03 + 0.007 * s);
        let velocity = Vector3::new(0.05 * (s * 1.3).sin(), -0.03 * s.cos(), -0.02 * s);
        if k % 2 == 0 {
            let q = UnitQuaternion::from_euler_angles(0.3 * s, 1.0 - 0.2 * s, 0.1);
            let omega = Vector3::new(40.0 * s.cos(), 25.0, -30.0 + 5.0 * s);
            p.add_composite_shape(&shapes[k / 2], QUARTZ_DENSITY, centre, velocity, omega, q)
                .unwrap();
        } else {
            p.add_sphere(centre, velocity, Vector3::zeros(), 0.55e-3, QUARTZ_DENSITY)
                .unwrap();
        }
    }
    let world = World::new(free_flight_config(dt, down(), lx, true), p).unwrap();
    let forcing = unsteady();
    let a_inf = |t: f64| forcing.acceleration(t);
    let mixing = Some(MixingLength {
        kappa: 0.41,
        z0: 0.0,
    });
    let column = SlabColumn::new(n, h, FRESH, mixing, 1.0).unwrap();
    let mut c = CoupledWorld::new(world, column, ForceTerms::ALL, forcing.clone()).unwrap();
    for i in 0..n {
        c.column_mut().velocity_mut(0)[i] = 0.2 * (i as f64 / 30.0).tanh();
        c.column_mut().velocity_mut(1)[i] = -0.05 * (i as f64 / 10.0).tanh();
    }
    let area = c.bed_area();
    let grain_volume: f64 = (0..8).map(|b| c.fluid_geometry(b).volume).sum();
    let q0 = c.world().orientation(0);
    let mut worst: f64 = 0.0;
    for s in 0..300 {
        let (fluid_volume, err) = step_with_budget(&mut c, a_inf, grain_volume, FRESH.density, s);
        worst = worst.max(err);
        // Every grain's volume lies in the slabs and N_i counts each lens once, so the
        // grains' eq 5.2 volumes plus the fluid's fill the column: Lx Ly n h. Round-off
        // of 100 slab terms: 1e-12 relative. Counting the lens twice in N_i would leave
        // Σ lens ≈ 2e-10 m³, 2e-5 of the column.
        let column_volume = area * n as f64 * h;
        assert!(
            ((grain_volume + fluid_volume) / column_volume - 1.0).abs() < 1e-12,
            "step {s}"
        );
    }
    let turned = c.world().orientation(0).angle_to(&q0);
    println!("worst momentum-budget error / momentum scale: {worst:e}; composite 0 turned {turned:.2} rad");
    assert!(
        turned > 0.5,
        "the composites tumble, so their slab weights change"
    );
}
