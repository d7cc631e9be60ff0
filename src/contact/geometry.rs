//! Contact geometry: sphere–sphere and sphere–plane (z = 0).

use nalgebra::Vector3;

/// Overlap geometry of one contact.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Overlap {
    /// Overlap a = r_i + r_j − |d| (m), > 0 in contact.
    pub a: f64,
    /// Unit normal from element i towards j (or towards the plane).
    pub n: Vector3<f64>,
}

/// Sphere–sphere overlap from the minimum-image separation `d = x_j − x_i`; None if apart.
#[inline(always)]
pub fn sphere_sphere(d: &Vector3<f64>, ri: f64, rj: f64) -> Option<Overlap> {
    let reach = ri + rj;
    let d2 = d.norm_squared();
    if d2 >= reach * reach || d2 == 0.0 {
        return None;
    }
    let dist = d2.sqrt();
    Some(Overlap {
        a: reach - dist,
        n: d / dist,
    })
}

/// Overlap of a sphere at height `z` (m) with the smooth plane z = 0; None if apart.
#[inline(always)]
pub fn sphere_plane(z: f64, r: f64) -> Option<Overlap> {
    (z < r).then(|| Overlap {
        a: r - z,
        n: Vector3::new(0.0, 0.0, -1.0),
    })
}
