//! Forces between one grain and the fluid around it (seed eq 3.12, Madsen 1991):
//!
//!   ρs V du_s/dt = (ρs − ρ) g V + ρ V Du_f/Dt + c_m ρ V (Du_f/Dt − du_s/dt)
//!                  + ½ ρ C_d A |u_f − u_s| (u_f − u_s) + F_contacts,
//!
//! buoyancy, fluid acceleration, added mass and drag (eq 3.13). No lift, no
//! Magnus force, no rotational drag (seed §3.2.3). The fluid velocity and
//! acceleration "at the grain" are the slab values weighted by the grain's
//! volume in each slab (`slab_volume`).
//!
//! V, A and D come from [`FluidGeometry`]: πD²/4 and D = 2r for a sphere; for a composite
//! (seed §5.6.1) the union volume of its two balls, the drag area of the scene's
//! [`CompositeDragArea`] (by default the silhouette seen along the relative velocity,
//! [`Silhouette`]; or a constant, e.g. between the minimum and maximum projected areas with
//! weight w = [`DEFAULT_AREA_WEIGHT`]) and the equal-volume diameter. c_m = 0.5 for both (the seed
//! gives no other value). The force acts at the CM: no fluid torque (seed §3.2.3, no
//! rotational drag), unless a composite's drag is put at its silhouette's centroid
//! ([`Silhouette::drag_torque`]; spec/coupling.md, "Drag torque").
//!
//! Added mass is implicit: its du_s/dt term moves to the left-hand side, so the
//! grain is integrated with mass ρs V + c_m ρ V (`FluidForce::added_mass`) and an
//! explicit force; this stays stable however light the grain (an explicit
//! −c_m ρ V du_s/dt is unstable for c_m ρ > ρs).
//!
//! Gravity ρs V g is the engine's own effect; buoyancy here is −ρ V g with the
//! full (possibly tilted, eq 4.5) gravity vector: the hydrostatic pressure that
//! balances the fluid's weight along a tilted bed acts on the grain's volume too
//! (spec/coupling.md; cf. Maurin, Chauchat & Frey 2017).

use super::closures::Closures;
use super::slab_volume::{ball_pair_volume, disc_overlap_area};
use crate::fluid::column::FluidProperties;
use crate::theory::quadrature::gauss_legendre;
use nalgebra::Vector3;
use std::f64::consts::PI;

/// c_m for a sphere (Batchelor 1967; seed §3.2.3).
pub const ADDED_MASS_COEFFICIENT: f64 = 0.5;

/// w in A = A_min + w (A_max − A_min) for a composite's drag area (seed §5.6.1: "some
/// representative constant value between the maximum and minimum projected area"; the
/// seed gives no value, the midpoint is the neutral choice, spec/coupling.md).
pub const DEFAULT_AREA_WEIGHT: f64 = 0.5;

/// Which terms of eq 3.12 a scene enables; a disabled term is not computed.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub struct ForceTerms {
    pub buoyancy: bool,
    pub fluid_acceleration: bool,
    pub added_mass: bool,
    pub drag: bool,
}

impl ForceTerms {
    pub const ALL: ForceTerms = ForceTerms {
        buoyancy: true,
        fluid_acceleration: true,
        added_mass: true,
        drag: true,
    };
    /// An inert fluid: present (it still flows and sees the grains' volume), no force.
    pub const NONE: ForceTerms = ForceTerms {
        buoyancy: false,
        fluid_acceleration: false,
        added_mass: false,
        drag: false,
    };
}

/// Geometry of a grain as the fluid sees it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FluidGeometry {
    /// V, m³.
    pub volume: f64,
    /// Projected area A for drag, m² (πD²/4 for a sphere; a representative value
    /// between the minimum and maximum for a composite, seed §5.6.1).
    pub area: f64,
    /// D for the particle Reynolds number of eq 3.13, m.
    pub diameter: f64,
}

