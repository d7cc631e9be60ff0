//! `observe::measure`: bedload flux q = Σ m v / (Lx Ly) over the mobile grains and the
//! sheet-flow layer thickness (top of the highest slab with N > 8 %, Bagnold 1954, less z0)
//! against hand-built configurations with known answers (issue 11, item 4).

mod engine_support;

use approx::assert_relative_eq;
use engine_support::config;
use nalgebra::{UnitQuaternion, Vector3};
use surfdem::constants::QUARTZ_DENSITY;
use surfdem::coupling::coupled::CoupledWorld;
use surfdem::coupling::grain_force::ForceTerms;
use surfdem::engine::{Config, World};
use surfdem::fluid::column::{FluidProperties, SlabColumn};
use surfdem::forcing::Forcing;
use surfdem::observe::measure::{bedload_flux, sheet_thickness, SHEET_FLOW_CONCENTRATION};
use surfdem::particle::ParticleSet;

/// Nothing acts: no gravity, contacts, plane or rotation (the measures read the state only).
fn inert(lx: f64, ly: f64) -> Config {
    let mut cfg = config(1e-6, 1e5, 0.6, 0.5);
    cfg.effects.gravity = None;
    cfg.effects.contacts = false;
    cfg.effects.plane = false;
    cfg.effects.rotation = false;
    cfg.box_lengths = [lx, ly];
    cfg
}

/// The box lengths are rounded to the periodic grid (spec/boundaries.md), a relative change
/// ≤ ulp(B)/(2L) ≈ 1e-15 for millimetre boxes: 1e-12 relative covers it and any sum
/// reordering of the few products, and is far below a wrong mass (a factor ρ, 4/3 π, …),
/// a wrong area or a fixed sphere counted (≥ 10 % here).
const EPS: f64 = 1e-12;

fn ball_mass(r: f64) -> f64 {
    4.0 / 3.0 * std::f64::consts::PI * r * r * r * QUARTZ_DENSITY
}

/// Three spheres and one composite in a 4 mm × 5 mm box, optionally with two fixed spheres.
/// Returns the world and Σ m v (x, y) of the mobile bodies computed by hand.
fn flux_scene(with_fixed: bool) -> (World, [f64; 2]) {
    let (lx, ly) = (4e-3, 5e-3);
    let mut p = ParticleSet::new();
    if with_fixed {
        for x in [1e-3, 3e-3] {
            p.add_fixed_sphere(Vector3::new(x, 4e-3, 1e-3), 1e-3, QUARTZ_DENSITY)
                .unwrap();
        }
    }
    let grains = [
        (
            0.5e-3,
            Vector3::new(0.3, -0.1, 0.02),
            Vector3::new(0.0, 40.0, 0.0),
        ),
        (0.4e-3, Vector3::new(-0.05, 0.2, 0.0), Vector3::zeros()),
        (
            0.6e-3,
            Vector3::new(0.12, 0.0, -0.3),
            Vector3::new(5.0, 0.0, 1.0),
        ),
    ];
    let mut q = [0.0; 2];
    for (k, &(r, v, w)) in grains.iter().enumerate() {
        let c = Vector3::new(0.5e-3 + 1.4e-3 * k as f64, 1e-3, 3e-3);
        p.add_sphere(c, v, w, r, QUARTZ_DENSITY).unwrap();
        q[0] += ball_mass(r) * v.x;
        q[1] += ball_mass(r) * v.y;
    }
    let (m_c, v_c) = (2.5e-6, Vector3::new(-0.4, 0.25, 0.1));
    p.add_composite(
        Vector3::new(2e-3, 3.5e-3, 5e-3),
        v_c,
        Vector3::new(1.0, 2.0, 3.0),
        UnitQuaternion::identity(),
        m_c,
        [1e-13, 1e-13, 5e-14],
        [(-0.3e-3, 0.4e-3), (0.3e-3, 0.4e-3)],
    )
    .unwrap();
    q[0] += m_c * v_c.x;
    q[1] += m_c * v_c.y;
    (World::new(inert(lx, ly), p).unwrap(), q)
}

/// q = Σ_mobile m v / (Lx Ly), by hand: each sphere with m = (4/3) π r³ ρ, the composite
/// with its total mass and CM velocity; spins do not enter. Fixed spheres (here 2.2e-5 kg,
/// 3× the mobile mass) are excluded: they carry no velocity through the public API, so
/// their exclusion shows as q being bit-identical with and without them.
#[test]
fn bedload_flux_is_mobile_momentum_per_bed_area() {
    let (lx, ly) = (4e-3, 5e-3);
    let (w, q) = flux_scene(true);
    let expected = [q[0] / (lx * ly), q[1] / (lx * ly)];
    let got = bedload_flux(&w);
    println!("bedload flux: expected {expected:?} kg/m/s, obtained {got:?}");
    assert_relative_eq!(got[0], expected[0], max_relative = EPS);
    assert_relative_eq!(got[1], expected[1], max_relative = EPS);
    let (w_bare, _) = flux_scene(false);
    assert_eq!(bedload_flux(&w_bare), got, "fixed spheres change nothing");
}

