//! The fast engine's contact stages (spec/fast-path.md): the reference's arithmetic,
//! reorganised so that the same numbers come out sooner.
//!
//! - **Two passes over the candidate pairs.** Pass 1 computes every pair's
//!   minimum-image separation and keeps the touching ones (eq 3.7: a = r_i + r_j − |d| > 0)
//!   in a compact list; a pair that stopped touching has its history cleared as in the
//!   reference. Pass 2 runs the contact laws on the touching pairs only and adds each
//!   result to its two bodies at once.
//! - **Lanes.** Both passes take [`LANES`] pairs at a time and evaluate eqs 3.7–3.10
//!   without branches: every lane does the reference's IEEE operations in the
//!   reference's order (no FMA, no reassociation), and each branch of the reference
//!   becomes a select, which the compiler turns into SIMD (IEEE +, −, ×, ÷ and √ are
//!   correctly rounded at any vector width, so the bits are those of the scalar code).
//! - **Assembly over touching pairs.** Each body still receives gravity, then its pair
//!   results in pair-list order, then the plane results in element order, as in the
//!   reference (`forces.rs`: `start_sums`, this stage, `add_plane_results`). Skipping a
//!   non-touching pair skips adding +0.0, which changes nothing unless the running sum
//!   is −0.0; the plane stage, added for every element as in the reference, turns such
//!   a −0.0 into +0.0 in both engines (spec/fast-path.md).
//!
//! The result is bit-identical to the reference (`tests/engine_fast.rs`).

use super::World;
use crate::contact::list::ContactList;
use crate::contact::normal::WaltonBraun;
use crate::contact::periodic::PeriodicBox;
use crate::contact::tangential::TangentialSpring;
use crate::particle::{Bodies, Elements};
use nalgebra::Vector3;

/// Which implementation steps a world. Both give the same bits.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Engine {
    /// The readable engine: one loop per stage (`engine/forces.rs`).
    Reference,
    /// Two-pass contacts on lanes (this module).
    #[default]
    Fast,
}

/// Pairs evaluated together in each pass.
pub const LANES: usize = 4;
type L = [f64; LANES];

/// Pass-1 results kept for pass 2: the touching pairs and their separations, in the
/// first `count` slots (the buffers keep the length of the largest pair list seen).
#[derive(Clone, Debug, Default)]
pub(super) struct Scratch {
    touching: Vec<u32>,
    separation: Vec<[f64; 4]>,
    count: usize,
}

crate::memory::heap_bytes_of_fields!(Scratch: touching, separation);

/// Three lanes of vectors.
#[derive(Clone, Copy, Default)]
struct V3 {
    x: L,
    y: L,
    z: L,
}

#[inline(always)]
fn lanes(f: impl FnMut(usize) -> f64) -> L {
    std::array::from_fn(f)
}

#[inline(always)]
fn zip(a: &L, b: &L, f: impl Fn(f64, f64) -> f64) -> L {
    lanes(|l| f(a[l], b[l]))
}

#[inline(always)]
fn select(m: &[bool; LANES], a: &L, b: &L) -> L {
    lanes(|l| if m[l] { a[l] } else { b[l] })
}

impl V3 {
    #[inline(always)]
    fn map(self, o: V3, f: impl Fn(f64, f64) -> f64 + Copy) -> V3 {
        V3 {
            x: zip(&self.x, &o.x, f),
            y: zip(&self.y, &o.y, f),
            z: zip(&self.z, &o.z, f),
        }
    }
    #[inline(always)]
    fn add(self, o: V3) -> V3 {
        self.map(o, |a, b| a + b)
    }
    #[inline(always)]
    fn sub(self, o: V3) -> V3 {
        self.map(o, |a, b| a - b)
    }
    /// Each component times the lane's scalar (nalgebra's `v * s`).
    #[inline(always)]
    fn scale(self, s: &L) -> V3 {
        V3 {
            x: zip(&self.x, s, |a, b| a * b),
            y: zip(&self.y, s, |a, b| a * b),
            z: zip(&self.z, s, |a, b| a * b),
        }
    }
    /// Each component divided by the lane's scalar (nalgebra's `v / s`).
    #[inline(always)]
    fn div(self, s: &L) -> V3 {
        V3 {
            x: zip(&self.x, s, |a, b| a / b),
            y: zip(&self.y, s, |a, b| a / b),
            z: zip(&self.z, s, |a, b| a / b),
        }
    }
    /// (x x' + y y') + z z', nalgebra's order for a 3-vector.
    #[inline(always)]
    fn dot(&self, o: &V3) -> L {
        lanes(|l| self.x[l] * o.x[l] + self.y[l] * o.y[l] + self.z[l] * o.z[l])
    }
    /// nalgebra's cross product, component by component.
    #[inline(always)]
    fn cross(&self, b: &V3) -> V3 {
        V3 {
            x: lanes(|l| self.y[l] * b.z[l] - self.z[l] * b.y[l]),
            y: lanes(|l| self.z[l] * b.x[l] - self.x[l] * b.z[l]),
            z: lanes(|l| self.x[l] * b.y[l] - self.y[l] * b.x[l]),
        }
    }
    #[inline(always)]
    fn select(m: &[bool; LANES], a: &V3, b: &V3) -> V3 {
        V3 {
            x: select(m, &a.x, &b.x),
            y: select(m, &a.y, &b.y),
            z: select(m, &a.z, &b.z),
        }
    }
    #[inline(always)]
    fn get(&self, l: usize) -> Vector3<f64> {
        Vector3::new(self.x[l], self.y[l], self.z[l])
    }
}