impl FluidGeometry {
    /// A sphere of radius `r` (m): V = 4πr³/3, A = πr², D = 2r (eqs 3.12–3.13).
    pub fn sphere(r: f64) -> FluidGeometry {
        FluidGeometry {
            volume: 4.0 / 3.0 * PI * r * r * r,
            area: PI * r * r,
            diameter: 2.0 * r,
        }
    }

    /// A composite (seed §5.2) from what the engine knows of it, its two element radii
    /// `r1`, `r2` (m) and the distance `d` (m) between their centres:
    /// V = V1 + V2 − lens (eq 5.2's V), A = the constant of `area` ([`CompositeDragArea::
    /// constant_area`], with w = `area_weight` in [0, 1] for the blend), and
    /// D = (6V/π)^{1/3}, the equal-volume (nominal) diameter, for the Reynolds number of
    /// eq 3.13 (spec/coupling.md).
    pub fn ball_pair(
        r1: f64,
        r2: f64,
        d: f64,
        area: CompositeDragArea,
        area_weight: f64,
    ) -> FluidGeometry {
        let volume = ball_pair_volume(d, r1, r2);
        FluidGeometry {
            volume,
            area: area.constant_area(d, r1, r2, area_weight),
            diameter: (6.0 * volume / PI).cbrt(),
        }
    }

    /// This geometry with the drag area `silhouette` shows along the relative velocity `w`
    /// ([`Silhouette::area_along`]); unchanged for w = 0 (no direction, and no drag
    /// whatever the area).
    #[inline]
    pub fn facing(&self, silhouette: &Silhouette, w: &Vector3<f64>) -> FluidGeometry {
        match silhouette.area_along(w) {
            Some(area) => FluidGeometry { area, ..*self },
            None => *self,
        }
    }
}

/// A composite's drag area A in eq 3.12 (seed §5.6.1: "the projected area of the particle
/// to the flow will change as the particle tumbles"; spec/coupling.md, "Composite drag
/// area"). Spheres always take πr².
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum CompositeDragArea {
    /// A_min + w (A_max − A_min), w = `area_weight` (the seed's "representative constant
    /// value between the maximum and minimum projected area"; the default until issue 36).
    Blend,
    /// A_min = π max(r1, r2)², the silhouette seen along the axis.
    Min,
    /// A_max, the silhouette seen across the axis.
    Max,
    /// The silhouette averaged over all directions ([`ball_pair_mean_projected_area`]).
    Mean,
    /// The silhouette seen along the relative velocity, each step ([`Silhouette`]; the
    /// default: spec/coupling.md, "The default").
    #[default]
    Projected,
}

impl CompositeDragArea {
    /// The constant A (m²) of two balls of radii `r1`, `r2` whose centres are `d` apart,
    /// with w = `area_weight` for the blend. Under `Projected` it is the mean: the drag is
    /// zero whatever A when the relative velocity is, the only case that takes it.
    pub fn constant_area(self, d: f64, r1: f64, r2: f64, area_weight: f64) -> f64 {
        let [min, max] = ball_pair_projected_areas(d, r1, r2);
        match self {
            CompositeDragArea::Blend => min + area_weight * (max - min),
            CompositeDragArea::Min => min,
            CompositeDragArea::Max => max,
            CompositeDragArea::Mean | CompositeDragArea::Projected => {
                ball_pair_mean_projected_area(d, r1, r2)
            }
        }
    }
}

/// [A_min, A_max] (m²) of the union of two balls of radii `r1`, `r2` whose centres are
/// `d` apart (seed §5.6.1; `Composite::projected_area_min/max`): seen along the axis the
/// silhouette is the larger disc, π max(r1, r2)²; seen across it, the union of the two
/// discs d apart ([`disc_union_area`]).
pub fn ball_pair_projected_areas(d: f64, r1: f64, r2: f64) -> [f64; 2] {
    let big = r1.max(r2);
    [PI * big * big, disc_union_area(d, r1, r2)]
}

