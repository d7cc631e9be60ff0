//! Contact geometry: sphere–sphere and sphere–plane (z = 0), over [`Lane`]s.

use super::lane::{Lane, V3};

/// Overlap geometry of one contact.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Overlap<L> {
    /// Overlap a = r_i + r_j − |d| (m), > 0 in contact.
    pub a: L,
    /// Unit normal from element i towards j (or towards the plane).
    pub n: V3<L>,
}

/// Whether two spheres with reach r_i + r_j, whose minimum-image separation has squared
/// length `d2`, overlap: d² < (r_i + r_j)² and d ≠ 0, written as !(d² ≥ (r_i + r_j)²) so
/// that a NaN (a state already lost) counts as touching and its NaN forces show.
#[inline(always)]
pub fn spheres_touch<L: Lane>(d2: L, reach: L) -> L::Mask {
    !d2.ge(reach * reach) & !d2.eq(L::splat(0.0))
}

/// Sphere–sphere overlap from the minimum-image separation `d = x_j − x_i`, its squared
/// length `d2 = d·d` and the reach r_i + r_j, for spheres that touch ([`spheres_touch`]).
#[inline(always)]
pub fn sphere_sphere<L: Lane>(d: V3<L>, d2: L, reach: L) -> Overlap<L> {
    let dist = d2.sqrt();
    Overlap {
        a: reach - dist,
        n: d / dist,
    }
}

/// Whether a sphere of radius `r` at height `z` (m) overlaps the plane z = 0.
#[inline(always)]
pub fn sphere_touches_plane<L: Lane>(z: L, r: L) -> L::Mask {
    z.lt(r)
}

/// Overlap of a sphere at height `z` (m) with the smooth plane z = 0, for a sphere that
/// touches it ([`sphere_touches_plane`]).
#[inline(always)]
pub fn sphere_plane<L: Lane>(z: L, r: L) -> Overlap<L> {
    Overlap {
        a: r - z,
        n: V3::new(L::splat(0.0), L::splat(0.0), L::splat(-1.0)),
    }
}

/// Overlap `a` as a fraction of the smaller diameter, 2 min(r_i, r_j) (the plane: r_i = r_j).
#[inline(always)]
pub fn overlap_fraction<L: Lane>(a: L, ri: L, rj: L) -> L {
    a / (L::splat(2.0) * ri.min(rj))
}