/// Free flight (nothing acts): momentum is constant, so q is, whatever the positions do
/// (wrapping across the periodic seam included).
#[test]
fn bedload_flux_constant_in_free_flight_across_the_seam() {
    let (lx, ly) = (3e-3, 3e-3);
    let mut p = ParticleSet::new();
    let v = Vector3::new(2.0, -1.5, 0.0);
    p.add_sphere(
        Vector3::new(2.9e-3, 0.1e-3, 2e-3),
        v,
        Vector3::zeros(),
        0.5e-3,
        QUARTZ_DENSITY,
    )
    .unwrap();
    let mut w = World::new(inert(lx, ly), p).unwrap();
    let expected = ball_mass(0.5e-3) * v.x / (lx * ly);
    w.run(2000); // 4 mm along x: the sphere crosses the seam
    let got = bedload_flux(&w);
    println!(
        "free flight: q_x expected {expected:.9e} obtained {:.9e}",
        got[0]
    );
    assert_relative_eq!(got[0], expected, max_relative = EPS);
    assert_relative_eq!(got[1], expected * v.y / v.x, max_relative = EPS);
}

/// Hand-made concentration profiles, h = 1 mm.
#[test]
fn sheet_thickness_from_hand_built_concentrations() {
    let h = 1e-3;
    assert_eq!(SHEET_FLOW_CONCENTRATION, 0.08);
    // Highest slab above 8 %: index 5 (0.09, below it a dip to 0.05 does not end the layer);
    // its top 6 h, z0 = 2 h → 4 h.
    let c = [0.6, 0.55, 0.3, 0.1, 0.05, 0.09, 0.02, 0.0];
    assert_relative_eq!(sheet_thickness(&c, h, 2.0 * h), 4.0 * h, max_relative = EPS);
    // Exactly 8 % does not count (strictly above): top of slab 3 → 4 h − 2 h.
    let c = [0.6, 0.55, 0.3, 0.1, 0.08, 0.0];
    assert_relative_eq!(sheet_thickness(&c, h, 2.0 * h), 2.0 * h, max_relative = EPS);
    // No slab above z0 exceeds 8 %: the highest such slab is the bed itself → 0.
    let c = [0.6, 0.55, 0.01, 0.0];
    assert_eq!(sheet_thickness(&c, h, 2.0 * h), 0.0);
    // Nothing above 8 % at all → 0; z0 above the layer top → 0, never negative.
    assert_eq!(sheet_thickness(&[0.05, 0.01, 0.0], h, 0.0), 0.0);
    assert_eq!(sheet_thickness(&[0.3, 0.1, 0.0], h, 3.0 * h), 0.0);
    // No bed (z0 = 0), a dilute layer up to slab 2 → 3 h.
    assert_relative_eq!(
        sheet_thickness(&[0.2, 0.1, 0.081, 0.0], h, 0.0),
        3.0 * h,
        max_relative = EPS
    );
}

/// Spheres of radius 0.4 h centred in slabs lie wholly inside their slab, so slab i holds
/// N_i = n_i (4/3) π r³ / (Lx Ly h) exactly. With h = 1 mm, r = 0.4 mm, Lx = Ly = 4 mm, one
/// sphere is 1.6755 % of a slab. Layers of n = 25, 25, 10, k (k = 5 or 4) spheres give
/// N = 41.9 %, 41.9 %, 16.8 %, 8.38 % or 6.70 %: bed level z0 = 2 h (N > N_z = 0.4 in slabs
/// 0–1, the lowest one fixed spheres), sheet top 4 h for k = 5 and 3 h for k = 4 —
/// thickness 2 h or h, the 8 % threshold falling between the two.
#[test]
fn sheet_thickness_of_a_layered_bed_through_the_coupled_concentrations() {
    let (h, r, l) = (1e-3, 0.4e-3, 4e-3);
    let sphere = 4.0 / 3.0 * std::f64::consts::PI * r * r * r / (l * l * h);
    for (k, thickness) in [(5usize, 2.0 * h), (4, h)] {
        let mut p = ParticleSet::new();
        for (slab, n) in [(0usize, 25usize), (1, 25), (2, 10), (3, k)] {
            let z = (slab as f64 + 0.5) * h;
            for s in 0..n {
                // 5 × 5 lattice of spacing 2r (touching, contacts off).
                let c = Vector3::new(
                    r + 2.0 * r * (s % 5) as f64,
                    r + 2.0 * r * (s / 5) as f64,
                    z,
                );
                if slab == 0 {
                    p.add_fixed_sphere(c, r, QUARTZ_DENSITY).unwrap();
                } else {
                    p.add_sphere(c, Vector3::zeros(), Vector3::zeros(), r, QUARTZ_DENSITY)
                        .unwrap();
                }
            }
        }
        let w = World::new(inert(l, l), p).unwrap();
        let column = SlabColumn::new(8, h, FluidProperties::default(), None, 1.0).unwrap();
        let mut c = CoupledWorld::new(
            w,
            column,
            ForceTerms::ALL,
            Forcing::PressureGradient {
                acceleration: [0.0; 2],
            },
        )
        .unwrap();
        c.update_concentration();
        let conc = c.column().concentration().to_vec();
        let expected = [25.0, 25.0, 10.0, k as f64, 0.0, 0.0, 0.0, 0.0].map(|n| n * sphere);
        println!(
            "layered bed k = {k}: concentrations {:?} (expected {:?}), z0 = {:e} m, sheet thickness {:e} m (expected {thickness:e})",
            conc.iter().map(|c| (c * 1e4).round() / 1e4).collect::<Vec<_>>(),
            expected.iter().map(|c| (c * 1e4).round() / 1e4).collect::<Vec<_>>(),
            c.mixing_origin(),
            sheet_thickness(&conc, h, c.mixing_origin())
        );
        // Whole spheres in one slab each: the only error is the rounding of the ball volume
        // formula and of the box area (≤ 1e-15 relative), 1e-12 as above; a slab 1 % off would
        // already be a different count.
        for (got, want) in conc.iter().zip(expected) {
            assert!((got - want).abs() <= EPS * want, "{got} vs {want}");
        }
        assert_relative_eq!(c.mixing_origin(), 2.0 * h, max_relative = EPS);
        let t = sheet_thickness(&conc, h, c.mixing_origin());
        assert_relative_eq!(t, thickness, max_relative = EPS);
    }
}