/// Area (m²) of the union of two discs of radii `r1`, `r2` whose centres are `s` apart:
/// π r1² + π r2² − lens (`disc_overlap_area`).
#[inline]
pub fn disc_union_area(s: f64, r1: f64, r2: f64) -> f64 {
    PI * (r1 * r1 + r2 * r2) - disc_overlap_area(s, r1, r2)
}

/// Panels of the 5-point Gauss–Legendre rule for [`ball_pair_mean_projected_area`]: after
/// its substitution the integrand is smooth, and 32 panels reach round-off (tested against
/// a closed form and a 10⁶-point midpoint rule, `tests/coupling_composite_drag.rs`).
const MEAN_AREA_PANELS: usize = 32;

/// The projected area (m²) of two balls (radii `r1`, `r2`, centres `d` apart) averaged over
/// directions uniform on the sphere. Seen at angle θ to the axis the silhouette is the
/// union of two discs d sin θ apart ([`disc_union_area`]), so with μ = cos θ
///
///   ⟨A⟩ = ∫₀¹ A(d √(1 − μ²)) dμ.
///
/// Cauchy's formula (a quarter of the surface area) holds for convex bodies only; the union
/// of two overlapping balls is not convex, so the integral is evaluated, once per body at
/// set-up. For μ ≥ μ0 = √(1 − ((r1 − r2)/d)²) the smaller disc lies inside the larger and
/// A = π max(r1, r2)²; below it the lens has a (μ0 − μ)^{3/2} term, which μ = μ0 (1 − t²)
/// turns into a polynomial one: ∫₀^μ0 A dμ = ∫₀¹ A(μ0 (1 − t²)) 2 μ0 t dt. Nested balls
/// (d ≤ |r1 − r2|) give π max(r1, r2)².
pub fn ball_pair_mean_projected_area(d: f64, r1: f64, r2: f64) -> f64 {
    let big = PI * r1.max(r2).powi(2);
    let inside = (r1 - r2).abs();
    if d <= inside {
        return big;
    }
    let mu0 = ((d - inside) * (d + inside)).sqrt() / d;
    let area = |mu: f64| disc_union_area(d * ((1.0 - mu) * (1.0 + mu)).sqrt(), r1, r2);
    let outer = gauss_legendre(
        |t| area(mu0 * (1.0 - t * t)) * 2.0 * mu0 * t,
        0.0,
        1.0,
        MEAN_AREA_PANELS,
    );
    big * (1.0 - mu0) + outer
}

/// A composite's silhouette as the fluid sees it at one instant: its two balls' radii and
/// the vector between their centres (space frame, from the elements' arms).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Silhouette {
    /// c2 − c1 (m).
    pub axis: Vector3<f64>,
    /// r1, r2 (m).
    pub radii: [f64; 2],
}

impl Silhouette {
    /// The projected area (m²) normal to `w` (any length): the union of two discs whose
    /// centres are |a × ŵ| = |c2 − c1| sin(angle between the axis and w) apart
    /// ([`disc_union_area`]). None for w = 0, which has no direction.
    #[inline]
    pub fn area_along(&self, w: &Vector3<f64>) -> Option<f64> {
        let speed = w.norm();
        if speed == 0.0 {
            return None;
        }
        let s = self.axis.cross(w).norm() / speed;
        Some(disc_union_area(s, self.radii[0], self.radii[1]))
    }

    /// The torque (N m) about the CM of `force` acting at the centroid of the silhouette
    /// seen along it (spec/coupling.md, "Drag torque"): the point c1 + f (c2 − c1) that
    /// projects onto the discs' union centroid, f = [`disc_union_centroid`] / s with s the
    /// discs' distance, and `first_arm` = c1 − CM. Where s = 0 the axis is parallel to the
    /// force and every f gives the same torque; f = 0 is taken. No force, no torque.
    pub fn drag_torque(&self, first_arm: &Vector3<f64>, force: &Vector3<f64>) -> Vector3<f64> {
        let magnitude = force.norm();
        if magnitude == 0.0 {
            return Vector3::zeros();
        }
        let s = self.axis.cross(force).norm() / magnitude;
        let f = if s > 0.0 {
            disc_union_centroid(s, self.radii[0], self.radii[1]) / s
        } else {
            0.0
        };
        (first_arm + self.axis * f).cross(force)
    }
}

