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
//! - **Threads** (`World::set_threads`): chunks of the pair list run both passes in
//!   parallel, storing each touching pair's result in the contact list's per-pair
//!   arrays; one thread then adds them to the bodies chunk by chunk, in pair-list order,
//!   the same additions in the same order (spec/fast-path.md, "Threads").
//!
//! The result is bit-identical to the reference (`tests/engine_fast.rs`).

use super::World;
use crate::contact::geometry::{overlap_fraction, sphere_sphere, spheres_touch};
use crate::contact::lane::{F64x4, LANES, V3};
use crate::contact::list::ContactList;
use crate::contact::periodic::PeriodicBox;
use crate::contact::point::{Body, History, Laws, PairForces};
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

/// Pass-1 results kept for pass 2: per run of pairs (the whole list on one thread, one
/// chunk of it on several), the touching pairs' indices within the run and their
/// separations, in the run's first slots (the buffers keep the length of the largest
/// pair list seen). `chunks` (several threads only) holds each chunk's count and largest
/// overlap fraction.
#[derive(Clone, Debug, Default)]
pub(super) struct Scratch {
    touching: Vec<u32>,
    separation: Vec<[f64; 4]>,
    chunks: Vec<ChunkResult>,
}

/// What pass 1 and pass 2 found in one chunk of pairs.
#[derive(Clone, Copy, Debug, Default)]
struct ChunkResult {
    touching: usize,
    max_overlap: f64,
}

crate::memory::heap_bytes_of_fields!(Scratch: touching, separation, chunks);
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

/// A run of consecutive candidate pairs with the parts of the contact list and of the
/// pass-1 buffers that belong to it; indices into these slices are local to the run.
/// Runs made by [`Pairs::split_at`] share nothing they write.
struct Pairs<'a> {
    i: &'a [u32],
    j: &'a [u32],
    a_max: &'a mut [f64],
    xi: &'a mut [Vector3<f64>],
    touching: &'a mut [u32],
    separation: &'a mut [[f64; 4]],
}

impl<'a> Pairs<'a> {
    /// The whole list and its per-pair result arrays, after growing the pass-1 buffers
    /// to its length if needed.
    fn whole(list: &'a mut ContactList, scratch: &'a mut Scratch) -> (Self, PairResults<'a>) {
        let n = list.len();
        if scratch.touching.len() < n {
            scratch.touching.resize(n, 0);
            scratch.separation.resize(n, [0.0; 4]);
        }
        let pairs = Pairs {
            i: &list.i,
            j: &list.j,
            a_max: &mut list.a_max,
            xi: &mut list.xi,
            touching: &mut scratch.touching[..n],
            separation: &mut scratch.separation[..n],
        };
        let results = PairResults {
            force: &mut list.force,
            torque_i: &mut list.torque_i,
            torque_j: &mut list.torque_j,
        };
        (pairs, results)
    }

    fn len(&self) -> usize {
        self.i.len()
    }

    /// The pairs before `mid` and from `mid` on.
    fn split_at(self, mid: usize) -> (Self, Self) {
        let (i, i2) = self.i.split_at(mid);
        let (j, j2) = self.j.split_at(mid);
        let (a_max, a_max2) = self.a_max.split_at_mut(mid);
        let (xi, xi2) = self.xi.split_at_mut(mid);
        let (touching, touching2) = self.touching.split_at_mut(mid);
        let (separation, separation2) = self.separation.split_at_mut(mid);
        (
            Pairs {
                i,
                j,
                a_max,
                xi,
                touching,
                separation,
            },
            Pairs {
                i: i2,
                j: j2,
                a_max: a_max2,
                xi: xi2,
                touching: touching2,
                separation: separation2,
            },
        )
    }
}

/// Where pass 2 puts each touching pair's result.
trait Sink {
    /// Pair `k` (local to the run) of bodies `bi` and `bj`, lane `l` of `r`.
    fn take(&mut self, k: usize, bi: usize, bj: usize, r: &PairForces<F64x4>, l: usize);
}

