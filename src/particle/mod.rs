//! Particle state in structure-of-arrays form (seed §§2.2.1, 3.3.1, 5.3).
//!
//! A *body* is a rigid grain (a sphere, a composite of two spheres, or a fixed sphere);
//! an *element* is one contact sphere of a body. Every quantity lives in its own `Vec`
//! indexed by body (or element), so a later SIMD path can stream each array.
//! Positions given here are user coordinates; the engine moves x and y into its
//! exact periodic representation when a [`crate::engine::World`] is built.

use crate::shape::composite::Composite;
use nalgebra::{UnitQuaternion, Vector3};
use thiserror::Error;

/// What a body is; decides how it moves and which pairs are built.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub enum BodyKind {
    /// One sphere; rotation is isotropic (scalar inertia).
    Sphere,
    /// Two spheres rigidly joined (seed §5.2); rotation by Euler's equations.
    Composite,
    /// A sphere that never moves (seed §3.3.1: spheres fixed to the bottom plane).
    Fixed,
}

/// Bad input when adding a particle.
#[derive(Debug, Error, PartialEq)]
pub enum ParticleError {
    #[error("{name} = {value} must be finite and > 0")]
    NotPositive { name: &'static str, value: f64 },
    #[error("{name} must be finite (got {value:?})")]
    NotFinite {
        name: &'static str,
        value: Vector3<f64>,
    },
}

/// One entry per rigid body.
#[derive(Clone, Debug, Default, serde::Serialize, serde::Deserialize)]
pub struct Bodies {
    /// Centre of mass (m).
    pub position: Vec<Vector3<f64>>,
    /// CM velocity (m/s).
    pub velocity: Vec<Vector3<f64>>,
    /// Angular velocity in the space frame (rad/s).
    pub omega: Vec<Vector3<f64>>,
    /// Angular momentum in the space frame (kg m²/s), kept consistent with `omega`.
    pub angular_momentum: Vec<Vector3<f64>>,
    /// Orientation, body → space. Spheres keep the identity (no force depends on it).
    pub orientation: Vec<UnitQuaternion<f64>>,
    /// Mass (kg).
    pub mass: Vec<f64>,
    /// 1/mass, 0 for fixed bodies.
    pub inv_mass: Vec<f64>,
    /// Principal moments of inertia about the CM, body frame (kg m²).
    pub inertia: Vec<Vector3<f64>>,
    pub kind: Vec<BodyKind>,
    /// Index of the first element of this body (elements of a body are contiguous).
    pub first_element: Vec<u32>,
}

/// One entry per contact sphere.
#[derive(Clone, Debug, Default, serde::Serialize, serde::Deserialize)]
pub struct Elements {
    /// Owning body.
    pub body: Vec<u32>,
    /// Radius (m).
    pub radius: Vec<f64>,
    /// Centre relative to the body CM, body frame (m).
    pub offset_body: Vec<Vector3<f64>>,
    /// Centre relative to the body CM, space frame (m); updated each step.
    pub arm: Vec<Vector3<f64>>,
    /// Centre in space (m); updated each step.
    pub position: Vec<Vector3<f64>>,
}

crate::memory::heap_bytes_of_fields!(Bodies: position, velocity, omega, angular_momentum,
    orientation, mass, inv_mass, inertia, kind, first_element);

crate::memory::heap_bytes_of_fields!(Elements: body, radius, offset_body, arm, position);

/// Bodies and their elements, built by the `add_*` methods.
#[derive(Clone, Debug, Default)]
pub struct ParticleSet {
    pub bodies: Bodies,
    pub elements: Elements,
}

fn positive(name: &'static str, value: f64) -> Result<f64, ParticleError> {
    if value.is_finite() && value > 0.0 {
        Ok(value)
    } else {
        Err(ParticleError::NotPositive { name, value })
    }
}

fn finite(name: &'static str, value: Vector3<f64>) -> Result<Vector3<f64>, ParticleError> {
    if value.iter().all(|c| c.is_finite()) {
        Ok(value)
    } else {
        Err(ParticleError::NotFinite { name, value })
    }
}

/// Moment of inertia of a homogeneous sphere, I = (2/5) m r².
pub fn sphere_inertia(mass: f64, radius: f64) -> f64 {
    0.4 * mass * radius * radius
}

/// Mass of a homogeneous sphere, m = (4/3) π r³ ρ. r³ is written as products: `powi`'s
/// rounding is unspecified and may change with the optimisation level (spec/golden.md).
pub fn sphere_mass(radius: f64, density: f64) -> f64 {
    4.0 / 3.0 * std::f64::consts::PI * (radius * radius * radius) * density
}

impl ParticleSet {
    pub fn new() -> Self {
        Self::default()
    }

