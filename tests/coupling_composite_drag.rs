//! A composite's drag area (seed §5.6.1; src/coupling/grain_force.rs, spec/coupling.md
//! "Composite drag area"): the constant choices, the orientation mean, the silhouette
//! along the relative velocity and the centroid of two discs, each against a hand
//! computation or an independent one, and the choice through the coupled step.
mod coupling_support;
use coupling_support::{constant, free_flight_config, FRESH};
use nalgebra::{UnitQuaternion, Vector3};
use rand::{RngExt, SeedableRng};
use rand_pcg::Pcg64;
use std::f64::consts::PI;
use surfdem::constants::QUARTZ_DENSITY;
use surfdem::coupling::closures::Closures;
use surfdem::coupling::coupled::CoupledWorld;
use surfdem::coupling::grain_force::{
    ball_pair_mean_projected_area, ball_pair_projected_areas, disc_union_centroid, drag_force,
    per_slab_drag, CompositeDragArea, FluidGeometry, ForceTerms, Silhouette,
};
use surfdem::engine::World;
use surfdem::fluid::column::SlabColumn;
use surfdem::particle::ParticleSet;
use surfdem::shape::composite::Composite;

/// Relative difference.
fn rel(a: f64, b: f64) -> f64 {
    (a / b - 1.0).abs()
}

/// The lens of two discs (radii a, b, centres s apart) in the textbook acos form, written
/// independently of `disc_overlap_area`'s atan2 form.
fn lens(s: f64, a: f64, b: f64) -> f64 {
    if s >= a + b {
        return 0.0;
    }
    if s <= (a - b).abs() {
        return PI * a.min(b).powi(2);
    }
    let k = ((-s + a + b) * (s + a - b) * (s - a + b) * (s + a + b)).sqrt();
    a * a * ((s * s + a * a - b * b) / (2.0 * s * a)).acos()
        + b * b * ((s * s + b * b - a * a) / (2.0 * s * b)).acos()
        - 0.5 * k
}

fn union(s: f64, a: f64, b: f64) -> f64 {
    PI * (a * a + b * b) - lens(s, a, b)
}

/// The composite of two equal balls of radius r whose centres are r apart: ratio 1 and
/// γ2 = 2π/3 (then γ1 = π/3 and d = R1 cos γ1 − R2 cos γ2 = r).
fn equal_balls_r_apart(r: f64) -> Composite {
    Composite::new(r, 1.0, 2.0 * PI / 3.0).unwrap()
}

/// Distance between a composite's ball centres.
fn centre_distance(c: &Composite) -> f64 {
    let [z1, z2] = c.sphere_centres_from_cm();
    (z2 - z1).abs()
}

#[test]
fn section_5_6_1_constant_areas_of_two_equal_balls_r_apart() {
    // By hand, two balls of radius r, centres r apart: along the axis the silhouette is
    // one disc, A_min = π r²; across it two discs r apart, whose lens is
    // 2r² acos(1/2) − (r/2)√(4r² − r²) = (2π/3 − √3/2) r², so A_max = (4π/3 + √3/2) r².
    let r = 0.5e-3;
    let c = equal_balls_r_apart(r);
    let d = centre_distance(&c);
    assert!(rel(d, r) < 1e-15, "d = {d}");
    let min = PI * r * r;
    let max = (4.0 * PI / 3.0 + 0.75f64.sqrt()) * r * r;
    let [a_min, a_max] = ball_pair_projected_areas(d, r, r);
    // Round-off of a few operations on r² (and of d from the shape): 1e-14.
    assert!(
        rel(a_min, min) < 1e-14 && rel(a_max, max) < 1e-14,
        "{a_min} {a_max}"
    );
    let area = |choice: CompositeDragArea, w: f64| choice.constant_area(d, r, r, w);
    assert!(rel(area(CompositeDragArea::Min, 0.3), min) < 1e-14);
    assert!(rel(area(CompositeDragArea::Max, 0.3), max) < 1e-14);
    for w in [0.0, 0.25, 0.5, 1.0] {
        let blend = area(CompositeDragArea::Blend, w);
        assert!(rel(blend, min + w * (max - min)) < 1e-14, "w = {w}");
    }
    // The mean and the projected choice's constant: the orientation average (below).
    let mean = ball_pair_mean_projected_area(d, r, r);
    assert_eq!(area(CompositeDragArea::Mean, 0.3), mean);
    assert_eq!(area(CompositeDragArea::Projected, 0.3), mean);
    assert!(min < mean && mean < max);
    // The default is the projected silhouette (issue 36's decision, spec/coupling.md); the
    // blend at w = 0.5 is the area before it, bit for bit.
    assert_eq!(CompositeDragArea::default(), CompositeDragArea::Projected);
    let before = FluidGeometry::ball_pair(r, r, d, CompositeDragArea::Blend, 0.5);
    assert_eq!(
        before.area.to_bits(),
        (a_min + 0.5 * (a_max - a_min)).to_bits()
    );
}