/// The bodies' force and torque sums: one thread adds each pair as pass 2 finds it.
struct BodySums<'a> {
    force: &'a mut [Vector3<f64>],
    torque: &'a mut [Vector3<f64>],
    rotation: bool,
}

impl BodySums<'_> {
    /// Adds a pair's force on i (j takes −f) and its torques, as `add_pair_results` does.
    #[inline(always)]
    fn add(
        &mut self,
        bi: usize,
        bj: usize,
        f: Vector3<f64>,
        ti: impl Fn() -> Vector3<f64>,
        tj: impl Fn() -> Vector3<f64>,
    ) {
        *at_mut(self.force, bi) += f;
        *at_mut(self.force, bj) -= f;
        if self.rotation {
            *at_mut(self.torque, bi) += ti();
            *at_mut(self.torque, bj) += tj();
        }
    }
}

impl Sink for BodySums<'_> {
    #[inline(always)]
    fn take(&mut self, _: usize, bi: usize, bj: usize, r: &PairForces<F64x4>, l: usize) {
        self.add(
            bi,
            bj,
            r.force.get(l),
            || r.torque_i.get(l),
            || r.torque_j.get(l),
        );
    }
}

/// Per-pair results (the contact list's `force`, `torque_i`, `torque_j`) of one run:
/// several threads store them, and the bodies' sums are taken afterwards in pair order.
struct PairResults<'a> {
    force: &'a mut [Vector3<f64>],
    torque_i: &'a mut [Vector3<f64>],
    torque_j: &'a mut [Vector3<f64>],
}

impl<'a> PairResults<'a> {
    fn split_at(self, mid: usize) -> (Self, Self) {
        let (force, force2) = self.force.split_at_mut(mid);
        let (torque_i, torque_i2) = self.torque_i.split_at_mut(mid);
        let (torque_j, torque_j2) = self.torque_j.split_at_mut(mid);
        (
            PairResults {
                force,
                torque_i,
                torque_j,
            },
            PairResults {
                force: force2,
                torque_i: torque_i2,
                torque_j: torque_j2,
            },
        )
    }
}

impl Sink for PairResults<'_> {
    #[inline(always)]
    fn take(&mut self, k: usize, _: usize, _: usize, r: &PairForces<F64x4>, l: usize) {
        *at_mut(self.force, k) = r.force.get(l);
        *at_mut(self.torque_i, k) = r.torque_i.get(l);
        *at_mut(self.torque_j, k) = r.torque_j.get(l);
    }
}

/// What pass 2 reads and does not write.
#[derive(Clone, Copy)]
struct Context<'a> {
    bodies: &'a Bodies,
    elements: &'a Elements,
    bx: &'a PeriodicBox,
    laws: Laws,
    /// Every body is one sphere (see [`Context::pass2`]).
    spheres: bool,
}

