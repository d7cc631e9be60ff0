//! Time integration: velocity Verlet and a Gear predictor–corrector (seed §§2.2.1, 5.3.2).
//!
//! Velocity Verlet (kick–drift–force–kick) is second order; composites rotate by the
//! rigid-body recipe L += τ dt/2, free rotation, forces, L += τ dt/2 (rigid_body docs).
//! Gear: the 5-value corrector for 2nd-order ODEs on translation (Allen & Tildesley
//! 1987, §3.2 and app. E, coefficients for velocity-dependent forces) and the 4-value
//! corrector for 1st-order ODEs on angular velocity (space frame for spheres, body frame
//! by Euler's equations for composites) and on the quaternion.

use super::{External, World};
use crate::particle::{Bodies, BodyKind};
use crate::rigid_body::{angular_velocity_space, euler_rhs, free_rotation_step, quaternion_rate};
use nalgebra::{Quaternion, UnitQuaternion, Vector3};
use std::ops::{Add, Mul};

/// Which integrator a world uses.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Stepper {
    /// Velocity Verlet, second order, symplectic.
    VelocityVerlet,
    /// Gear predictor–corrector (5-value translation, 4-value rotation).
    Gear,
}

/// What a half kick reads, the same for every body (`World::kick`).
struct Kick<'a> {
    half_dt: f64,
    rotation: bool,
    external: Option<&'a External>,
    force: &'a [Vector3<f64>],
    torque: &'a [Vector3<f64>],
    orientation: &'a [UnitQuaternion<f64>],
    mass: &'a [f64],
    inv_mass: &'a [f64],
    inertia: &'a [Vector3<f64>],
    kind: &'a [BodyKind],
}

impl Kick<'_> {
    /// Kicks the bodies `start..start + v.len()`, whose v, L and ω are `v`, `l` and `w`.
    /// Every array is cut to that range first, so the loop indexes without bounds checks.
    fn bodies(
        &self,
        start: usize,
        v: &mut [Vector3<f64>],
        l: &mut [Vector3<f64>],
        w: &mut [Vector3<f64>],
    ) {
        let n = v.len();
        let range = start..start + n;
        let (l, w) = (&mut l[..n], &mut w[..n]);
        let (force, torque, kind) = (
            &self.force[range.clone()],
            &self.torque[range.clone()],
            &self.kind[range.clone()],
        );
        let (mass, inv_mass) = (&self.mass[range.clone()], &self.inv_mass[range.clone()]);
        let (orientation, inertia) = (&self.orientation[range.clone()], &self.inertia[range]);
        for i in 0..n {
            if kind[i] == BodyKind::Fixed {
                continue;
            }
            let k = start + i;
            let (f, inv_m) = translational_drive(self.external, k, force[i], mass[i], inv_mass[i]);
            v[i] += f * (inv_m * self.half_dt);
            if !self.rotation {
                continue;
            }
            l[i] += rotational_drive(self.external, k, torque[i]) * self.half_dt;
            w[i] = match kind[i] {
                BodyKind::Composite => angular_velocity_space(&orientation[i], &l[i], &inertia[i]),
                _ => l[i] / inertia[i].x,
            };
        }
    }
}

/// Bodies in a task at least when a kick runs on several threads.
const BODIES_PER_TASK: usize = 32;

/// Gear corrector, 2nd-order ODE, 5 values, velocity-dependent forces (Allen & Tildesley).
const GEAR5: [f64; 5] = [3.0 / 16.0, 251.0 / 360.0, 1.0, 11.0 / 18.0, 1.0 / 6.0];
/// Gear corrector, 1st-order ODE, 4 values.
const GEAR4: [f64; 4] = [3.0 / 8.0, 1.0, 3.0 / 4.0, 1.0 / 6.0];

/// Force and inverse mass that drive body k's translation: F/m for the plain engine;
/// (F + F_ext)/(m + m_added) with an external force (eq 3.12, added mass implicit).
#[inline(always)]
fn translational_drive(
    external: Option<&External>,
    k: usize,
    force: Vector3<f64>,
    mass: f64,
    inv_mass: f64,
) -> (Vector3<f64>, f64) {
    match external {
        None => (force, inv_mass),
        Some(x) => (force + x.force[k], 1.0 / (mass + x.added_mass[k])),
    }
}

/// Torque that drives body k's rotation: the contact torque, plus the external torque
/// when one was enabled (`World::enable_external_torque`).
#[inline(always)]
fn rotational_drive(external: Option<&External>, k: usize, torque: Vector3<f64>) -> Vector3<f64> {
    match external {
        Some(x) if !x.torque.is_empty() => torque + x.torque[k],
        _ => torque,
    }
}