#[test]
fn mean_projected_area_against_a_closed_form_and_mpmath() {
    // Tangent equal balls (d = 2r), by hand: at angle θ to the axis the discs are
    // s = 2r sin θ apart and their lens is 2r²[(π/2 − θ) − sin θ cos θ]; with
    // ⟨·⟩ = ∫₀^{π/2} · sin θ dθ, ⟨(π/2 − θ) sin θ⟩ = π/2 − 1 and ⟨sin θ cos θ⟩ = 1/3, so
    // ⟨lens⟩ = (π − 8/3) r² and ⟨A⟩ = 2πr² − ⟨lens⟩ = (π + 8/3) r².
    let r = 0.7e-3;
    let tangent = ball_pair_mean_projected_area(2.0 * r, r, r);
    // 160 quadrature terms of O(r²) each: round-off ≲ 1e-14; tolerance 1e-13.
    assert!(
        rel(tangent, (PI + 8.0 / 3.0) * r * r) < 1e-13,
        "{tangent:e} vs {:e}",
        (PI + 8.0 / 3.0) * r * r
    );
    // Nested balls: the silhouette is always the larger disc.
    for (d, r1, r2) in [(0.0, 1.0, 0.5), (0.3, 1.0, 0.5), (0.5, 0.5, 1.0)] {
        assert_eq!(
            ball_pair_mean_projected_area(d, r1, r2),
            PI * r1.max(r2).powi(2)
        );
    }
    // References by mpmath (30 digits, rounded to f64; tanh-sinh split at the kink
    // sin θ0 = |r1 − r2|/d):
    //   mean(d, a, b) = quad(lambda t: (pi*(a*a + b*b) - lens(d*sin(t), a, b))*sin(t),
    //                        [0, asin(abs(a - b)/d), pi/2])
    // with lens in the acos form above. Both orders of the radii, a kink inside (0, π/2)
    // and none (equal radii), and the seed's S = 0.8 shape (R2:R1 = 0.5, γ2 = 5π/8).
    let seed = Composite::new(1.0, 0.5, 5.0 * PI / 8.0).unwrap();
    let cases = [
        (1.0, 1.0, 1.0, 4.661_632_641_762_692),
        (0.8, 1.0, 0.5, 3.260_995_672_301_186_6),
        (1.4, 1.0, 0.5, 3.661_210_275_289_818),
        (0.3, 1.0, 0.9, 3.339_454_027_226_316_2),
        (0.3, 0.9, 1.0, 3.339_454_027_226_316_2),
        (centre_distance(&seed), 1.0, 0.5, 3.451_494_628_223_976_7),
    ];
    for (d, r1, r2, reference) in cases {
        let mean = ball_pair_mean_projected_area(d, r1, r2);
        println!("d {d}, r {r1} {r2}: {mean:.16} vs mpmath {reference:.16}");
        // Quadrature converged to round-off (the substitution leaves a smooth integrand;
        // measured ≤ 5e-16): 1e-13. The same 32-panel rule in μ without the substitution
        // misses these references by 5e-9 to 2e-6.
        assert!(rel(mean, reference) < 1e-13, "d {d}, r {r1} {r2}: {mean}");
        let [min, max] = ball_pair_projected_areas(d, r1, r2);
        assert!(min < mean && mean < max);
    }
}

