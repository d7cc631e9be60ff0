//! The contact point (seed §3.2.1, eq 3.10; §5.3.1 for composites): where a contact's
//! force acts, how fast the two surfaces move there, and the force and torques of one
//! contact from the normal law (eqs 3.7–3.8) and the tangential law (eq 3.10).
//!
//! The point sits at r_i − a/2 from centre i along n and at r_j − a/2 from centre j, so
//! the two lever arms meet and the pair's torques balance; on the plane it lies on the
//! plane (lever r − a). The velocity of i's point relative to the other surface is
//! v_rel = (v_i + ω_i × ρ_i) − (v_j + ω_j × ρ_j), ρ the arm from the body's CM to the
//! point; its tangential part v_t = v_rel − n (n·v_rel) stretches the spring. The force
//! on i is F = F_t − F_n n (j receives −F), with torques ρ_i × F and ρ_j × (−F).
//! Written over [`Lane`]s, as the laws are (`lane.rs`).

use super::geometry::Overlap;
use super::lane::{Lane, V3};
use super::normal::walton_braun_force;
use super::tangential::tangential_force;
use super::ContactModel;

/// The body an element belongs to, as one of its contacts sees it.
#[derive(Clone, Copy, Debug)]
pub struct Body<L> {
    /// Element centre from the body's CM (m), in space axes: zero for a sphere.
    pub arm: V3<L>,
    /// CM velocity (m/s).
    pub v: V3<L>,
    /// Angular velocity (rad/s, space axes).
    pub w: V3<L>,
}

impl<L: Lane> Body<L> {
    /// Velocity (m/s) of the point at `arm` from the CM.
    #[inline(always)]
    fn velocity_at(&self, arm: V3<L>) -> V3<L> {
        self.v + self.w.cross(arm)
    }
}

/// Per-contact history: a_max of eq 3.8 and ξ of eq 3.10.
#[derive(Clone, Copy, Debug)]
pub struct History<L> {
    pub a_max: L,
    pub xi: V3<L>,
}

/// A grain–grain contact's result: the force on element i (N; j receives −force) and the
/// torques about the CMs of i's and j's bodies (N m; zero with rotation off).
#[derive(Clone, Copy, Debug)]
pub struct PairForces<L> {
    pub force: V3<L>,
    pub torque_i: V3<L>,
    pub torque_j: V3<L>,
}

/// A plane contact's result: the force on the element (N) and the torque about its
/// body's CM (N m; zero with rotation off).
#[derive(Clone, Copy, Debug)]
pub struct PlaneForce<L> {
    pub force: V3<L>,
    pub torque: V3<L>,
}

/// What one force evaluation holds fixed for every contact.
#[derive(Clone, Copy, Debug)]
pub struct Laws {
    pub model: ContactModel,
    /// Time over which the tangential springs stretch (s): dt in a step, 0 for the
    /// initial evaluation.
    pub dt: f64,
    /// Whether torques are wanted (`Effects::rotation`).
    pub rotation: bool,
}

impl Laws {
    /// Force on element i at its contact point, `arm_i` from its body's CM, against a
    /// surface moving at `v_other` there.
    #[inline(always)]
    fn force<L: Lane>(
        &self,
        ov: &Overlap<L>,
        arm_i: V3<L>,
        i: &Body<L>,
        v_other: V3<L>,
        h: &mut History<L>,
    ) -> V3<L> {
        let f_n = walton_braun_force(&self.model.normal, ov.a, &mut h.a_max);
        let v_rel = i.velocity_at(arm_i) - v_other;
        let v_t = v_rel - ov.n * ov.n.dot(v_rel);
        let f_t = tangential_force(&self.model.tangential, &mut h.xi, ov.n, v_t, self.dt, f_n);
        f_t - ov.n * f_n
    }

    /// The contact of element i (radius `ri`) with element j (radius `rj`) at overlap `ov`.
    #[inline(always)]
    pub fn pair<L: Lane>(
        &self,
        ov: &Overlap<L>,
        ri: L,
        rj: L,
        i: &Body<L>,
        j: &Body<L>,
        h: &mut History<L>,
    ) -> PairForces<L> {
        let half_a = L::splat(0.5) * ov.a;
        let arm_i = i.arm + ov.n * (ri - half_a);
        let arm_j = j.arm - ov.n * (rj - half_a);
        let force = self.force(ov, arm_i, i, j.velocity_at(arm_j), h);
        let (torque_i, torque_j) = if self.rotation {
            (arm_i.cross(force), -arm_j.cross(force))
        } else {
            (V3::zero(), V3::zero())
        };
        PairForces {
            force,
            torque_i,
            torque_j,
        }
    }

    /// The contact of element i (radius `r`) with the fixed plane z = 0 at overlap `ov`.
    #[inline(always)]
    pub fn plane<L: Lane>(
        &self,
        ov: &Overlap<L>,
        r: L,
        i: &Body<L>,
        h: &mut History<L>,
    ) -> PlaneForce<L> {
        let arm_i = i.arm + ov.n * (r - ov.a);
        let force = self.force(ov, arm_i, i, V3::zero(), h);
        let torque = if self.rotation {
            arm_i.cross(force)
        } else {
            V3::zero()
        };
        PlaneForce { force, torque }
    }
}
