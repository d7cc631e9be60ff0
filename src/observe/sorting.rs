//! Vertical size sorting of the mobile grains (issue 35; seed Figs 2.1, 3.1, §3.3.2: the
//! first half period is excluded "due to transient size sorting of the initial particle
//! configuration"; spec/run.md, "Sorting").
//!
//! - Sorting index: (mean CM height of the grains larger than [`LARGE_GRAIN_DIAMETER`]
//!   − mean CM height of all mobile grains) / their mean diameter. Positive when the large
//!   grains ride high (the seed's gold grains of Fig. 3.1 rising to the sheet), 0 when
//!   there are none. Diameters are equal-volume diameters (a composite's union volume).
//! - Sheet median diameter: the median (by number) diameter of the mobile grains whose CM
//!   lies in the sheet-flow layer [z0, z0 + thickness] (`measure::sheet_thickness`), 0 when
//!   no grain does.

use crate::coupling::slab_volume::ball_pair_volume;
use crate::engine::World;
use crate::particle::BodyKind;
use std::f64::consts::PI;

/// The seed's "grains larger than 1.5 mm diameter" (Fig. 3.1 caption), m.
pub const LARGE_GRAIN_DIAMETER: f64 = 1.5e-3;

/// One mobile grain as the sorting sees it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Grain {
    /// CM height, m.
    pub z: f64,
    /// Equal-volume diameter, m.
    pub diameter: f64,
}

/// The mobile grains of `world` into `out` (cleared first; its capacity is kept).
pub fn mobile_grains(world: &World, out: &mut Vec<Grain>) {
    out.clear();
    let (bodies, elements) = (world.bodies(), world.elements());
    for b in 0..bodies.kind.len() {
        let e = bodies.first_element[b] as usize;
        let diameter = match bodies.kind[b] {
            BodyKind::Fixed => continue,
            BodyKind::Composite => {
                let (r1, r2) = (elements.radius[e], elements.radius[e + 1]);
                let d = (elements.offset_body[e + 1] - elements.offset_body[e]).norm();
                (6.0 * ball_pair_volume(d, r1, r2) / PI).cbrt()
            }
            _ => 2.0 * elements.radius[e],
        };
        out.push(Grain {
            z: bodies.position[b].z,
            diameter,
        });
    }
}

/// The sorting index of `grains` (see the module docs): 0 without large grains or grains.
pub fn sorting_index(grains: &[Grain]) -> f64 {
    let mean = |it: &mut dyn Iterator<Item = f64>| {
        let (s, n) = it.fold((0.0, 0usize), |(s, n), x| (s + x, n + 1));
        (n > 0).then(|| s / n as f64)
    };
    let large = mean(
        &mut grains
            .iter()
            .filter(|g| g.diameter > LARGE_GRAIN_DIAMETER)
            .map(|g| g.z),
    );
    let all = mean(&mut grains.iter().map(|g| g.z));
    let d = mean(&mut grains.iter().map(|g| g.diameter));
    match (large, all, d) {
        (Some(l), Some(a), Some(d)) => (l - a) / d,
        _ => 0.0,
    }
}

/// The median diameter of the grains whose CM lies in [bottom, top] (the mean of the two
/// middle ones for an even count), 0 when none does; `scratch` holds their diameters.
pub fn sheet_median_diameter(
    grains: &[Grain],
    bottom: f64,
    top: f64,
    scratch: &mut Vec<f64>,
) -> f64 {
    scratch.clear();
    scratch.extend(
        grains
            .iter()
            .filter(|g| g.z >= bottom && g.z <= top)
            .map(|g| g.diameter),
    );
    let n = scratch.len();
    if n == 0 || top <= bottom {
        return 0.0;
    }
    scratch.sort_by(f64::total_cmp);
    if n % 2 == 1 {
        scratch[n / 2]
    } else {
        0.5 * (scratch[n / 2 - 1] + scratch[n / 2])
    }
}