#[test]
fn silhouette_along_across_and_at_30_degrees_to_the_axis() {
    // Equal balls r apart, axis (c2 − c1) along x. Along the axis: one disc, π r²; across
    // it: A_max = (4π/3 + √3/2) r²; at 30° to the axis the discs are r sin 30° = r/2
    // apart, lens (2 acos(1/4) − √15/8) r² by hand, so A = 2πr² − that.
    let r = 0.5e-3;
    let s = Silhouette {
        axis: Vector3::new(r, 0.0, 0.0),
        radii: [r, r],
    };
    let at_30 = 2.0 * PI * r * r - (2.0 * 0.25f64.acos() - 15f64.sqrt() / 8.0) * r * r;
    let (c, sn) = (30f64.to_radians().cos(), 30f64.to_radians().sin());
    let cases = [
        (Vector3::new(0.2, 0.0, 0.0), PI * r * r),
        (Vector3::new(-3.0, 0.0, 0.0), PI * r * r),
        (
            Vector3::new(0.0, 0.1, 0.0),
            (4.0 * PI / 3.0 + 0.75f64.sqrt()) * r * r,
        ),
        (
            Vector3::new(0.0, 0.6, -0.8),
            (4.0 * PI / 3.0 + 0.75f64.sqrt()) * r * r,
        ),
        (Vector3::new(c, sn, 0.0) * 0.37, at_30),
        (Vector3::new(-c, 0.0, sn) * 1e-6, at_30),
    ];
    for (w, expected) in cases {
        let a = s.area_along(&w).unwrap();
        // A cross product, a norm and the lens: 1e-14 (the lens at s = 0 is exact).
        assert!(rel(a, expected) < 1e-14, "w {w:?}: {a:e} vs {expected:e}");
    }
    assert_eq!(
        s.area_along(&Vector3::zeros()),
        None,
        "no direction at w = 0"
    );
    // A geometry facing w = 0 keeps its constant area.
    let g = FluidGeometry::ball_pair(r, r, r, CompositeDragArea::Projected, 0.5);
    assert_eq!(g.facing(&s, &Vector3::zeros()), g);
    let along = g.facing(&s, &Vector3::new(0.2, 0.0, 0.0));
    assert!(rel(along.area, PI * r * r) < 1e-15 && along.volume == g.volume);
}

#[test]
fn silhouette_averaged_over_random_directions_is_the_mean() {
    // The mean is the silhouette's average over directions uniform on the sphere: a
    // Monte Carlo of 200 000 directions (z uniform in [−1, 1], azimuth uniform) agrees
    // within 4 standard errors. The blend at w = 0.5 lies ~100 errors away, so the check
    // tells the two apart.
    let c = Composite::new(0.55e-3, 0.5, 5.0 * PI / 8.0).unwrap();
    let d = centre_distance(&c);
    let s = Silhouette {
        axis: Vector3::new(0.3, -0.5, 0.8).normalize() * d,
        radii: [c.r1, c.r2],
    };
    let mut rng = Pcg64::seed_from_u64(36);
    let n = 200_000;
    let (mut sum, mut sum2) = (0.0, 0.0);
    for _ in 0..n {
        let z: f64 = 2.0 * rng.random::<f64>() - 1.0;
        let phi = 2.0 * PI * rng.random::<f64>();
        let rho = (1.0 - z * z).sqrt();
        let a = s
            .area_along(&Vector3::new(rho * phi.cos(), rho * phi.sin(), z))
            .unwrap();
        sum += a;
        sum2 += a * a;
    }
    let mc = sum / n as f64;
    let se = ((sum2 / n as f64 - mc * mc) / n as f64).sqrt();
    let mean = ball_pair_mean_projected_area(d, c.r1, c.r2);
    let blend = CompositeDragArea::Blend.constant_area(d, c.r1, c.r2, 0.5);
    println!(
        "Monte Carlo {mc:e} ± {se:e}, mean {mean:e} ({:.1} errors), blend {blend:e} ({:.1} errors)",
        (mc - mean) / se,
        (mc - blend) / se
    );
    assert!((mc - mean).abs() < 4.0 * se);
    assert!((mc - blend).abs() > 20.0 * se);
}

