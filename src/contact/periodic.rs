//! Periodic box in x and y with exact minimum-image arithmetic (seed §3.3.1).
//!
//! Each periodic coordinate is stored as `s = A + x` with A = B + L, where B is the
//! smallest power of two ≥ 4L and L is rounded to a multiple of ulp(B) (a change below
//! ulp(B)/2, about 1e-17 m for centimetre boxes). Stored values live in [B + L, B + 2L) and,
//! even a whole period outside it, inside [B, 2B): one binade, one uniform grid. Hence (Sterbenz) differences of stored values
//! are exact, minimum-image shifts and wraps by ±L are exact, and rounding `s + δ` commutes
//! with shifting `s` by a multiple of ulp(B): a pair across the seam evolves bit for bit
//! like the same pair translated into the middle of the box.

use super::lane::{Lane, V3};
use super::{check_range, ContactError};
use nalgebra::Vector3;

/// One periodic axis.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct PeriodicAxis {
    /// Period L (m), a multiple of ulp(B).
    pub length: f64,
    /// Stored value of user coordinate 0 (A = B + L).
    pub origin: f64,
}

impl PeriodicAxis {
    /// Axis of (approximately) `length` metres; see the module docs for the rounding.
    pub fn new(name: &'static str, length: f64) -> Result<Self, ContactError> {
        let l = check_range(name, length, 0.0, 1e300, false, "finite and > 0 m")?;
        let mut b = 1.0f64;
        while b < 4.0 * l {
            b *= 2.0;
        }
        while b * 0.5 >= 4.0 * l {
            b *= 0.5;
        }
        let ulp = b * f64::EPSILON;
        let length = (l / ulp).round() * ulp;
        Ok(Self {
            length,
            origin: b + length,
        })
    }

    /// Stored value of a user coordinate (wrapped into [0, L) first).
    pub fn to_stored(&self, x: f64) -> f64 {
        self.wrap(self.origin + x.rem_euclid(self.length))
    }

    /// User coordinate in [0, L) of a stored value (exact).
    #[inline(always)]
    pub fn to_user(&self, s: f64) -> f64 {
        s - self.origin
    }

    /// Wraps a stored value back into [A, A + L) (exact; assumes a move of less than L).
    #[inline(always)]
    pub fn wrap(&self, s: f64) -> f64 {
        if s >= self.origin + self.length {
            s - self.length
        } else if s < self.origin {
            s + self.length
        } else {
            s
        }
    }

    /// Minimum image of a stored difference (exact).
    #[inline(always)]
    pub fn min_image<L: Lane>(&self, d: L) -> L {
        let half = L::splat(0.5 * self.length);
        let length = L::splat(self.length);
        L::select(
            d.gt(half),
            d - length,
            L::select(d.lt(-half), d + length, d),
        )
    }
}

/// The simulation domain: periodic in x and y, unbounded above, plane z = 0 below
/// (the plane itself is an effect of the engine).
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct PeriodicBox {
    pub x: PeriodicAxis,
    pub y: PeriodicAxis,
}

impl PeriodicBox {
    pub fn new(lx: f64, ly: f64) -> Result<Self, ContactError> {
        Ok(Self {
            x: PeriodicAxis::new("box length x", lx)?,
            y: PeriodicAxis::new("box length y", ly)?,
        })
    }

    /// Minimum-image separation `b − a` of two stored positions.
    #[inline(always)]
    pub fn separation(&self, a: &Vector3<f64>, b: &Vector3<f64>) -> Vector3<f64> {
        self.lane_separation(V3::from(*a), V3::from(*b)).into()
    }

    /// [`PeriodicBox::separation`] over lanes.
    #[inline(always)]
    pub fn lane_separation<L: Lane>(&self, a: V3<L>, b: V3<L>) -> V3<L> {
        V3::new(
            self.x.min_image(b.x - a.x),
            self.y.min_image(b.y - a.y),
            b.z - a.z,
        )
    }

    /// Stored position of a user position.
    pub fn to_stored(&self, p: &Vector3<f64>) -> Vector3<f64> {
        Vector3::new(self.x.to_stored(p.x), self.y.to_stored(p.y), p.z)
    }

    /// User position (x, y in [0, L)) of a stored position.
    pub fn to_user(&self, s: &Vector3<f64>) -> Vector3<f64> {
        Vector3::new(self.x.to_user(s.x), self.y.to_user(s.y), s.z)
    }

    /// Wraps a stored position into the box.
    #[inline(always)]
    pub fn wrap(&self, s: &mut Vector3<f64>) {
        s.x = self.x.wrap(s.x);
        s.y = self.y.wrap(s.y);
    }
}
