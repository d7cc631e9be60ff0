//! What a run measures at each output time (seed §§3.3–3.4; spec/run.md).
//!
//! - Bedload flux q = Σ m_s v / (Lx Ly) over the mobile grains, kg m⁻¹ s⁻¹ (the mass
//!   transport rate per unit bed width, as in the seed's Fig. 3.6).
//! - Bed level z0: the mixing-length origin, the top of the highest slab whose solids
//!   concentration exceeds N_z (eq 3.11, §3.3.3.3).
//! - Sheet-flow layer thickness: from z0 up to the top of the highest slab whose
//!   concentration exceeds 8 % (Bagnold 1954: above it grain–grain stresses no longer
//!   dominate, seed §3.1), zero when no slab above z0 does.

use crate::coupling::slab_volume::for_each_slab;
use crate::engine::World;
use crate::particle::BodyKind;

/// Concentration above which a slab counts as part of the sheet-flow layer (Bagnold 1954).
pub const SHEET_FLOW_CONCENTRATION: f64 = 0.08;

/// q = Σ m v / (Lx Ly) over mobile bodies, x and y (kg m⁻¹ s⁻¹).
pub fn bedload_flux(world: &World) -> [f64; 2] {
    let p = world.linear_momentum();
    let bx = world.periodic_box();
    let area = bx.x.length * bx.y.length;
    [p.x / area, p.y / area]
}

/// Thickness of the sheet-flow layer above the bed level `z0` (m), from slab
/// concentrations of slabs of thickness `h`.
pub fn sheet_thickness(concentration: &[f64], h: f64, z0: f64) -> f64 {
    concentration
        .iter()
        .rposition(|&c| c > SHEET_FLOW_CONCENTRATION)
        .map_or(0.0, |i| ((i + 1) as f64 * h - z0).max(0.0))
}

/// Volume-weighted mean grain velocity (x, y) in each slab, m s⁻¹ (0 in slabs without
/// mobile grains); each sphere element carries its body's CM velocity.
pub fn grain_velocity_profile(
    world: &World,
    h: f64,
    n: usize,
    out: &mut [[f64; 2]],
    volume: &mut [f64],
) {
    out.iter_mut().for_each(|v| *v = [0.0; 2]);
    volume.iter_mut().for_each(|v| *v = 0.0);
    let (bodies, elements) = (world.bodies(), world.elements());
    for (e, &r) in elements.radius.iter().enumerate() {
        let b = elements.body[e] as usize;
        if bodies.kind[b] == BodyKind::Fixed {
            continue;
        }
        let (z, v) = (elements.position[e].z, bodies.velocity[b]);
        for_each_slab(z, r, h, n, |i, dv| {
            out[i][0] += dv * v.x;
            out[i][1] += dv * v.y;
            volume[i] += dv;
        });
    }
    for (v, &w) in out.iter_mut().zip(volume.iter()) {
        if w > 0.0 {
            *v = [v[0] / w, v[1] / w];
        }
    }
}