/// The centroid of the union of two discs by inclusion–exclusion: (A2 s − A_L x_L) / A
/// with disc 1 at 0 and disc 2 at s on a line, the lens made of the two circular
/// segments beyond the common chord, each of area r²(α − sin α cos α) with its centroid
/// 4 r sin³α / (3 (2α − sin 2α)) from its disc's centre (the textbook segment centroid).
fn centroid_by_inclusion_exclusion(s: f64, r1: f64, r2: f64) -> f64 {
    let d1 = (s * s + r1 * r1 - r2 * r2) / (2.0 * s);
    let (a1, a2) = ((d1 / r1).acos(), ((s - d1) / r2).acos());
    let segment = |r: f64, a: f64| r * r * (a - a.sin() * a.cos());
    let arm = |r: f64, a: f64| 4.0 * r * a.sin().powi(3) / (3.0 * (2.0 * a - (2.0 * a).sin()));
    let (seg1, seg2) = (segment(r1, a1), segment(r2, a2));
    // Disc 1's segment lies towards disc 2, disc 2's towards disc 1.
    let lens_moment = seg1 * arm(r1, a1) + seg2 * (s - arm(r2, a2));
    (PI * r2 * r2 * s - lens_moment) / union(s, r1, r2)
}

#[test]
fn centroid_of_two_discs_by_symmetry_and_by_the_area_weighted_formula() {
    // Equal discs: the midpoint, by symmetry, overlapping or not.
    for s in [0.1, 0.5, 1.0, 1.9, 2.5] {
        let x = disc_union_centroid(s, 1.0, 1.0);
        assert!(rel(x, 0.5 * s) < 1e-14, "s {s}: {x}");
    }
    // Nested: the larger disc's centre.
    assert_eq!(disc_union_centroid(0.3, 1.0, 0.5), 0.0);
    assert_eq!(disc_union_centroid(0.3, 0.5, 1.0), 0.3);
    // Apart: the area-weighted mean of the centres.
    let apart = disc_union_centroid(2.0, 1.0, 0.5);
    assert!(rel(apart, 2.0 * 0.25 / 1.25) < 1e-14, "{apart}");
    // Overlapping unequal discs, the chord between the centres, beyond the smaller one's
    // centre, and disc 2 the larger: against inclusion–exclusion with the textbook lens.
    for (s, r1, r2) in [
        (0.8, 1.0, 0.5),
        (1.2, 1.0, 0.5),
        (0.4, 1.0, 0.7),
        (0.9, 0.6, 1.0),
    ] {
        let x = disc_union_centroid(s, r1, r2);
        let expected = centroid_by_inclusion_exclusion(s, r1, r2);
        println!("s {s}, r {r1} {r2}: centroid {x:.15} vs {expected:.15}");
        // Two different closed forms, each a few ulps: 1e-13 of s.
        assert!((x - expected).abs() < 1e-13 * s, "s {s}, r {r1} {r2}");
    }
}

/// One composite at rest (or moving) in a uniform stream, drag only, no gravity, no
/// rotation: its velocity after one velocity-Verlet step is F dt / m, F the drag at the
/// start of the step.
fn one_step_drag(
    c: &Composite,
    axis: Vector3<f64>,
    v0: Vector3<f64>,
    area: CompositeDragArea,
) -> Vector3<f64> {
    let [force, _] = one_step(c, axis, v0, area, [false, false]);
    force
}

/// One composite of `c`, its axis along `axis`, velocity `v0`, in a 0.3 m/s stream along x,
/// drag only (area `area`), no gravity, one velocity-Verlet step, with `[rotation, torque]`
/// (the drag torque option): (F, τ) read back as (Δv m/dt, ΔL/dt).
fn one_step(
    c: &Composite,
    axis: Vector3<f64>,
    v0: Vector3<f64>,
    area: CompositeDragArea,
    [rotation, torque]: [bool; 2],
) -> [Vector3<f64>; 2] {
    let q = UnitQuaternion::rotation_between(&Vector3::z(), &axis)
        .unwrap_or_else(UnitQuaternion::identity);
    let mut p = ParticleSet::new();
    let at = Vector3::new(0.005, 0.005, 0.01);
    p.add_composite_shape(c, QUARTZ_DENSITY, at, v0, Vector3::zeros(), q)
        .unwrap();
    let dt = 1e-5;
    let world = World::new(free_flight_config(dt, None, 0.01, rotation), p).unwrap();
    let mass = world.bodies().mass[0];
    let column = SlabColumn::new(20, 1e-3, FRESH, None, 1.0).unwrap();
    let drag_only = ForceTerms {
        drag: true,
        ..ForceTerms::NONE
    };
    let mut coupled = CoupledWorld::new(world, column, drag_only, constant([0.0; 2]))
        .unwrap()
        .with_drag_area(area)
        .with_drag_torque(torque);
    coupled.column_mut().velocity_mut(0).fill(0.3);
    coupled.step();
    let w = coupled.world();
    [
        (w.velocity(0) - v0) * (mass / dt),
        w.bodies().angular_momentum[0] / dt,
    ]
}

