//! Force stages: element update, pair and plane contact forces (eqs 3.7–3.10), and the
//! fixed-order assembly onto bodies (force through the CM, torque about it, seed §5.3.1).

use super::{Engine, World};
use crate::contact::geometry::{sphere_plane, sphere_sphere, Overlap};
use crate::contact::normal::walton_braun_force;
use crate::contact::tangential::tangential_force;
use crate::particle::BodyKind;
use nalgebra::Vector3;

/// Contact-point result: force on the element and its lever arm from the body CM.
struct ContactResult {
    force: Vector3<f64>,
    arm_i: Vector3<f64>,
}

impl World {
    /// Runs the force stages. `dt_spring` is the time over which the tangential springs
    /// stretch in this evaluation (dt in a step, 0 for the initial evaluation).
    pub(super) fn compute_forces(&mut self, dt_spring: f64) {
        self.update_elements();
        self.start_sums();
        if self.config.effects.contacts {
            self.refresh_neighbours();
            match self.engine {
                Engine::Reference => {
                    self.pair_forces(dt_spring);
                    self.add_pair_results();
                }
                // Adds each pair's result to its bodies in the same order.
                Engine::Fast => self.pair_forces_fast(dt_spring),
            }
        }
        if self.config.effects.plane {
            self.plane_forces(dt_spring);
            self.add_plane_results();
        }
    }

    /// Element centres from body CM and orientation: x_e = X_b + q·offset.
    fn update_elements(&mut self) {
        let (b, e) = (&self.bodies, &mut self.elements);
        for k in 0..e.body.len() {
            let bi = e.body[k] as usize;
            if b.kind[bi] == BodyKind::Composite {
                e.arm[k] = b.orientation[bi] * e.offset_body[k];
            }
            e.position[k] = b.position[bi] + e.arm[k];
        }
    }

    fn refresh_neighbours(&mut self) {
        let ns = self
            .neighbours
            .as_mut()
            .expect("contacts on implies a search");
        if ns.needs_rebuild(&self.elements.position, &self.bx) {
            ns.build(&self.elements, &self.bodies.kind, &self.bx);
            self.contacts.replace_pairs(&ns.pairs);
        }
    }

    /// Normal + tangential force at one contact of element `e` (body `b`) whose contact
    /// point sits at `lever` along `n` from the element centre; `v_other` is the velocity
    /// of the other surface at the contact point.
    #[inline(always)]
    #[allow(clippy::too_many_arguments)]
    fn contact_force(
        &self,
        e: usize,
        ov: &Overlap,
        lever: f64,
        a_max: &mut f64,
        xi: &mut Vector3<f64>,
        v_other: Vector3<f64>,
        dt_spring: f64,
    ) -> ContactResult {
        let law = &self.config.contact;
        let b = self.elements.body[e] as usize;
        let f_n = walton_braun_force(&law.normal, ov.a, a_max);
        let arm_i = self.elements.arm[e] + ov.n * lever;
        let v_i = self.bodies.velocity[b] + self.bodies.omega[b].cross(&arm_i);
        let v_rel = v_i - v_other;
        let v_t = v_rel - ov.n * ov.n.dot(&v_rel);
        let f_t = tangential_force(&law.tangential, xi, &ov.n, &v_t, dt_spring, f_n);
        ContactResult {
            force: f_t - ov.n * f_n,
            arm_i,
        }
    }