/// Taylor (Pascal-triangle) prediction of the scaled derivatives r_k = x^(k) dt^k / k!.
fn predict<T: Copy + Add<Output = T>>(r: &mut [T]) {
    let n = r.len();
    for j in 1..n {
        for k in (j..n).rev() {
            r[k - 1] = r[k - 1] + r[k];
        }
    }
}

/// Gear correction r_k += c_k Δ.
fn correct<T: Copy + Add<Output = T> + Mul<f64, Output = T>>(r: &mut [T], delta: T, c: &[f64]) {
    for (x, &ck) in r.iter_mut().zip(c) {
        *x = *x + delta * ck;
    }
}

/// Nordsieck vectors of the Gear stepper, one set per body.
/// `trans[k][0]` is reset to 0 each step and accumulates the position *increment*, which
/// is then added to the stored position in one operation: shifting a body by a multiple of
/// the box grid then commutes with the step (spec/boundaries.md). `rot[k][0]` is ω (space
/// frame for spheres, body frame for composites) and `quat[k][0]` the orientation.
#[derive(Clone, Debug, serde::Serialize, serde::Deserialize)]
pub(super) struct GearState {
    trans: Vec<[Vector3<f64>; 5]>,
    rot: Vec<[Vector3<f64>; 4]>,
    quat: Vec<[Quaternion<f64>; 4]>,
}

crate::memory::heap_bytes_of_fields!(GearState: trans, rot, quat);

impl GearState {
    /// Starts from the current state and forces; higher derivatives zero.
    pub(super) fn new(w: &World) -> Self {
        let dt = w.config.dt;
        let b = &w.bodies;
        let z = Vector3::zeros();
        let zq = Quaternion::new(0.0, 0.0, 0.0, 0.0);
        let n = b.mass.len();
        let mut s = Self {
            trans: Vec::with_capacity(n),
            rot: Vec::with_capacity(n),
            quat: Vec::with_capacity(n),
        };
        for k in 0..n {
            let acc = w.force[k] * (b.inv_mass[k] * 0.5 * dt * dt);
            s.trans.push([z, b.velocity[k] * dt, acc, z, z]);
            let q = b.orientation[k];
            let (w0, rate) = w.rotation_rate(k, &q);
            s.rot.push([w0, rate * dt, z, z]);
            let q_rate = quaternion_rate(&q, &w0);
            s.quat.push([*q.quaternion(), q_rate * dt, zq, zq]);
        }
        s
    }
}

impl World {
    /// The vector Gear integrates for body k's rotation (ω in the space frame for a sphere,
    /// in the body frame for a composite) and its rate: τ/I, or Euler's equations.
    fn rotation_rate(&self, k: usize, q: &UnitQuaternion<f64>) -> (Vector3<f64>, Vector3<f64>) {
        let b = &self.bodies;
        let torque = rotational_drive(self.external.as_ref(), k, self.torque[k]);
        if b.kind[k] == BodyKind::Composite {
            let wb = q.inverse() * b.omega[k];
            let tb = q.inverse() * torque;
            (wb, euler_rhs(&wb, &tb, &b.inertia[k]))
        } else {
            (b.omega[k], torque / b.inertia[k].x)
        }
    }

    fn rotating(&self, k: usize) -> bool {
        self.config.effects.rotation && self.bodies.kind[k] != BodyKind::Fixed
    }

    /// Half kick: v += F/m dt/2 (see `translational_drive`); L += τ dt/2 (ω follows from L;
    /// τ of `rotational_drive`). Each body's kick reads and writes only that body, so on
    /// several threads (`World::set_threads`) the bodies are split among them in chunks,
    /// each kicked by the same [`Kick::bodies`] as the whole on one thread.
    fn kick(&mut self, half_dt: f64) {
        let Bodies {
            velocity,
            omega,
            angular_momentum,
            orientation,
            mass,
            inv_mass,
            inertia,
            kind,
            ..
        } = &mut self.bodies;
        let kick = Kick {
            half_dt,
            rotation: self.config.effects.rotation,
            external: self.external.as_ref(),
            force: &self.force,
            torque: &self.torque,
            orientation,
            mass,
            inv_mass,
            inertia,
            kind,
        };
        match self.threads.pool() {
            None => kick.bodies(0, velocity, angular_momentum, omega),
            Some(pool) => pool.install(|| {
                use rayon::prelude::*;
                let chunk = BODIES_PER_TASK;
                velocity
                    .par_chunks_mut(chunk)
                    .zip(angular_momentum.par_chunks_mut(chunk))
                    .zip(omega.par_chunks_mut(chunk))
                    .enumerate()
                    .for_each(|(j, ((v, l), w))| kick.bodies(j * chunk, v, l, w))
            }),
        }
    }

