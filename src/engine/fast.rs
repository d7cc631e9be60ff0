//! The fast engine's contact stages (spec/fast-path.md): the reference's arithmetic,
//! reorganised so that the same numbers come out sooner.
//!
//! - **Two passes over the candidate pairs.** Pass 1 computes every pair's
//!   minimum-image separation and keeps the touching ones (eq 3.7: a = r_i + r_j − |d| > 0)
//!   in a compact list; a pair that stopped touching has its history cleared as in the
//!   reference. Pass 2 runs the contact laws on the touching pairs only and adds each
//!   result to its two bodies at once.
//! - **Lanes.** Both passes take [`LANES`] pairs at a time: they gather the pairs' data
//!   into [`F64x4`] lanes, call the same law functions the reference calls (`contact::
//!   geometry`, `normal`, `tangential`, `point`, the minimum image of `periodic`, written
//!   once over `contact::lane::Lane`), and scatter the results. A lane does the
//!   reference's IEEE operations in the reference's order, and each branch of a law is a
//!   select, which the compiler turns into SIMD (IEEE +, −, ×, ÷ and √ are correctly
//!   rounded at any vector width, so the bits are those of the scalar code).
//! - **Assembly over touching pairs.** Each body still receives gravity, then its pair
//!   results in pair-list order, then the plane results in element order, as in the
//!   reference (`forces.rs`: `start_sums`, this stage, `add_plane_results`). Skipping a
//!   non-touching pair skips adding +0.0, which changes nothing unless the running sum
//!   is −0.0; the plane stage, added for every element as in the reference, turns such
//!   a −0.0 into +0.0 in both engines (spec/fast-path.md).
//!
//! The result is bit-identical to the reference (`tests/engine_fast.rs`).

use super::World;
use crate::contact::geometry::{overlap_fraction, sphere_sphere, spheres_touch};
use crate::contact::lane::{F64x4, LANES, V3};
use crate::contact::list::ContactList;
use crate::contact::periodic::PeriodicBox;
use crate::contact::point::{Body, History, Laws};
use crate::particle::{Bodies, Elements};
use nalgebra::Vector3;

/// Which implementation steps a world. Both give the same bits. The one default, for
/// scenes, benchmark beds, repose and `World::new` (spec/engine.md, "The engine choice").
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Engine {
    /// The readable engine: one loop per stage, the laws on one contact at a time
    /// (`engine/forces.rs`).
    Reference,
    /// Two-pass contacts, the laws on four contacts at a time (this module).
    #[default]
    Fast,
}

/// Pass-1 results kept for pass 2: the touching pairs and their separations, in the
/// first `count` slots (the buffers keep the length of the largest pair list seen).
#[derive(Clone, Debug, Default)]
pub(super) struct Scratch {
    touching: Vec<u32>,
    separation: Vec<[f64; 4]>,
    count: usize,
}

crate::memory::heap_bytes_of_fields!(Scratch: touching, separation);

/// `v[i]` without the bounds check. Every index the stages use is a pair's element
/// (below the element count, as the neighbour search built it), an element's body, or
/// a position in the pass-1 buffers; `debug_assert` checks it in debug builds.
#[inline(always)]
fn at<T: Copy>(v: &[T], i: usize) -> T {
    debug_assert!(i < v.len());
    // SAFETY: see above; the World keeps its contact list consistent with its elements.
    unsafe { *v.get_unchecked(i) }
}

/// `&mut v[i]` without the bounds check (indices as for [`at`]).
#[inline(always)]
fn at_mut<T>(v: &mut [T], i: usize) -> &mut T {
    debug_assert!(i < v.len());
    // SAFETY: as for `at`.
    unsafe { v.get_unchecked_mut(i) }
}

/// Entry `idx[l]` of `v` in lane l.
#[inline(always)]
fn gather(v: &[f64], idx: &[usize; LANES]) -> F64x4 {
    F64x4::from_fn(|l| at(v, idx[l]))
}