/// Vertical sorting (issue 35; `observe::sorting`) on hand-built grains: CM heights 1, 2, 3,
/// 4 mm with diameters 1, 1, 2, 2 mm put the large grains (> 1.5 mm) at 3.5 mm against the
/// mean 2.5 mm, in mean diameters (1.5 mm): 2/3; inverted, −2/3; without large grains, 0.
/// The sheet [1.5, 3.5] mm holds the grains at 2 and 3 mm: median (1 + 2)/2 mm; [0.5, 3.5]
/// holds three: median 1 mm; an empty sheet gives 0. Exact binary fractions but for /1.5.
#[test]
fn sorting_measures_match_hand_built_beds() {
    use surfdem::observe::sorting::{sheet_median_diameter, sorting_index, Grain};
    let bed = |d: [f64; 4]| -> Vec<Grain> {
        (0..4)
            .map(|k| Grain {
                z: (k + 1) as f64 * 1e-3,
                diameter: d[k] * 1e-3,
            })
            .collect()
    };
    let close = |a: f64, b: f64| (a - b).abs() < 1e-14;
    assert!(close(sorting_index(&bed([1.0, 1.0, 2.0, 2.0])), 2.0 / 3.0));
    assert!(close(sorting_index(&bed([2.0, 2.0, 1.0, 1.0])), -2.0 / 3.0));
    assert_eq!(sorting_index(&bed([1.0, 1.2, 1.4, 1.5])), 0.0);
    assert_eq!(sorting_index(&[]), 0.0);
    let mut scratch = Vec::new();
    let g = bed([1.0, 1.0, 2.0, 2.0]);
    assert!(close(
        sheet_median_diameter(&g, 1.5e-3, 3.5e-3, &mut scratch),
        1.5e-3
    ));
    assert!(close(
        sheet_median_diameter(&g, 0.5e-3, 3.5e-3, &mut scratch),
        1e-3
    ));
    assert_eq!(sheet_median_diameter(&g, 5e-3, 6e-3, &mut scratch), 0.0);
}

/// `mobile_grains` reads every mobile body once with its equal-volume diameter and CM
/// height, and skips fixed spheres: the three spheres of `flux_scene` (diameters 1.0, 0.8,
/// 1.2 mm at 3 mm) and its composite of two 0.4 mm balls 0.6 mm apart (V = 2·(4/3)π r³
/// less two caps of height 0.1 mm, π h²(3r − h)/3 each: D = (6V/π)^(1/3) = 0.99332 mm, by
/// hand) at 5 mm.
#[test]
fn mobile_grains_take_equal_volume_diameters_and_skip_fixed_spheres() {
    use surfdem::observe::sorting::mobile_grains;
    let (world, _) = flux_scene(true);
    let mut g = Vec::new();
    mobile_grains(&world, &mut g);
    assert_eq!(g.len(), 4);
    let (r, h) = (0.4f64, 0.1f64);
    let v = 2.0 * (4.0 / 3.0 * std::f64::consts::PI * r.powi(3))
        - 2.0 * std::f64::consts::PI * h * h * (3.0 * r - h) / 3.0;
    let d_composite = (6.0 * v / std::f64::consts::PI).cbrt() * 1e-3;
    let mut d: Vec<f64> = g.iter().map(|x| x.diameter).collect();
    d.sort_by(f64::total_cmp);
    for (got, want) in d.iter().zip([0.8e-3, d_composite, 1.0e-3, 1.2e-3]) {
        assert_relative_eq!(*got, want, max_relative = 1e-12);
    }
    let composite = g
        .iter()
        .find(|x| (x.diameter - d_composite).abs() < 1e-9)
        .unwrap();
    assert_relative_eq!(composite.z, 5e-3, max_relative = 1e-12);
}
