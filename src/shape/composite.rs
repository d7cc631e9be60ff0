//! Composite particle: two overlapping spheres R1 ≥ R2 (seed §5.2, eqs 5.1–5.9,
//! §5.4 sphericity). Spec and derivation checks: `spec/shape-composite.md`.
//!
//! Body frame (seed Fig. 5.1): origin at the centre of the circle where the two
//! sphere surfaces intersect, z axis from the centre of sphere 1 towards the centre
//! of sphere 2. Sphere i has its centre at z = −Ri cos γi, and the particle is
//! (ball 1 ∩ z ≤ 0) ∪ (ball 2 ∩ z ≥ 0), the intersection circle having radius
//! R1 sin γ1 = R2 sin γ2.

use crate::validate::OutOfRange;
use std::f64::consts::PI;

/// Composite particle. Build it with [`Composite::new`], which enforces the
/// invariants R1 > 0, 0 < R2 ≤ R1, γ2 ∈ [0, π], γ1 = asin((R2/R1) sin γ2) ∈ [0, π/2].
/// Lengths in m, angles in rad.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Composite {
    pub r1: f64,
    pub r2: f64,
    pub gamma1: f64,
    pub gamma2: f64,
}

/// The part of a ball of radius `r` on the far side of a cutting plane, whose rim
/// subtends the half-angle γ at the ball's centre: the region z ≥ 0 of a ball centred
/// at z = −r cos γ. Sphere 2's part is the cap (R2, γ2); sphere 1's part is the mirror
/// image z → −z of the cap (R1, π − γ1). Moments are per unit density, about the
/// origin on the cutting plane; the factorised forms avoid cancellation as γ → 0.
struct Cap {
    r: f64,
    gamma: f64,
    cos: f64,
}

impl Cap {
    /// Volume π r³ (1 − c)² (2 + c) / 3: one term of eq 5.2.
    fn volume(&self) -> f64 {
        let (r, u) = (self.r, 1.0 - self.cos);
        PI * (r * r * r) * u * u * (2.0 + self.cos) / 3.0
    }

    /// ∫ z dV = π r⁴ (1 − c)³ (3 + c) / 12: M2 z'2 / ρ2 of eq 5.7b.
    fn first_moment(&self) -> f64 {
        let (r2, u) = (self.r * self.r, 1.0 - self.cos);
        PI * (r2 * r2) * (u * u * u) * (3.0 + self.cos) / 12.0
    }

    /// ∫ (y² + z²) dV = π r⁵ (1 − c)³ (c² + 3c + 16) / 60: one term of eq 5.5a.
    fn inertia_perpendicular(&self) -> f64 {
        let (c, r2, u) = (self.cos, self.r * self.r, 1.0 - self.cos);
        PI * (r2 * r2 * self.r) * (u * u * u) * (c * c + 3.0 * c + 16.0) / 60.0
    }

    /// ∫ (x² + y²) dV = π r⁵ (1 − c)³ (3c² + 9c + 8) / 30: one term of eq 5.5c.
    fn inertia_axial(&self) -> f64 {
        let (c, r2, u) = (self.cos, self.r * self.r, 1.0 - self.cos);
        PI * (r2 * r2 * self.r) * (u * u * u) * (3.0 * c * c + 9.0 * c + 8.0) / 30.0
    }

    /// Area of the cap's silhouette seen perpendicular to the axis: the circular
    /// segment r² (γ − sin γ cos γ) (the 2-D analogue of the split in eq 5.1).
    fn silhouette_area(&self) -> f64 {
        self.r * self.r * (self.gamma - self.gamma.sin() * self.cos)
    }
}

impl Composite {
    /// Validated constructor. `r1` finite and > 0 (m); `ratio` = R2:R1 in (0, 1];
    /// `gamma2` in [0, π] (rad). Then R2 = ratio·R1 and γ1 = asin(ratio·sin γ2) ∈ [0, π/2]
    /// (the intersection circle R1 sin γ1 = R2 sin γ2, seed Fig. 5.1).
    pub fn new(r1: f64, ratio: f64, gamma2: f64) -> Result<Composite, OutOfRange> {
        let r1 = super::positive_length("r1", r1)?;
        if !(ratio > 0.0 && ratio <= 1.0) {
            return Err(OutOfRange::new("ratio", ratio, "(0, 1] (R2:R1)"));
        }
        if !(0.0..=PI).contains(&gamma2) {
            return Err(OutOfRange::new(
                "gamma2",
                gamma2,
                "[0, π] rad (π = 3.141592653589793)",
            ));
        }
        // asin(ratio·sin γ2) written as an atan2 whose cosine argument
        // 1 − ratio² sin² γ2 = (1 − ratio)(1 + ratio) + ratio² cos² γ2 has no
        // cancellation: asin loses ~√ε near ratio = 1, γ2 = π/2.
        let rc = ratio * gamma2.cos();
        let cos_gamma1 = ((1.0 - ratio) * (1.0 + ratio) + rc * rc).sqrt();
        Ok(Composite {
            r1,
            r2: ratio * r1,
            gamma1: (ratio * gamma2.sin()).atan2(cos_gamma1),
            gamma2,
        })
    }