/// Distance (m) from disc 1's centre, along the line towards disc 2's, of the centroid of
/// the union of two discs (radii `r1`, `r2`, centres `s` apart): s A2' / A, A the union's
/// area and A2' = π r2² less disc 2's segment beyond the common chord, r2²(α2 − sin α2
/// cos α2) with α2 the chord's half-angle at disc 2's centre. (The union is disc 1's part
/// and disc 2's part on either side of the chord; about its own centre each part's first
/// moment is ∓⅔ y³, y the half-chord, so they cancel and only A2' s remains.) Nested
/// discs give the larger one's centre. The piece the drag torque of a force at the
/// silhouette's centroid needs ([`Silhouette::drag_torque`]).
pub fn disc_union_centroid(s: f64, r1: f64, r2: f64) -> f64 {
    if s <= (r1 - r2).abs() {
        return if r1 >= r2 { 0.0 } else { s };
    }
    let union = disc_union_area(s, r1, r2);
    if s >= r1 + r2 {
        return s * PI * r2 * r2 / union;
    }
    let q = (r1 + r2 + s) * (r1 + r2 - s) * (s + r1 - r2) * (s - r1 + r2);
    let y = q.sqrt() / (2.0 * s);
    // Distance from disc 2's centre to the chord, towards disc 1's.
    let d2 = (s * s + (r2 - r1) * (r2 + r1)) / (2.0 * s);
    let alpha2 = y.atan2(d2);
    let part2 = PI * r2 * r2 - (r2 * r2 * alpha2 - d2 * y);
    s * part2 / union
}

/// The fluid at the grain: volume-weighted slab velocity and acceleration, and
/// the free-stream acceleration a∞ that the imposed pressure gradient gives.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FluidAtGrain {
    pub velocity: Vector3<f64>,
    pub acceleration: Vector3<f64>,
    pub pressure_acceleration: Vector3<f64>,
    /// Volume-weighted slab concentration N around the grain (read only by the
    /// concentration-dependent closures, spec/coupling.md "Closure options"; 0 otherwise).
    pub concentration: f64,
}

/// The fluid's action on a grain and what the grain gives back.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct FluidForce {
    /// Explicit force on the grain, N.
    pub on_grain: Vector3<f64>,
    /// c_m ρ V, kg: added to the grain's mass when integrating.
    pub added_mass: f64,
    /// Part of the reaction that does not depend on the grain's acceleration, N.
    reaction_explicit: Vector3<f64>,
    /// The drag part of `on_grain` (N), for a drag torque.
    pub drag: Vector3<f64>,
}

impl FluidForce {
    /// The grain's force on the fluid (equal and opposite), once its acceleration
    /// du_s/dt over the step is known. The imposed pressure gradient acts on the
    /// grain volume (ρ V a∞) and buoyancy (the hydrostatic pressure) are external,
    /// so they have no reaction on the slabs; with them excluded, grain + fluid
    /// exchange no net momentum.
    pub fn on_fluid(&self, grain_acceleration: &Vector3<f64>) -> Vector3<f64> {
        self.reaction_explicit + self.added_mass * grain_acceleration
    }

    /// Adds a drag computed by the caller (drag per slab), with its reaction.
    pub fn add_drag(&mut self, drag: Vector3<f64>) {
        self.on_grain += drag;
        self.reaction_explicit -= drag;
        self.drag += drag;
    }
}