    /// Drift: X += v dt (wrapped); composites rotate freely under constant L.
    fn drift(&mut self, dt: f64) {
        let rotation = self.config.effects.rotation;
        let b = &mut self.bodies;
        for k in 0..b.mass.len() {
            if b.kind[k] == BodyKind::Fixed {
                continue;
            }
            b.position[k] += b.velocity[k] * dt;
            self.bx.wrap(&mut b.position[k]);
            if rotation && b.kind[k] == BodyKind::Composite {
                free_rotation_step(
                    &mut b.orientation[k],
                    &b.angular_momentum[k],
                    &b.inertia[k],
                    dt,
                );
                b.omega[k] = angular_velocity_space(
                    &b.orientation[k],
                    &b.angular_momentum[k],
                    &b.inertia[k],
                );
            }
        }
    }

    pub(super) fn verlet_step(&mut self) {
        let dt = self.config.dt;
        self.kick(0.5 * dt);
        self.drift(dt);
        self.compute_forces(dt);
        self.kick(0.5 * dt);
    }

    pub(super) fn gear_step(&mut self) {
        let dt = self.config.dt;
        let mut g = self
            .gear
            .take()
            .expect("Gear state exists for the Gear stepper");
        let n = self.len();
        for k in 0..n {
            if self.bodies.kind[k] == BodyKind::Fixed {
                continue;
            }
            let t = &mut g.trans[k];
            t[0] = Vector3::zeros();
            predict(t);
            self.move_by(k, t[0], t[1] * (1.0 / dt));
            if self.rotating(k) {
                predict(&mut g.rot[k]);
                if self.bodies.kind[k] == BodyKind::Composite {
                    predict(&mut g.quat[k]);
                }
                self.set_rotation(k, &mut g);
            }
        }
        self.compute_forces(dt);
        for k in 0..n {
            if self.bodies.kind[k] == BodyKind::Fixed {
                continue;
            }
            let t = &mut g.trans[k];
            t[0] = Vector3::zeros();
            let b = &self.bodies;
            let (f, inv_m) = translational_drive(
                self.external.as_ref(),
                k,
                self.force[k],
                b.mass[k],
                b.inv_mass[k],
            );
            let delta = f * (inv_m * 0.5 * dt * dt) - t[2];
            correct(t, delta, &GEAR5);
            self.move_by(k, t[0], t[1] * (1.0 / dt));
            if self.rotating(k) {
                let q = self.bodies.orientation[k];
                let (wb, rate) = self.rotation_rate(k, &q);
                let r = &mut g.rot[k];
                let delta = rate * dt - r[1];
                correct(r, delta, &GEAR4);
                if self.bodies.kind[k] == BodyKind::Composite {
                    let qd = &mut g.quat[k];
                    let delta = quaternion_rate(&q, &wb) * dt - qd[1];
                    correct(qd, delta, &GEAR4);
                }
                self.set_rotation(k, &mut g);
            }
        }
        self.gear = Some(g);
    }

    /// Adds the increment `dx` to body k's position (one addition, then the wrap) and sets v.
    fn move_by(&mut self, k: usize, dx: Vector3<f64>, v: Vector3<f64>) {
        let b = &mut self.bodies;
        b.position[k] += dx;
        self.bx.wrap(&mut b.position[k]);
        b.velocity[k] = v;
    }

    /// Copies the Gear rotation values into the body state (normalising the quaternion,
    /// and storing it back) and refreshes ω (space) and L.
    fn set_rotation(&mut self, k: usize, g: &mut GearState) {
        let b = &mut self.bodies;
        let inertia = b.inertia[k];
        let w = g.rot[k][0];
        if b.kind[k] == BodyKind::Composite {
            let q = UnitQuaternion::new_normalize(g.quat[k][0]);
            g.quat[k][0] = *q.quaternion();
            b.orientation[k] = q;
            b.omega[k] = q * w;
            b.angular_momentum[k] = q * w.component_mul(&inertia);
        } else {
            b.omega[k] = w;
            b.angular_momentum[k] = w * inertia.x;
        }
    }
}