/// One block of touching pairs, gathered.
#[derive(Default)]
struct Block {
    d: V3,
    d2: L,
    ri: L,
    rj: L,
    a_max: L,
    xi: V3,
    arm_i: V3,
    arm_j: V3,
    v_i: V3,
    w_i: V3,
    v_j: V3,
    w_j: V3,
}

/// What eqs 3.7–3.10 give for one block.
struct Results {
    a_max: L,
    xi: V3,
    force: V3,
    torque_i: V3,
    torque_j: V3,
    overlap_fraction: L,
}

/// The contact laws and time step, as the lanes use them.
#[derive(Clone, Copy)]
struct Laws {
    normal: WaltonBraun,
    tangential: TangentialSpring,
    dt: f64,
    rotation: bool,
}

/// Eqs 3.7–3.10 for one block: `pair_forces` and `contact_force` of the reference,
/// with `sphere_sphere`, `walton_braun_force` and `tangential_force` inlined.
#[inline(always)]
fn contact_laws(b: &Block, law: &Laws) -> Results {
    let (k1, k2, k3) = (law.normal.k1, law.normal.k2, law.normal.k3);
    let (kt, mu) = (law.tangential.kt, law.tangential.mu);
    let reach = zip(&b.ri, &b.rj, |a, c| a + c);
    let dist = lanes(|l| b.d2[l].sqrt());
    let a = zip(&reach, &dist, |r, d| r - d);
    let n = b.d.div(&dist);
    let overlap_fraction = lanes(|l| a[l] / (2.0 * b.ri[l].min(b.rj[l])));
    // Eqs 3.7–3.8 (walton_braun_force).
    let loading = lanes_bool(|l| a[l] >= b.a_max[l]);
    let a0 = lanes(|l| b.a_max[l] * (1.0 - k1 / k2));
    let unload = lanes(|l| {
        let f = k2 * (a[l] - a0[l]);
        let f = if k3 > 0.0 { f.max(k3 * a[l]) } else { f };
        f.max(0.0)
    });
    let f_n = select(&loading, &lanes(|l| k1 * a[l]), &unload);
    let a_max = select(&loading, &a, &b.a_max);
    // Contact-point velocities (contact_force).
    let half_a = lanes(|l| 0.5 * a[l]);
    let arm_j = b.arm_j.sub(n.scale(&zip(&b.rj, &half_a, |r, h| r - h)));
    let v_other = b.v_j.add(b.w_j.cross(&arm_j));
    let arm_i = b.arm_i.add(n.scale(&zip(&b.ri, &half_a, |r, h| r - h)));
    let v_i = b.v_i.add(b.w_i.cross(&arm_i));
    let v_rel = v_i.sub(v_other);
    let v_t = v_rel.sub(n.scale(&n.dot(&v_rel)));
    // Eq 3.10 (tangential_force).
    let len2 = b.xi.dot(&b.xi);
    let proj = b.xi.sub(n.scale(&n.dot(&b.xi)));
    let p2 = proj.dot(&proj);
    let rotated = V3::select(
        &lanes_bool(|l| p2[l] > 0.0),
        &proj.scale(&lanes(|l| (len2[l] / p2[l]).sqrt())),
        &V3::default(),
    );
    let xi = V3::select(&lanes_bool(|l| len2[l] > 0.0), &rotated, &b.xi);
    let xi = xi.add(v_t.scale(&[law.dt; LANES]));
    let trial = xi.scale(&[-kt; LANES]);
    let cap = lanes(|l| mu * f_n[l]);
    let f2 = trial.dot(&trial);
    let slip = lanes_bool(|l| f2[l] > cap[l] * cap[l]);
    // Sliding is rare in a bed: its square root and divisions only when a lane slides.
    let (f_t, xi) = if slip.iter().any(|&s| s) {
        let capped = trial.scale(&lanes(|l| cap[l] / f2[l].sqrt()));
        (
            V3::select(&slip, &capped, &trial),
            V3::select(&slip, &capped.div(&[-kt; LANES]), &xi),
        )
    } else {
        (trial, xi)
    };
    let force = f_t.sub(n.scale(&f_n));
    let (torque_i, torque_j) = if law.rotation {
        let tj = arm_j.cross(&force);
        (
            arm_i.cross(&force),
            V3 {
                x: lanes(|l| -tj.x[l]),
                y: lanes(|l| -tj.y[l]),
                z: lanes(|l| -tj.z[l]),
            },
        )
    } else {
        (V3::default(), V3::default())
    };
    Results {
        a_max,
        xi,
        force,
        torque_i,
        torque_j,
        overlap_fraction,
    }
}

