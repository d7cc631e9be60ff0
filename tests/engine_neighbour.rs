//! Neighbour search: the cell/Verlet list equals a brute-force O(N²) minimum-image search;
//! contact history survives rebuilds; too-small boxes are refused (spec/neighbour-search.md).

mod engine_support;

use engine_support::config;
use nalgebra::Vector3;
use proptest::prelude::*;
use proptest::test_runner::Config as PropConfig;
use surfdem::constants::QUARTZ_DENSITY;
use surfdem::contact::ContactError;
use surfdem::engine::{EngineError, World};
use surfdem::particle::ParticleSet;

const SKIN: f64 = 0.1e-3;

/// Element-index pairs (i < j).
type Pairs = Vec<(u32, u32)>;

/// Brute force: every pair with minimum-image distance < r_i + r_j + skin, computed
/// independently of the engine (user coordinates, nearest image by rounding). Pairs within
/// 1e-12 m of the cut-off are returned separately as ambiguous.
fn brute_force(pos: &[Vector3<f64>], r: &[f64], l: [f64; 2]) -> (Pairs, Pairs) {
    let mut sure = Vec::new();
    let mut edge = Vec::new();
    for i in 0..pos.len() {
        for j in i + 1..pos.len() {
            let mut d = pos[j] - pos[i];
            for a in 0..2 {
                d[a] -= l[a] * (d[a] / l[a]).round();
            }
            let gap = d.norm() - (r[i] + r[j] + SKIN);
            if gap.abs() < 1e-12 {
                edge.push((i as u32, j as u32));
            } else if gap < 0.0 {
                sure.push((i as u32, j as u32));
            }
        }
    }
    (sure, edge)
}

fn world_of(pos: &[Vector3<f64>], r: &[f64], l: [f64; 2]) -> Result<World, EngineError> {
    let mut cfg = config(1e-9, 1e5, 0.6, 0.5);
    cfg.box_lengths = l;
    cfg.skin = Some(SKIN);
    let mut p = ParticleSet::new();
    for (x, &ri) in pos.iter().zip(r) {
        p.add_sphere(*x, Vector3::zeros(), Vector3::zeros(), ri, QUARTZ_DENSITY)
            .unwrap();
    }
    World::new(cfg, p)
}

proptest! {
    #![proptest_config(PropConfig { cases: 64, failure_persistence: None, ..PropConfig::default() })]

    /// Dense random polydisperse sets in boxes of 2 to 5 cells per axis (cell = 2 r_max + skin).
    #[test]
    fn verlet_list_equals_brute_force_min_image(
        cells in (2usize..=5, 2usize..=5),
        frac in proptest::collection::vec((0.0f64..1.0, 0.0f64..1.0, 0.0f64..1.0, 0.3f64..1.0), 2..120),
        height in 0.5f64..3.0,
    ) {
        let rmax = 0.65e-3;
        let cell = 2.0 * rmax + SKIN;
        // Slightly larger than a whole number of cells, so the engine also gets `cells`.
        let l = [cells.0 as f64 * cell * 1.001, cells.1 as f64 * cell * 1.001];
        let pos: Vec<_> = frac.iter().map(|f| Vector3::new(f.0 * l[0], f.1 * l[1], f.2 * height * cell)).collect();
        let r: Vec<_> = frac.iter().map(|f| f.3 * rmax).collect();
        let w = world_of(&pos, &r, l).unwrap();
        let c = w.contacts();
        let got: Vec<(u32, u32)> = c.i.iter().zip(&c.j).map(|(&i, &j)| (i, j)).collect();
        let (sure, edge) = brute_force(&pos, &r, l);
        let got_sure: Vec<_> = got.iter().filter(|p| !edge.contains(p)).cloned().collect();
        prop_assert_eq!(got_sure, sure);
    }
}

#[test]
fn box_smaller_than_two_cells_is_refused() {
    let r = [0.5e-3, 0.5e-3];
    let pos = [Vector3::new(0.0, 0.0, 1e-3), Vector3::new(1e-3, 1e-3, 1e-3)];
    let cell = 1e-3 + SKIN;
    match world_of(&pos, &r, [1.9 * cell, 10.0 * cell]) {
        Err(EngineError::Contact(ContactError::BoxTooSmall { axis, .. })) => assert_eq!(axis, "x"),
        other => panic!("expected BoxTooSmall, got {other:?}"),
    }
    assert!(world_of(&pos, &r, [2.0 * cell, 2.0 * cell]).is_ok());
}

/// A sliding, loaded contact evolves identically whether or not the list is rebuilt every
/// step: a_max and the tangential spring are carried over.
#[test]
fn contact_history_survives_forced_rebuilds() {
    let make = || {
        let mut cfg = config(2e-7, 1e5, 0.6, 0.5);
        cfg.box_lengths = [0.01, 0.01];
        let mut p = ParticleSet::new();
        let r = 0.5e-3;
        p.add_sphere(
            Vector3::new(0.005, 0.005, 0.005),
            Vector3::new(0.05, 0.02, 0.0),
            Vector3::new(0.0, 0.0, 50.0),
            r,
            QUARTZ_DENSITY,
        )
        .unwrap();
        p.add_sphere(
            Vector3::new(0.005 + 2.0 * r + 1e-7, 0.005 + 1e-4, 0.005),
            Vector3::new(-0.05, 0.0, 0.0),
            Vector3::zeros(),
            r,
            QUARTZ_DENSITY,
        )
        .unwrap();
        World::new(cfg, p).unwrap()
    };
    let (mut a, mut b) = (make(), make());
    let mut saw_history = false;
    for _ in 0..2000 {
        a.step();
        b.rebuild_neighbours();
        b.step();
        let c = b.contacts();
        saw_history |= c.a_max[0] > 0.0 && c.xi[0].norm() > 0.0;
    }
    assert!(saw_history, "no loaded, sheared contact seen");
    assert!(b.stats().steps > 0);
    for k in 0..2 {
        assert_eq!(a.velocity(k), b.velocity(k));
        assert_eq!(a.omega(k), b.omega(k));
    }
}