    /// Grain–grain forces for every listed pair (first pass: results into the list).
    fn pair_forces(&mut self, dt_spring: f64) {
        let mut list = std::mem::take(&mut self.contacts);
        let rotation = self.config.effects.rotation;
        let mut max_ov = self.stats.max_overlap_fraction;
        for k in 0..list.len() {
            let (i, j) = (list.i[k] as usize, list.j[k] as usize);
            let (pi, pj) = (&self.elements.position[i], &self.elements.position[j]);
            let (ri, rj) = (self.elements.radius[i], self.elements.radius[j]);
            let Some(ov) = sphere_sphere(&self.bx.separation(pi, pj), ri, rj) else {
                list.a_max[k] = 0.0;
                list.xi[k] = Vector3::zeros();
                list.force[k] = Vector3::zeros();
                list.torque_i[k] = Vector3::zeros();
                list.torque_j[k] = Vector3::zeros();
                continue;
            };
            max_ov = max_ov.max(ov.a / (2.0 * ri.min(rj)));
            let bj = self.elements.body[j] as usize;
            let arm_j = self.elements.arm[j] - ov.n * (rj - 0.5 * ov.a);
            let (vj, wj) = (self.bodies.velocity[bj], self.bodies.omega[bj]);
            let c = self.contact_force(
                i,
                &ov,
                ri - 0.5 * ov.a,
                &mut list.a_max[k],
                &mut list.xi[k],
                vj + wj.cross(&arm_j),
                dt_spring,
            );
            list.force[k] = c.force;
            if rotation {
                list.torque_i[k] = c.arm_i.cross(&c.force);
                list.torque_j[k] = -arm_j.cross(&c.force);
            }
        }
        self.stats.max_overlap_fraction = max_ov;
        self.contacts = list;
    }

    /// Forces from the smooth plane z = 0 on every moving element touching it.
    fn plane_forces(&mut self, dt_spring: f64) {
        let mut plane = std::mem::take(&mut self.plane);
        let rotation = self.config.effects.rotation;
        let mut max_ov = self.stats.max_overlap_fraction;
        for e in 0..self.elements.body.len() {
            let r = self.elements.radius[e];
            let moving = self.bodies.kind[self.elements.body[e] as usize] != BodyKind::Fixed;
            match sphere_plane(self.elements.position[e].z, r).filter(|_| moving) {
                Some(ov) => {
                    max_ov = max_ov.max(ov.a / (2.0 * r));
                    let c = self.contact_force(
                        e,
                        &ov,
                        r - ov.a,
                        &mut plane.a_max[e],
                        &mut plane.xi[e],
                        Vector3::zeros(),
                        dt_spring,
                    );
                    plane.force[e] = c.force;
                    if rotation {
                        plane.torque[e] = c.arm_i.cross(&c.force);
                    }
                }
                None if plane.a_max[e] != 0.0 || plane.force[e] != Vector3::zeros() => {
                    plane.a_max[e] = 0.0;
                    plane.xi[e] = Vector3::zeros();
                    plane.force[e] = Vector3::zeros();
                    plane.torque[e] = Vector3::zeros();
                }
                None => {}
            }
        }
        self.stats.max_overlap_fraction = max_ov;
        self.plane = plane;
    }

    /// Assembly, second pass (with `add_pair_results` and `add_plane_results`): each
    /// body's sum starts from gravity, then takes the pair results in list order, then
    /// the plane results in element order. A fixed order makes the sum reproducible bit
    /// for bit.
    fn start_sums(&mut self) {
        let fx = self.config.effects;
        let b = &self.bodies;
        for k in 0..b.mass.len() {
            self.force[k] = fx.gravity.map_or(Vector3::zeros(), |g| g * b.mass[k]);
        }
        if fx.rotation {
            self.torque.iter_mut().for_each(|t| *t = Vector3::zeros());
        }
    }

    fn add_pair_results(&mut self) {
        let rotation = self.config.effects.rotation;
        let (l, body) = (&self.contacts, &self.elements.body);
        for k in 0..l.len() {
            let bi = body[l.i[k] as usize] as usize;
            let bj = body[l.j[k] as usize] as usize;
            self.force[bi] += l.force[k];
            self.force[bj] -= l.force[k];
            if rotation {
                self.torque[bi] += l.torque_i[k];
                self.torque[bj] += l.torque_j[k];
            }
        }
    }

    fn add_plane_results(&mut self) {
        let rotation = self.config.effects.rotation;
        for (e, f) in self.plane.force.iter().enumerate() {
            let bi = self.elements.body[e] as usize;
            self.force[bi] += f;
            if rotation {
                self.torque[bi] += self.plane.torque[e];
            }
        }
    }
}