#[inline(always)]
fn lanes_bool(f: impl FnMut(usize) -> bool) -> [bool; LANES] {
    std::array::from_fn(f)
}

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
fn gather3(v: &[Vector3<f64>], idx: &[usize; LANES]) -> V3 {
    let g: [Vector3<f64>; LANES] = std::array::from_fn(|l| at(v, idx[l]));
    V3 {
        x: lanes(|l| g[l].x),
        y: lanes(|l| g[l].y),
        z: lanes(|l| g[l].z),
    }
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
            let arm = |e: &[usize; LANES]| {
                if SPHERES {
                    V3::default()
                } else {
                    gather3(&el.arm, e)
                }
            };
            let sep: [[f64; 4]; LANES] =
                std::array::from_fn(|l| at(&self.scratch.separation, t[l]));
            let blk = Block {
                d: V3 {
                    x: lanes(|l| sep[l][0]),
                    y: lanes(|l| sep[l][1]),
                    z: lanes(|l| sep[l][2]),
                },
                d2: lanes(|l| sep[l][3]),
                ri: lanes(|l| at(&el.radius, i[l])),
                rj: lanes(|l| at(&el.radius, j[l])),
                a_max: lanes(|l| at(&list.a_max, k[l])),
                xi: gather3(&list.xi, &k),
                arm_i: arm(&i),
                arm_j: arm(&j),
                v_i: gather3(&bodies.velocity, &bi),
                w_i: gather3(&bodies.omega, &bi),
                v_j: gather3(&bodies.velocity, &bj),
                w_j: gather3(&bodies.omega, &bj),
            };
            let r = contact_laws(&blk, &self.laws);
            for l in 0..count {
                max_ov = max_ov.max(r.overlap_fraction[l]);
                *at_mut(&mut list.a_max, k[l]) = r.a_max[l];
                *at_mut(&mut list.xi, k[l]) = r.xi.get(l);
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

/// Minimum image of lane values (`PeriodicAxis::min_image`, same operations).
#[inline(always)]
fn min_image(d: &L, length: f64) -> L {
    let half = 0.5 * length;
    lanes(|l| {
        if d[l] > half {
            d[l] - length
        } else if d[l] < -half {
            d[l] + length
        } else {
            d[l]
        }
    })
}

/// One pass-1 block: the minimum-image separations, their squared lengths and which
/// pairs touch (eq 3.7: d² < (r_i + r_j)², d ≠ 0) for the pairs `k` (padding lanes repeat
/// the last pair). The reference's `separation`, `norm_squared` and `sphere_sphere`
/// test, lane by lane.
#[inline(always)]
fn block_separation(
    list: &ContactList,
    pos: &[Vector3<f64>],
    radius: &[f64],
    bx: &PeriodicBox,
    k: &[usize; LANES],
) -> (V3, L, [bool; LANES]) {
    let i: [usize; LANES] = std::array::from_fn(|l| at(&list.i, k[l]) as usize);
    let j: [usize; LANES] = std::array::from_fn(|l| at(&list.j, k[l]) as usize);
    let (pi, pj) = (gather3(pos, &i), gather3(pos, &j));
    let d = V3 {
        x: min_image(&zip(&pj.x, &pi.x, |b, a| b - a), bx.x.length),
        y: min_image(&zip(&pj.y, &pi.y, |b, a| b - a), bx.y.length),
        z: zip(&pj.z, &pi.z, |b, a| b - a),
    };
    let reach = lanes(|l| at(radius, i[l]) + at(radius, j[l]));
    let d2 = d.dot(&d);
    // Written as `sphere_sphere`'s test, so a NaN (a state already lost) also agrees.
    #[allow(clippy::neg_cmp_op_on_partial_ord)]
    let touching = lanes_bool(|l| !(d2[l] >= reach[l] * reach[l]) && d2[l] != 0.0);
    (d, d2, touching)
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
            *at_mut(&mut scratch.separation, n) = [d.x[l], d.y[l], d.z[l], d2[l]];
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
            laws: Laws {
                normal: self.config.contact.normal,
                tangential: self.config.contact.tangential,
                dt: dt_spring,
                rotation: self.config.effects.rotation,
            },
        };
        let spheres = self.elements.body.len() == self.bodies.mass.len();
        let max_ov = stage.run_any(spheres);
        self.stats.max_overlap_fraction = self.stats.max_overlap_fraction.max(max_ov);
    }
}