#[test]
fn the_coupled_step_takes_the_chosen_area_and_the_silhouette_of_the_current_orientation() {
    // Equal balls r apart in a 0.3 m/s stream along x. Expected drags: eq 3.13 with the
    // hand areas above (π r² along the axis, (4π/3 + √3/2) r² across it), D the
    // equal-volume diameter. The force read back from one step carries the round-off of
    // (v − v0) m / dt: 1e-9 relative (v ≈ 1e-5 v0 here for the moving case).
    let r = 0.5e-3;
    let c = equal_balls_r_apart(r);
    let d = centre_distance(&c);
    let (min, max) = (PI * r * r, (4.0 * PI / 3.0 + 0.75f64.sqrt()) * r * r);
    let geometry = |area: f64| FluidGeometry {
        area,
        ..FluidGeometry::ball_pair(r, r, d, CompositeDragArea::Min, 0.5)
    };
    let drag = |area: f64, w: Vector3<f64>| drag_force(&FRESH, &geometry(area), &w);
    let stream = Vector3::new(0.3, 0.0, 0.0);
    let cases = [
        (
            Vector3::x(),
            Vector3::zeros(),
            CompositeDragArea::Projected,
            drag(min, stream),
        ),
        (
            Vector3::z(),
            Vector3::zeros(),
            CompositeDragArea::Projected,
            drag(max, stream),
        ),
        (
            Vector3::y(),
            Vector3::zeros(),
            CompositeDragArea::Projected,
            drag(max, stream),
        ),
        // A grain moving with the stream and sinking: w = (0, 0, 0.2), along a z axis.
        (
            Vector3::z(),
            Vector3::new(0.3, 0.0, -0.2),
            CompositeDragArea::Projected,
            drag(min, Vector3::new(0.0, 0.0, 0.2)),
        ),
        // The constant choices whatever the orientation.
        (
            Vector3::x(),
            Vector3::zeros(),
            CompositeDragArea::Max,
            drag(max, stream),
        ),
        (
            Vector3::z(),
            Vector3::zeros(),
            CompositeDragArea::Min,
            drag(min, stream),
        ),
        (
            Vector3::x(),
            Vector3::zeros(),
            CompositeDragArea::Blend,
            drag(0.5 * (min + max), stream),
        ),
        (
            Vector3::new(1.0, 1.0, 1.0),
            Vector3::zeros(),
            CompositeDragArea::Mean,
            drag(ball_pair_mean_projected_area(d, r, r), stream),
        ),
    ];
    for (axis, v0, area, expected) in cases {
        let f = one_step_drag(&c, axis, v0, area);
        println!("axis {axis:?}, v0 {v0:?}, {area:?}: F {f:?}, expected {expected:?}");
        assert!(
            (f - expected).norm() < 1e-9 * expected.norm(),
            "axis {axis:?}, {area:?}: {f:?} vs {expected:?}"
        );
    }
}

#[test]
fn per_slab_drag_takes_each_slabs_own_silhouette() {
    // A composite at rest, axis along x, in two slabs of volumes 1 : 3 moving along x
    // (its silhouette π r², along the axis) and along y (across it, A_max): the drag per
    // slab is ¼ drag(A_min, u1) + ¾ drag(A_max, u2), each slab's flow seeing its own area.
    let r = 0.5e-3;
    let d = r;
    let (min, max) = (PI * r * r, (4.0 * PI / 3.0 + 0.75f64.sqrt()) * r * r);
    let base = FluidGeometry::ball_pair(r, r, d, CompositeDragArea::Projected, 0.5);
    let with = |area: f64| FluidGeometry { area, ..base };
    let silhouette = Silhouette {
        axis: Vector3::new(d, 0.0, 0.0),
        radii: [r, r],
    };
    let per_slab = Closures {
        drag_per_slab: true,
        ..Closures::SEED
    };
    let (ux, uy) = ([0.0, 0.2, 0.0], [0.0, 0.0, 0.5]);
    let weights = [(1, 1.0e-10), (2, 3.0e-10)];
    let rest = Vector3::zeros();
    let drag = |outline: Option<&Silhouette>| {
        let u = [&ux[..], &uy[..]];
        per_slab_drag(&FRESH, &base, &per_slab, 0.0, &weights, u, &rest, outline)
    };
    let got = drag(Some(&silhouette));
    let expected = drag_force(&FRESH, &with(min), &Vector3::new(0.2, 0.0, 0.0)) * 0.25
        + drag_force(&FRESH, &with(max), &Vector3::new(0.0, 0.5, 0.0)) * 0.75;
    // A weighted sum of two drags and a division: 1e-14.
    assert!(
        (got - expected).norm() < 1e-14 * expected.norm(),
        "{got:?} vs {expected:?}"
    );
    // Without the silhouette both slabs take the constant (mean) area: a different drag.
    let constant_area = drag(None);
    assert!((constant_area - expected).norm() > 1e-3 * expected.norm());
}