    /// Number of bodies.
    pub fn len(&self) -> usize {
        self.bodies.mass.len()
    }

    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    #[allow(clippy::too_many_arguments)]
    fn push_body(
        &mut self,
        kind: BodyKind,
        position: Vector3<f64>,
        velocity: Vector3<f64>,
        omega: Vector3<f64>,
        orientation: UnitQuaternion<f64>,
        mass: f64,
        inertia: Vector3<f64>,
        spheres: &[(Vector3<f64>, f64)],
    ) -> usize {
        let b = &mut self.bodies;
        let id = b.mass.len();
        let l_body = inertia.component_mul(&(orientation.inverse() * omega));
        b.position.push(position);
        b.velocity.push(velocity);
        b.omega.push(omega);
        b.angular_momentum.push(orientation * l_body);
        b.orientation.push(orientation);
        b.mass.push(mass);
        b.inv_mass.push(if kind == BodyKind::Fixed {
            0.0
        } else {
            1.0 / mass
        });
        b.inertia.push(inertia);
        b.kind.push(kind);
        b.first_element.push(self.elements.body.len() as u32);
        for &(offset, radius) in spheres {
            let e = &mut self.elements;
            let arm = orientation * offset;
            e.body.push(id as u32);
            e.radius.push(radius);
            e.offset_body.push(offset);
            e.arm.push(arm);
            e.position.push(position + arm);
        }
        id
    }

    /// Adds a free sphere of given radius (m) and density (kg/m³); returns its body index.
    pub fn add_sphere(
        &mut self,
        centre: Vector3<f64>,
        velocity: Vector3<f64>,
        omega: Vector3<f64>,
        radius: f64,
        density: f64,
    ) -> Result<usize, ParticleError> {
        let r = positive("radius", radius)?;
        let m = sphere_mass(r, positive("density", density)?);
        let i = sphere_inertia(m, r);
        Ok(self.push_body(
            BodyKind::Sphere,
            finite("centre", centre)?,
            finite("velocity", velocity)?,
            finite("omega", omega)?,
            UnitQuaternion::identity(),
            m,
            Vector3::repeat(i),
            &[(Vector3::zeros(), r)],
        ))
    }

    /// Adds a sphere that never moves (seed §3.3.1). Its mass is only used for reporting.
    pub fn add_fixed_sphere(
        &mut self,
        centre: Vector3<f64>,
        radius: f64,
        density: f64,
    ) -> Result<usize, ParticleError> {
        let r = positive("radius", radius)?;
        let m = sphere_mass(r, positive("density", density)?);
        let z = Vector3::zeros();
        Ok(self.push_body(
            BodyKind::Fixed,
            finite("centre", centre)?,
            z,
            z,
            UnitQuaternion::identity(),
            m,
            Vector3::repeat(sphere_inertia(m, r)),
            &[(z, r)],
        ))
    }

    /// Adds a composite particle (seed §5.2): two spheres `(offset along body z (m), radius (m))`
    /// measured from the CM, total `mass` (kg) and principal inertia `[I1, I2, I3]` about the
    /// CM (kg m², I3 about body z). Companion spheres never interact (seed §5.3.1).
    #[allow(clippy::too_many_arguments)]
    pub fn add_composite(
        &mut self,
        cm: Vector3<f64>,
        velocity: Vector3<f64>,
        omega: Vector3<f64>,
        orientation: UnitQuaternion<f64>,
        mass: f64,
        inertia: [f64; 3],
        spheres: [(f64, f64); 2],
    ) -> Result<usize, ParticleError> {
        positive("mass", mass)?;
        for (name, v) in ["inertia[0]", "inertia[1]", "inertia[2]"]
            .iter()
            .zip(inertia)
        {
            positive(name, v)?;
        }
        let mut s = [(Vector3::zeros(), 0.0); 2];
        for (k, &(z, r)) in spheres.iter().enumerate() {
            s[k] = (
                finite("sphere offset", Vector3::new(0.0, 0.0, z))?,
                positive("sphere radius", r)?,
            );
        }
        Ok(self.push_body(
            BodyKind::Composite,
            finite("cm", cm)?,
            finite("velocity", velocity)?,
            finite("omega", omega)?,
            orientation,
            mass,
            Vector3::from(inertia),
            &s,
        ))
    }

    /// Adds a composite of shape `c` (seed §5.2) and `density` (kg/m³): mass, inertia about
    /// the CM (eq 5.9) and sphere centres come from the shape module.
    pub fn add_composite_shape(
        &mut self,
        c: &Composite,
        density: f64,
        cm: Vector3<f64>,
        velocity: Vector3<f64>,
        omega: Vector3<f64>,
        orientation: UnitQuaternion<f64>,
    ) -> Result<usize, ParticleError> {
        let [z1, z2] = c.sphere_centres_from_cm();
        self.add_composite(
            cm,
            velocity,
            omega,
            orientation,
            c.mass(positive("density", density)?),
            c.inertia_cm(density),
            [(z1, c.r1), (z2, c.r2)],
        )
    }
}