/// Entry `idx[l]` of `v` in lane l.
#[inline(always)]
fn gather3(v: &[Vector3<f64>], idx: &[usize; LANES]) -> V3<F64x4> {
    V3::from_fn(|l| at(v, idx[l]))
}

/// Everything pass 2 reads and writes.
struct PairStage<'a> {
    list: &'a mut ContactList,
    scratch: &'a Scratch,
    bodies: &'a Bodies,
    elements: &'a Elements,
    force: &'a mut [Vector3<f64>],
    torque: &'a mut [Vector3<f64>],
    laws: Laws,
}

impl PairStage<'_> {
    /// Pass 2 over all touching pairs, adding each result to its two bodies at once (in
    /// pair-list order, as `add_pair_results` does); returns the largest overlap fraction.
    ///
    /// `SPHERES`: every body is one sphere, so element k is body k and its arm is
    /// exactly +0.0 (never updated from its zero offset): the lanes then load neither,
    /// and `arm + n lever` is computed as `0.0 + n lever`, the same bits.
    #[inline(always)]
    fn run<const SPHERES: bool>(&mut self) -> f64 {
        let touching = &self.scratch.touching[..self.scratch.count];
        let (list, el, bodies) = (&mut *self.list, self.elements, self.bodies);
        let mut max_ov = 0.0_f64;
        for start in (0..touching.len()).step_by(LANES) {
            let count = LANES.min(touching.len() - start);
            // Padding lanes repeat the last pair and are not written back.
            let t: [usize; LANES] = std::array::from_fn(|l| start + l.min(count - 1));
            let k: [usize; LANES] = std::array::from_fn(|l| at(touching, t[l]) as usize);
            let i: [usize; LANES] = std::array::from_fn(|l| at(&list.i, k[l]) as usize);
            let j: [usize; LANES] = std::array::from_fn(|l| at(&list.j, k[l]) as usize);
            let body = |e: usize| if SPHERES { e } else { at(&el.body, e) as usize };
            let bi: [usize; LANES] = std::array::from_fn(|l| body(i[l]));
            let bj: [usize; LANES] = std::array::from_fn(|l| body(j[l]));
            let side = |e: &[usize; LANES], b: &[usize; LANES]| Body {
                arm: if SPHERES {
                    V3::zero()
                } else {
                    gather3(&el.arm, e)
                },
                v: gather3(&bodies.velocity, b),
                w: gather3(&bodies.omega, b),
            };
            let sep: [[f64; 4]; LANES] =
                std::array::from_fn(|l| at(&self.scratch.separation, t[l]));
            let d = V3::new(
                F64x4::from_fn(|l| sep[l][0]),
                F64x4::from_fn(|l| sep[l][1]),
                F64x4::from_fn(|l| sep[l][2]),
            );
            let (ri, rj) = (gather(&el.radius, &i), gather(&el.radius, &j));
            let ov = sphere_sphere(d, F64x4::from_fn(|l| sep[l][3]), ri + rj);
            let mut h = History {
                a_max: gather(&list.a_max, &k),
                xi: gather3(&list.xi, &k),
            };
            let r = self
                .laws
                .pair(&ov, ri, rj, &side(&i, &bi), &side(&j, &bj), &mut h);
            let fraction = overlap_fraction(ov.a, ri, rj);
            for l in 0..count {
                max_ov = max_ov.max(fraction.0[l]);
                *at_mut(&mut list.a_max, k[l]) = h.a_max.0[l];
                *at_mut(&mut list.xi, k[l]) = h.xi.get(l);
                let f = r.force.get(l);
                *at_mut(self.force, bi[l]) += f;
                *at_mut(self.force, bj[l]) -= f;
                if self.laws.rotation {
                    *at_mut(self.torque, bi[l]) += r.torque_i.get(l);
                    *at_mut(self.torque, bj[l]) += r.torque_j.get(l);
                }
            }
        }
        max_ov
    }

    /// Pass 2, specialised for a world of spheres when it is one.
    fn run_any(&mut self, spheres: bool) -> f64 {
        if spheres {
            self.run::<true>()
        } else {
            self.run::<false>()
        }
    }
}