impl Context<'_> {
    /// Pass 1 then pass 2 on the run `p`, each pair's result to `sink`: returns the
    /// number of touching pairs and the largest overlap fraction.
    fn run(&self, p: &mut Pairs, sink: &mut impl Sink) -> ChunkResult {
        let e = self.elements;
        let touching = find_touching(p, &e.position, &e.radius, self.bx);
        let max_overlap = if self.spheres {
            self.pass2::<true>(p, touching, sink)
        } else {
            self.pass2::<false>(p, touching, sink)
        };
        ChunkResult {
            touching,
            max_overlap,
        }
    }

    /// Pass 2 over the first `n` touching pairs of `p`, each result to `sink` in
    /// pair-list order; returns the largest overlap fraction.
    ///
    /// `SPHERES`: every body is one sphere, so element k is body k and its arm is
    /// exactly +0.0 (never updated from its zero offset): the lanes then load neither,
    /// and `arm + n lever` is computed as `0.0 + n lever`, the same bits.
    #[inline(always)]
    fn pass2<const SPHERES: bool>(&self, p: &mut Pairs, n: usize, sink: &mut impl Sink) -> f64 {
        let touching = &p.touching[..n];
        let (el, bodies) = (self.elements, self.bodies);
        let mut max_ov = 0.0_f64;
        for start in (0..touching.len()).step_by(LANES) {
            let count = LANES.min(touching.len() - start);
            // Padding lanes repeat the last pair and are not written back.
            let t: [usize; LANES] = std::array::from_fn(|l| start + l.min(count - 1));
            let k: [usize; LANES] = std::array::from_fn(|l| at(touching, t[l]) as usize);
            let i: [usize; LANES] = std::array::from_fn(|l| at(p.i, k[l]) as usize);
            let j: [usize; LANES] = std::array::from_fn(|l| at(p.j, k[l]) as usize);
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
            let sep: [[f64; 4]; LANES] = std::array::from_fn(|l| at(p.separation, t[l]));
            let d = V3::new(
                F64x4::from_fn(|l| sep[l][0]),
                F64x4::from_fn(|l| sep[l][1]),
                F64x4::from_fn(|l| sep[l][2]),
            );
            let (ri, rj) = (gather(&el.radius, &i), gather(&el.radius, &j));
            let ov = sphere_sphere(d, F64x4::from_fn(|l| sep[l][3]), ri + rj);
            let mut h = History {
                a_max: gather(p.a_max, &k),
                xi: gather3(p.xi, &k),
            };
            let r = self
                .laws
                .pair(&ov, ri, rj, &side(&i, &bi), &side(&j, &bj), &mut h);
            let fraction = overlap_fraction(ov.a, ri, rj);
            for l in 0..count {
                max_ov = max_ov.max(fraction.0[l]);
                *at_mut(p.a_max, k[l]) = h.a_max.0[l];
                *at_mut(p.xi, k[l]) = h.xi.get(l);
                sink.take(k[l], bi[l], bj[l], &r, l);
            }
        }
        max_ov
    }
}

/// One pass-1 block: the minimum-image separations, their squared lengths and which
/// pairs touch for the pairs `k` (padding lanes repeat the last pair): the reference's
/// `separation`, `dot` and `spheres_touch`, on lanes.
#[inline(always)]
fn block_separation(
    p: &Pairs,
    pos: &[Vector3<f64>],
    radius: &[f64],
    bx: &PeriodicBox,
    k: &[usize; LANES],
) -> (V3<F64x4>, F64x4, [bool; LANES]) {
    let i: [usize; LANES] = std::array::from_fn(|l| at(p.i, k[l]) as usize);
    let j: [usize; LANES] = std::array::from_fn(|l| at(p.j, k[l]) as usize);
    let d = bx.lane_separation(gather3(pos, &i), gather3(pos, &j));
    let d2 = d.dot(d);
    let touching = spheres_touch(d2, gather(radius, &i) + gather(radius, &j));
    (d, d2, touching.0)
}

/// Pass 1: separations of every pair of the run, [`LANES`] at a time; the touching ones
/// go to the run's first slots of the pass-1 buffers, the others lose their history (the
/// reference's "apart" branch). The compaction writes every pair and advances only past
/// touching ones (no branch to mispredict). Returns the number of touching pairs.
fn find_touching(p: &mut Pairs, pos: &[Vector3<f64>], radius: &[f64], bx: &PeriodicBox) -> usize {
    let n_pairs = p.len();
    let mut n = 0;
    for start in (0..n_pairs).step_by(LANES) {
        let count = LANES.min(n_pairs - start);
        let k: [usize; LANES] = std::array::from_fn(|l| start + l.min(count - 1));
        let (d, d2, touching) = block_separation(p, pos, radius, bx, &k);
        for l in 0..count {
            *at_mut(p.touching, n) = k[l] as u32;
            *at_mut(p.separation, n) = [d.x.0[l], d.y.0[l], d.z.0[l], d2.0[l]];
            n += touching[l] as usize;
            if !touching[l] && at(p.a_max, k[l]) != 0.0 {
                *at_mut(p.a_max, k[l]) = 0.0;
                *at_mut(p.xi, k[l]) = Vector3::zeros();
            }
        }
    }
    n
}

