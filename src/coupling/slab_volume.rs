//! Exact volume of a sphere inside each fluid slab (spherical-cap formulas), for
//! the slab concentrations N_i and the volume weights of eq 3.12's forces.
//!
//! The slabs tile 0 ≤ z < n·h. A grain's volume below z = 0 (a contact overlap
//! with the bottom plane) is counted in the bottom slab, and its volume above the
//! top of the stack in the top slab, so the weights of every grain sum to its
//! full volume and the equal-and-opposite forces conserve momentum exactly.

use std::f64::consts::PI;

/// Volume of a ball of radius `r` lying below the plane at height `d` above its
/// centre: π (r + d)² (2r − d) / 3 for −r ≤ d ≤ r (0 below, 4πr³/3 above).
#[inline]
pub fn ball_volume_below(r: f64, d: f64) -> f64 {
    let d = d.clamp(-r, r);
    PI * (r + d) * (r + d) * (2.0 * r - d) / 3.0
}

/// Calls `visit(slab, volume)` for every slab that the sphere of centre height
/// `z` and radius `r` occupies, in increasing slab order, for slabs of
/// thickness `h` numbered 0..n_slabs.
#[inline]
pub fn for_each_slab(z: f64, r: f64, h: f64, n_slabs: usize, mut visit: impl FnMut(usize, f64)) {
    let top = n_slabs - 1;
    let slab_of = |height: f64| ((height / h).floor().max(0.0) as usize).min(top);
    let (first, last) = (slab_of(z - r), slab_of(z + r));
    for i in first..=last {
        let lower = if i == 0 {
            f64::NEG_INFINITY
        } else {
            i as f64 * h
        };
        let upper = if i == top {
            f64::INFINITY
        } else {
            (i + 1) as f64 * h
        };
        let v = ball_volume_below(r, upper - z) - ball_volume_below(r, lower - z);
        if v > 0.0 {
            visit(i, v);
        }
    }
}