/// The seed's natural-sand composite (§5.5.1: R2:R1 = 0.5, γ2 = 5π/8) of R1 = 0.5 mm.
fn natural_sand() -> Composite {
    Composite::new(0.5e-3, 0.5, 5.0 * PI / 8.0).unwrap()
}

/// The centroid of the silhouette of balls at `c1`, `c2` (radii r1, r2) seen along `f`, by
/// a midpoint rule over a grid in the plane normal to `f`, written without
/// `disc_union_centroid`: the first moment of the union of the two projected discs over
/// its area, in 3-D (the plane through the origin).
fn silhouette_centroid_by_grid(
    c1: Vector3<f64>,
    c2: Vector3<f64>,
    r: [f64; 2],
    f: Vector3<f64>,
    cells: usize,
) -> Vector3<f64> {
    let n = f.normalize();
    let e1 = n.cross(&Vector3::new(0.3, 0.7, 0.2)).normalize();
    let e2 = n.cross(&e1);
    let project = |c: Vector3<f64>| [c.dot(&e1), c.dot(&e2)];
    let (p1, p2) = (project(c1), project(c2));
    let half = (c1.norm() + c2.norm() + r[0] + r[1]) * 1.01;
    let h = 2.0 * half / cells as f64;
    let (mut area, mut moment) = (0.0, [0.0; 2]);
    for i in 0..cells {
        let x = -half + (i as f64 + 0.5) * h;
        for j in 0..cells {
            let y = -half + (j as f64 + 0.5) * h;
            let inside = |p: [f64; 2], r: f64| (x - p[0]).powi(2) + (y - p[1]).powi(2) < r * r;
            if inside(p1, r[0]) || inside(p2, r[1]) {
                area += 1.0;
                moment = [moment[0] + x, moment[1] + y];
            }
        }
    }
    e1 * (moment[0] / area) + e2 * (moment[1] / area)
}