/// Chunks per thread: enough for the pool to balance uneven chunks.
const CHUNKS_PER_THREAD: usize = 4;
/// Pairs in a chunk at least: below this a chunk costs less than handing it to a thread.
const MIN_CHUNK: usize = 64;

/// Runs `f` on each chunk of `chunk` pairs of `p` (and of `results`), in parallel on the
/// current rayon pool, storing chunk c's result in `out[c]` (`out` has one entry per chunk).
fn for_each_chunk(
    p: Pairs,
    results: PairResults,
    out: &mut [ChunkResult],
    chunk: usize,
    f: &(impl Fn(&mut Pairs, &mut PairResults) -> ChunkResult + Sync),
) {
    if out.len() == 1 {
        let (mut p, mut results) = (p, results);
        out[0] = f(&mut p, &mut results);
        return;
    }
    let half = out.len() / 2;
    let (p1, p2) = p.split_at(half * chunk);
    let (r1, r2) = results.split_at(half * chunk);
    let (o1, o2) = out.split_at_mut(half);
    rayon::join(
        || for_each_chunk(p1, r1, o1, chunk, f),
        || for_each_chunk(p2, r2, o2, chunk, f),
    );
}

impl World {
    /// The fast pair stage: the same history as `pair_forces`. On one thread each pair's
    /// force and torques are added to its bodies as they are found (the per-pair result
    /// arrays of the contact list are not used); on several, chunks of the pair list are
    /// computed in parallel into those arrays, and the bodies' sums are then taken in
    /// pair-list order, the same additions in the same order.
    pub(super) fn pair_forces_fast(&mut self, dt_spring: f64) {
        let cx = Context {
            bodies: &self.bodies,
            elements: &self.elements,
            bx: &self.bx,
            laws: self.laws(dt_spring),
            spheres: self.elements.body.len() == self.bodies.mass.len(),
        };
        let mut sums = BodySums {
            force: &mut self.force,
            torque: &mut self.torque,
            rotation: cx.laws.rotation,
        };
        let list = &mut self.contacts;
        let max_ov = match self.threads.pool() {
            None => {
                let (mut pairs, _) = Pairs::whole(list, &mut self.fast);
                cx.run(&mut pairs, &mut sums).max_overlap
            }
            Some(pool) => {
                let n = list.len();
                let parts = pool.current_num_threads() * CHUNKS_PER_THREAD;
                let chunk = n.div_ceil(parts).next_multiple_of(LANES).max(MIN_CHUNK);
                let chunks = n.div_ceil(chunk).max(1);
                if self.fast.chunks.len() < parts {
                    self.fast.chunks.resize(parts, ChunkResult::default());
                }
                let mut out = std::mem::take(&mut self.fast.chunks);
                let (pairs, results) = Pairs::whole(list, &mut self.fast);
                pool.install(|| {
                    for_each_chunk(pairs, results, &mut out[..chunks], chunk, &|p, r| {
                        cx.run(p, r)
                    })
                });
                // The sums, chunk by chunk in pair-list order.
                let mut max_ov = 0.0_f64;
                for (c, found) in out[..chunks].iter().enumerate() {
                    max_ov = max_ov.max(found.max_overlap);
                    for &t in &self.fast.touching[c * chunk..][..found.touching] {
                        let k = c * chunk + t as usize;
                        let body = |e: u32| cx.elements.body[e as usize] as usize;
                        let (bi, bj) = (body(list.i[k]), body(list.j[k]));
                        sums.add(
                            bi,
                            bj,
                            list.force[k],
                            || list.torque_i[k],
                            || list.torque_j[k],
                        );
                    }
                }
                self.fast.chunks = out;
                max_ov
            }
        };
        self.stats.max_overlap_fraction = self.stats.max_overlap_fraction.max(max_ov);
    }
}