/// Drag of eq 3.12 with C_d of eq 3.13, written as
/// ½ρA[24ν/D + 4√(ν|w|/D) + 0.4|w|] w for w = u_f − u_s, which equals
/// ½ρ C_d A |w| w and stays finite (Stokes drag) as |w| → 0.
#[inline]
pub fn drag_force(
    fluid: &FluidProperties,
    shape: &FluidGeometry,
    relative_velocity: &Vector3<f64>,
) -> Vector3<f64> {
    let speed = relative_velocity.norm();
    let nu_over_d = fluid.kinematic_viscosity / shape.diameter;
    let factor = 24.0 * nu_over_d + 4.0 * (nu_over_d * speed).sqrt() + 0.4 * speed;
    relative_velocity * (0.5 * fluid.density * shape.area * factor)
}

/// The drag on a grain of `shape` at relative velocity `w` under the `closures`, at
/// concentration `n`: eq 3.13's times [`Closures::drag_factor`] (bit for bit eq 3.13's
/// under [`Closures::SEED`], whose factor is exactly 1).
#[inline]
pub fn closure_drag(
    fluid: &FluidProperties,
    shape: &FluidGeometry,
    closures: &Closures,
    n: f64,
    w: &Vector3<f64>,
) -> Vector3<f64> {
    let factor = closures.drag_factor(n, w.norm(), shape.diameter, fluid.kinematic_viscosity);
    drag_force(fluid, shape, w) * factor
}

/// The drag per slab (§2.2.2; `Closures::drag_per_slab`): Σ_i (V_i/V) drag(u_i − u_s) over
/// the grain's slab volumes `weights` (slab, V_i), with `u` the slabs' x and y velocities
/// and V = Σ V_i. With a `silhouette` (a composite under `CompositeDragArea::Projected`)
/// each slab's drag takes the area seen along its own relative velocity u_i − u_s.
#[allow(clippy::too_many_arguments)]
pub fn per_slab_drag(
    fluid: &FluidProperties,
    shape: &FluidGeometry,
    closures: &Closures,
    n: f64,
    weights: &[(usize, f64)],
    u: [&[f64]; 2],
    u_s: &Vector3<f64>,
    silhouette: Option<&Silhouette>,
) -> Vector3<f64> {
    let (mut drag, mut volume) = (Vector3::zeros(), 0.0);
    for &(i, v) in weights {
        let w = Vector3::new(u[0][i], u[1][i], 0.0) - u_s;
        let facing = silhouette.map_or(*shape, |s| shape.facing(s, &w));
        drag += closure_drag(fluid, &facing, closures, n, &w) * v;
        volume += v;
    }
    drag / volume
}

/// Eq 3.12's fluid terms for one grain of velocity `u_s` under `gravity`, with c_m and
/// C_d from the `closures` (the drag is left to the caller under `drag_per_slab`).
pub fn fluid_force(
    terms: ForceTerms,
    fluid: &FluidProperties,
    gravity: &Vector3<f64>,
    shape: &FluidGeometry,
    u_s: &Vector3<f64>,
    at: &FluidAtGrain,
    closures: &Closures,
) -> FluidForce {
    let rho_v = fluid.density * shape.volume;
    let mut on_grain = Vector3::zeros();
    let mut reaction = Vector3::zeros();
    if terms.buoyancy {
        on_grain -= gravity * rho_v;
    }
    if terms.fluid_acceleration {
        on_grain += at.acceleration * rho_v;
        reaction -= (at.acceleration - at.pressure_acceleration) * rho_v;
    }
    let added_mass = if terms.added_mass {
        closures.added_mass_coefficient(at.concentration) * rho_v
    } else {
        0.0
    };
    on_grain += at.acceleration * added_mass;
    reaction -= at.acceleration * added_mass;
    let mut force = FluidForce {
        on_grain,
        added_mass,
        reaction_explicit: reaction,
        drag: Vector3::zeros(),
    };
    if terms.drag && !closures.drag_per_slab {
        let w = at.velocity - u_s;
        force.add_drag(closure_drag(fluid, shape, closures, at.concentration, &w));
    }
    force
}
