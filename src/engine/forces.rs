//! Force stages: element update, pair and plane contact forces (eqs 3.7–3.10), and the
//! fixed-order assembly onto bodies (force through the CM, torque about it, seed §5.3.1).

use super::{Engine, World};
use crate::contact::geometry::{
    overlap_fraction, sphere_plane, sphere_sphere, sphere_touches_plane, spheres_touch,
};
use crate::contact::lane::V3;
use crate::contact::point::{Body, History, Laws};
use crate::particle::BodyKind;
use nalgebra::Vector3;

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

    /// The contact laws of this force evaluation (both engines).
    pub(super) fn laws(&self, dt_spring: f64) -> Laws {
        Laws {
            model: self.config.contact,
            dt: dt_spring,
            rotation: self.config.effects.rotation,
        }
    }

    /// Element `e`'s arm and its body's motion, as a contact of `e` sees them.
    fn body_of(&self, e: usize) -> Body<f64> {
        let b = self.elements.body[e] as usize;
        Body {
            arm: self.elements.arm[e].into(),
            v: self.bodies.velocity[b].into(),
            w: self.bodies.omega[b].into(),
        }
    }

    /// Grain–grain forces for every listed pair (first pass: results into the list).
    fn pair_forces(&mut self, dt_spring: f64) {
        let mut list = std::mem::take(&mut self.contacts);
        let laws = self.laws(dt_spring);
        let mut max_ov = self.stats.max_overlap_fraction;
        for k in 0..list.len() {
            let (i, j) = (list.i[k] as usize, list.j[k] as usize);
            let (pi, pj) = (&self.elements.position[i], &self.elements.position[j]);
            let (ri, rj) = (self.elements.radius[i], self.elements.radius[j]);
            let d = V3::from(self.bx.separation(pi, pj));
            let (d2, reach) = (d.dot(d), ri + rj);
            if !spheres_touch(d2, reach) {
                list.a_max[k] = 0.0;
                list.xi[k] = Vector3::zeros();
                list.force[k] = Vector3::zeros();
                list.torque_i[k] = Vector3::zeros();
                list.torque_j[k] = Vector3::zeros();
                continue;
            }
            let ov = sphere_sphere(d, d2, reach);
            max_ov = max_ov.max(overlap_fraction(ov.a, ri, rj));
            let mut h = History {
                a_max: list.a_max[k],
                xi: list.xi[k].into(),
            };
            let c = laws.pair(&ov, ri, rj, &self.body_of(i), &self.body_of(j), &mut h);
            list.a_max[k] = h.a_max;
            list.xi[k] = h.xi.into();
            list.force[k] = c.force.into();
            list.torque_i[k] = c.torque_i.into();
            list.torque_j[k] = c.torque_j.into();
        }
        self.stats.max_overlap_fraction = max_ov;
        self.contacts = list;
    }

    /// Forces from the smooth plane z = 0 on every moving element touching it.
    fn plane_forces(&mut self, dt_spring: f64) {
        let mut plane = std::mem::take(&mut self.plane);
        let laws = self.laws(dt_spring);
        let mut max_ov = self.stats.max_overlap_fraction;
        for e in 0..self.elements.body.len() {
            let (z, r) = (self.elements.position[e].z, self.elements.radius[e]);
            let moving = self.bodies.kind[self.elements.body[e] as usize] != BodyKind::Fixed;
            if moving && sphere_touches_plane(z, r) {
                let ov = sphere_plane(z, r);
                max_ov = max_ov.max(overlap_fraction(ov.a, r, r));
                let mut h = History {
                    a_max: plane.a_max[e],
                    xi: plane.xi[e].into(),
                };
                let c = laws.plane(&ov, r, &self.body_of(e), &mut h);
                plane.a_max[e] = h.a_max;
                plane.xi[e] = h.xi.into();
                plane.force[e] = c.force.into();
                plane.torque[e] = c.torque.into();
            } else if plane.a_max[e] != 0.0 || plane.force[e] != Vector3::zeros() {
                plane.a_max[e] = 0.0;
                plane.xi[e] = Vector3::zeros();
                plane.force[e] = Vector3::zeros();
                plane.torque[e] = Vector3::zeros();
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
        let effects = self.config.effects;
        let b = &self.bodies;
        for k in 0..b.mass.len() {
            self.force[k] = effects.gravity.map_or(Vector3::zeros(), |g| g * b.mass[k]);
        }
        if effects.rotation {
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