#[test]
fn drag_torque_acts_at_the_silhouette_centroid() {
    // Silhouette::drag_torque = (c1 − CM + f (c2 − c1)) × F, the point projecting onto the
    // centroid of the discs' union seen along F.
    let c = natural_sand();
    let [z1, z2] = c.sphere_centres_from_cm();
    let r = [c.r1, c.r2];
    let d = (z2 - z1).abs();
    let vertical = Silhouette {
        axis: Vector3::new(0.0, 0.0, z2 - z1),
        radii: r,
    };
    let arm1 = Vector3::new(0.0, 0.0, z1);
    let fx = 3.0e-6;
    // Axis across the flow: the discs d apart; by inclusion–exclusion with the textbook
    // segment centroids the point is at z1 + x (z2 − z1)/d, the torque (0, z F, 0).
    let x = centroid_by_inclusion_exclusion(d, r[0], r[1]);
    let z = z1 + x * (z2 - z1) / d;
    let tau = vertical.drag_torque(&arm1, &Vector3::new(fx, 0.0, 0.0));
    println!("across: z {z:e} (CM 0, z1 {z1:e}, z2 {z2:e}), torque {tau:?}");
    // Two closed forms of the centroid, each a few ulps (1e-13 of s above): 1e-12.
    assert!(
        rel(tau.y, z * fx) < 1e-12 && tau.x == 0.0 && tau.z == 0.0,
        "{tau:?}"
    );
    // The area centroid weights the balls by r², the CM by r³, so the drag acts on the
    // small ball's side of the CM: a drag along +x turns the small ball's end downstream.
    assert!(z.signum() == z2.signum() && z.abs() < z2.abs(), "z {z:e}");
    // Along the axis the force passes through both centres: no torque.
    let along = vertical.drag_torque(&arm1, &Vector3::new(0.0, 0.0, fx));
    assert_eq!(along, Vector3::zeros());
    assert_eq!(
        vertical.drag_torque(&arm1, &Vector3::zeros()),
        Vector3::zeros()
    );
    // Linear in F, and normal to it.
    let f = Vector3::new(1.0e-6, -2.0e-6, 0.5e-6);
    let (t1, t2) = (
        vertical.drag_torque(&arm1, &f),
        vertical.drag_torque(&arm1, &(f * 2.0)),
    );
    assert!((t2 - t1 * 2.0).norm() < 1e-15 * t1.norm(), "{t1:?} {t2:?}");
    assert!(t1.dot(&f).abs() < 1e-14 * t1.norm() * f.norm());
    // Equal balls with the CM midway: the centroid is the CM whatever the direction.
    let e = equal_balls_r_apart(0.5e-3);
    let [e1, e2] = e.sphere_centres_from_cm();
    let axis = Vector3::new(0.3, -0.5, 0.8).normalize();
    let equal = Silhouette {
        axis: axis * (e2 - e1),
        radii: [e.r1, e.r2],
    };
    let t = equal.drag_torque(&(axis * e1), &f);
    // Round-off of an arm of ~r times F: 1e-15 of r |F|.
    assert!(t.norm() < 1e-15 * e.r1 * f.norm(), "{t:?}");
    // An oblique pose against the grid centroid: (centroid) × F. 4000² cells of h = 0.65
    // µm: the pixelated boundary moves the centroid by a small fraction of a cell, so the
    // torques may differ by 0.05 h |F| (measured 0.004 h). The arm of the torque is ~17
    // µm: a drag at the CM, or at the balls' midpoint, misses by hundreds of cells.
    let q = UnitQuaternion::from_euler_angles(0.4, -0.9, 0.3);
    let (a1, a2) = (
        q * Vector3::new(0.0, 0.0, z1),
        q * Vector3::new(0.0, 0.0, z2),
    );
    let oblique = Silhouette {
        axis: a2 - a1,
        radii: r,
    };
    let f = Vector3::new(2.0e-6, 0.7e-6, -0.4e-6);
    let got = oblique.drag_torque(&a1, &f);
    let expected = silhouette_centroid_by_grid(a1, a2, r, f, 4000).cross(&f);
    println!("oblique: torque {got:?} vs grid {expected:?}");
    let h = 2.0 * (a1.norm() + a2.norm() + r[0] + r[1]) * 1.01 / 4000.0;
    let miss = (got - expected).norm() / (h * f.norm());
    println!("oblique: miss {miss:.4} cells");
    assert!(miss < 0.05, "{got:?} vs {expected:?}: {miss} cells");
}

#[test]
fn the_coupled_step_turns_a_composite_by_its_drag_torque_only_when_asked() {
    // Velocity Verlet holds the external torque over the step, L += τ dt/2 twice, so from
    // rest ΔL/dt = τ = drag_torque(q z1 ẑ, F), F eq 3.13's drag of the silhouette: the
    // read-back carries the round-off of ΔL/dt and Δv m/dt, 1e-9 as above.
    let c = natural_sand();
    let [z1, z2] = c.sphere_centres_from_cm();
    let (rest, projected) = (Vector3::zeros(), CompositeDragArea::Projected);
    for axis in [Vector3::z(), Vector3::new(1.0, 0.5, 2.0).normalize()] {
        let [force, torque] = one_step(&c, axis, rest, projected, [true, true]);
        let silhouette = Silhouette {
            axis: axis * (z2 - z1),
            radii: [c.r1, c.r2],
        };
        let expected = silhouette.drag_torque(&(axis * z1), &force);
        println!("axis {axis:?}: F {force:?}, τ {torque:?}, expected {expected:?}");
        assert!(expected.norm() > 0.0);
        assert!(
            (torque - expected).norm() < 1e-9 * expected.norm(),
            "{torque:?} vs {expected:?}"
        );
        // Off, the seed's §3.2.3: the same force to the bit, and no spin at all.
        let [force_off, torque_off] = one_step(&c, axis, rest, projected, [true, false]);
        assert_eq!(force_off, force);
        assert_eq!(torque_off, Vector3::zeros());
    }
}