    /// The two partial spheres with the sign of z on their side of the plane z = 0.
    fn parts(&self) -> [(Cap, f64); 2] {
        let part1 = Cap {
            r: self.r1,
            gamma: PI - self.gamma1,
            cos: -self.gamma1.cos(),
        };
        let part2 = Cap {
            r: self.r2,
            gamma: self.gamma2,
            cos: self.gamma2.cos(),
        };
        [(part1, -1.0), (part2, 1.0)]
    }

    /// Equal-volume diameter (6 V / π)^{1/3} (m): the size a bed's distribution gives.
    pub fn equal_volume_diameter(&self) -> f64 {
        (6.0 * self.volume() / PI).cbrt()
    }

    /// Volume V = V1 + V2 (m³), eq 5.2.
    pub fn volume(&self) -> f64 {
        self.parts().iter().map(|(cap, _)| cap.volume()).sum()
    }

    /// Mass M = M1 + M2 = ρ V (kg) for a uniform density ρ (kg m⁻³).
    pub fn mass(&self, density: f64) -> f64 {
        density * self.volume()
    }

    /// Principal moments [I1, I2, I3] about the origin of the body frame (kg m²),
    /// eqs 5.4–5.5 with the garbled prefactor read as ρ·π; I3 is about the z axis.
    pub fn inertia_origin(&self, density: f64) -> [f64; 3] {
        let parts = self.parts();
        let i1: f64 = parts.iter().map(|(c, _)| c.inertia_perpendicular()).sum();
        let i3: f64 = parts.iter().map(|(c, _)| c.inertia_axial()).sum();
        [density * i1, density * i1, density * i3]
    }

    /// z'_cm of eq 5.8 (m): (M1 z'1 + M2 z'2)/(M1 + M2) with z'i from eq 5.7, in the
    /// body frame (negative when sphere 1 is the larger part).
    pub fn cm_offset(&self) -> f64 {
        let moment: f64 = self.parts().iter().map(|(c, s)| s * c.first_moment()).sum();
        moment / self.volume()
    }

    /// Principal moments [I'1, I'2, I'3] about the CM (kg m²), eq 5.9 (parallel-axis
    /// theorem with z_cm measured from the origin): I'1 = I1 − M z_cm², I'3 = I3.
    pub fn inertia_cm(&self, density: f64) -> [f64; 3] {
        let [i1, _, i3] = self.inertia_origin(density);
        let z = self.cm_offset();
        let i1_cm = i1 - self.mass(density) * z * z;
        [i1_cm, i1_cm, i3]
    }

    /// Signed z (m) of the centres of sphere 1 and sphere 2 relative to the CM:
    /// −Ri cos γi − z'_cm (Fig. 5.1 geometry). Their difference is the centre distance.
    pub fn sphere_centres_from_cm(&self) -> [f64; 2] {
        let z = self.cm_offset();
        [
            -self.r1 * self.gamma1.cos() - z,
            -self.r2 * self.gamma2.cos() - z,
        ]
    }

    /// Length along the symmetry axis (m): R1(1 + cos γ1) + R2(1 − cos γ2), the
    /// integration range of eq 5.1. It is also the diameter of the circumscribed sphere.
    pub fn axial_length(&self) -> f64 {
        self.r1 * (1.0 + self.gamma1.cos()) + self.r2 * (1.0 - self.gamma2.cos())
    }

    /// Wadell (1932) sphericity (§5.4): diameter of the sphere of equal volume,
    /// (6V/π)^(1/3), over the diameter of the circumscribed sphere, which for two
    /// overlapping balls is the axial length (see spec for why).
    pub fn sphericity(&self) -> f64 {
        (6.0 * self.volume() / PI).cbrt() / self.axial_length()
    }

    /// Largest projected area (m²): the silhouette seen perpendicular to the axis, the
    /// union of two discs (R1, R2) whose centres are |c2 − c1| apart, computed as the
    /// sum of the two circular segments on either side of the chord z = 0.
    pub fn projected_area_max(&self) -> f64 {
        self.parts().iter().map(|(c, _)| c.silhouette_area()).sum()
    }

    /// Smallest projected area (m²): the silhouette seen along the axis, π R1², since
    /// the widest cross-section is sphere 1's equator (its centre is always at z ≤ 0).
    pub fn projected_area_min(&self) -> f64 {
        PI * self.r1 * self.r1
    }
}