/// One pass-1 block: the minimum-image separations, their squared lengths and which
/// pairs touch for the pairs `k` (padding lanes repeat the last pair): the reference's
/// `separation`, `dot` and `spheres_touch`, on lanes.
#[inline(always)]
fn block_separation(
    list: &ContactList,
    pos: &[Vector3<f64>],
    radius: &[f64],
    bx: &PeriodicBox,
    k: &[usize; LANES],
) -> (V3<F64x4>, F64x4, [bool; LANES]) {
    let i: [usize; LANES] = std::array::from_fn(|l| at(&list.i, k[l]) as usize);
    let j: [usize; LANES] = std::array::from_fn(|l| at(&list.j, k[l]) as usize);
    let d = bx.lane_separation(gather3(pos, &i), gather3(pos, &j));
    let d2 = d.dot(d);
    let touching = spheres_touch(d2, gather(radius, &i) + gather(radius, &j));
    (d, d2, touching.0)
}

/// Pass 1: separations of every candidate pair, [`LANES`] at a time; the touching ones
/// go to `scratch`, the others lose their history (the reference's "apart" branch). The
/// compaction writes every pair and advances only past touching ones (no branch to
/// mispredict); the buffers hold one slot per candidate pair and a block's padding.
fn find_touching(
    list: &mut ContactList,
    scratch: &mut Scratch,
    pos: &[Vector3<f64>],
    radius: &[f64],
    bx: &PeriodicBox,
) {
    let n_pairs = list.len();
    if scratch.touching.len() < n_pairs + LANES {
        scratch.touching.resize(n_pairs + LANES, 0);
        scratch.separation.resize(n_pairs + LANES, [0.0; 4]);
    }
    let mut n = 0;
    for start in (0..n_pairs).step_by(LANES) {
        let count = LANES.min(n_pairs - start);
        let k: [usize; LANES] = std::array::from_fn(|l| start + l.min(count - 1));
        let (d, d2, touching) = block_separation(list, pos, radius, bx, &k);
        for l in 0..count {
            *at_mut(&mut scratch.touching, n) = k[l] as u32;
            *at_mut(&mut scratch.separation, n) = [d.x.0[l], d.y.0[l], d.z.0[l], d2.0[l]];
            n += touching[l] as usize;
            if !touching[l] && at(&list.a_max, k[l]) != 0.0 {
                *at_mut(&mut list.a_max, k[l]) = 0.0;
                *at_mut(&mut list.xi, k[l]) = Vector3::zeros();
            }
        }
    }
    scratch.count = n;
}

impl World {
    /// The fast pair stage: the same history as `pair_forces`, with each pair's force
    /// and torques added to its bodies as they are found (the per-pair result arrays of
    /// the contact list are the reference's scratch and are not kept here).
    pub(super) fn pair_forces_fast(&mut self, dt_spring: f64) {
        let laws = self.laws(dt_spring);
        let e = &self.elements;
        find_touching(
            &mut self.contacts,
            &mut self.fast,
            &e.position,
            &e.radius,
            &self.bx,
        );
        let mut stage = PairStage {
            list: &mut self.contacts,
            scratch: &self.fast,
            bodies: &self.bodies,
            elements: &self.elements,
            force: &mut self.force,
            torque: &mut self.torque,
            laws,
        };
        let spheres = self.elements.body.len() == self.bodies.mass.len();
        let max_ov = stage.run_any(spheres);
        self.stats.max_overlap_fraction = self.stats.max_overlap_fraction.max(max_ov);
    }
}
