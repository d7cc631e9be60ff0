//! The number type the contact laws are written in: one law, two kernels.
//!
//! Each law (`geometry`, `normal`, `tangential`, `point`, and the minimum image of
//! `periodic`) is written once, generic over [`Lane`]. The reference engine calls it with
//! `f64`, one contact at a time, where a comparison is a `bool` and [`Lane::select`] is an
//! `if`; the fast engine calls it with [`F64x4`], four contacts at a time, where every
//! operation is the same `f64` operation applied to each lane. So a lane of the fast
//! engine does the reference's IEEE operations in the reference's order and gets its
//! bits: +, −, ×, ÷ and √ are correctly rounded at any vector width, Rust never fuses a
//! multiply and an add, and nothing here reassociates (spec/fast-path.md).
//!
//! Rules for code written over `Lane`:
//! - a branch on contact data is a [`Lane::select`] of both sides (both are computed);
//! - [`Lane::any`] may skip work that no lane needs (it is the plain condition for `f64`);
//! - a branch on a law parameter (the same for every contact) stays an `if`;
//! - `min` and `max` are `f64::min` and `f64::max` lane by lane (NaN ignored).

use nalgebra::Vector3;
use std::ops::{Add, BitAnd, Div, Mul, Neg, Not, Sub};

/// A number, or a fixed group of numbers operated on lane by lane.
pub trait Lane:
    Copy
    + Add<Output = Self>
    + Sub<Output = Self>
    + Mul<Output = Self>
    + Div<Output = Self>
    + Neg<Output = Self>
{
    /// The result of a comparison: one `bool` per lane.
    type Mask: Copy + BitAnd<Output = Self::Mask> + Not<Output = Self::Mask>;
    /// `x` in every lane.
    fn splat(x: f64) -> Self;
    fn sqrt(self) -> Self;
    fn min(self, o: Self) -> Self;
    fn max(self, o: Self) -> Self;
    /// `self > o`
    fn gt(self, o: Self) -> Self::Mask;
    /// `self >= o`
    fn ge(self, o: Self) -> Self::Mask;
    /// `self < o`
    fn lt(self, o: Self) -> Self::Mask;
    /// `self == o`
    fn eq(self, o: Self) -> Self::Mask;
    /// `a` in the lanes where `m` holds, `b` in the others.
    fn select(m: Self::Mask, a: Self, b: Self) -> Self;
    /// Whether `m` holds in some lane.
    fn any(m: Self::Mask) -> bool;
}

/// The reference's instance: one contact, `select` an `if`.
impl Lane for f64 {
    type Mask = bool;
    #[inline(always)]
    fn splat(x: f64) -> Self {
        x
    }
    #[inline(always)]
    fn sqrt(self) -> Self {
        f64::sqrt(self)
    }
    #[inline(always)]
    fn min(self, o: Self) -> Self {
        f64::min(self, o)
    }
    #[inline(always)]
    fn max(self, o: Self) -> Self {
        f64::max(self, o)
    }
    #[inline(always)]
    fn gt(self, o: Self) -> bool {
        self > o
    }
    #[inline(always)]
    fn ge(self, o: Self) -> bool {
        self >= o
    }
    #[inline(always)]
    fn lt(self, o: Self) -> bool {
        self < o
    }
    #[inline(always)]
    fn eq(self, o: Self) -> bool {
        self == o
    }
    #[inline(always)]
    fn select(m: bool, a: Self, b: Self) -> Self {
        if m {
            a
        } else {
            b
        }
    }
    #[inline(always)]
    fn any(m: bool) -> bool {
        m
    }
}

/// Lanes of the fast engine.
pub const LANES: usize = 4;

/// Four contacts at once: each operation is the `f64` one, lane by lane (the compiler
/// turns these loops into SIMD instructions).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct F64x4(pub [f64; LANES]);

/// A comparison of [`F64x4`]s.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct M64x4(pub [bool; LANES]);

impl F64x4 {
    /// Lane `l` is `f(l)`.
    #[inline(always)]
    pub fn from_fn(f: impl FnMut(usize) -> f64) -> Self {
        Self(std::array::from_fn(f))
    }
    #[inline(always)]
    fn zip(self, o: Self, f: impl Fn(f64, f64) -> f64) -> Self {
        Self::from_fn(|l| f(self.0[l], o.0[l]))
    }
    #[inline(always)]
    fn test(self, o: Self, f: impl Fn(f64, f64) -> bool) -> M64x4 {
        M64x4(std::array::from_fn(|l| f(self.0[l], o.0[l])))
    }
}

macro_rules! lane_ops {
    ($($op:ident $method:ident $sym:tt),*) => {$(
        impl $op for F64x4 {
            type Output = Self;
            #[inline(always)]
            fn $method(self, o: Self) -> Self {
                self.zip(o, |a, b| a $sym b)
            }
        }
    )*};
}
lane_ops!(Add add +, Sub sub -, Mul mul *, Div div /);

impl Neg for F64x4 {
    type Output = Self;
    #[inline(always)]
    fn neg(self) -> Self {
        Self::from_fn(|l| -self.0[l])
    }
}

impl BitAnd for M64x4 {
    type Output = Self;
    #[inline(always)]
    fn bitand(self, o: Self) -> Self {
        Self(std::array::from_fn(|l| self.0[l] & o.0[l]))
    }
}

impl Not for M64x4 {
    type Output = Self;
    #[inline(always)]
    fn not(self) -> Self {
        Self(std::array::from_fn(|l| !self.0[l]))
    }
}

impl Lane for F64x4 {
    type Mask = M64x4;
    #[inline(always)]
    fn splat(x: f64) -> Self {
        Self([x; LANES])
    }
    #[inline(always)]
    fn sqrt(self) -> Self {
        Self::from_fn(|l| self.0[l].sqrt())
    }
    #[inline(always)]
    fn min(self, o: Self) -> Self {
        self.zip(o, f64::min)
    }
    #[inline(always)]
    fn max(self, o: Self) -> Self {
        self.zip(o, f64::max)
    }
    #[inline(always)]
    fn gt(self, o: Self) -> M64x4 {
        self.test(o, |a, b| a > b)
    }
    #[inline(always)]
    fn ge(self, o: Self) -> M64x4 {
        self.test(o, |a, b| a >= b)
    }
    #[inline(always)]
    fn lt(self, o: Self) -> M64x4 {
        self.test(o, |a, b| a < b)
    }
    #[inline(always)]
    fn eq(self, o: Self) -> M64x4 {
        self.test(o, |a, b| a == b)
    }
    #[inline(always)]
    fn select(m: M64x4, a: Self, b: Self) -> Self {
        Self::from_fn(|l| if m.0[l] { a.0[l] } else { b.0[l] })
    }
    #[inline(always)]
    fn any(m: M64x4) -> bool {
        m.0.iter().any(|&b| b)
    }
}

/// A 3-vector of lanes, with nalgebra's operations in nalgebra's order (so that the
/// `f64` instance gives the bits `Vector3<f64>` gives): `dot` is (x x′ + y y′) + z z′,
/// `cross` component by component, `v * s` and `v / s` one product or quotient per
/// component.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct V3<L> {
    pub x: L,
    pub y: L,
    pub z: L,
}

impl<L: Lane> V3<L> {
    #[inline(always)]
    pub fn new(x: L, y: L, z: L) -> Self {
        Self { x, y, z }
    }
    #[inline(always)]
    pub fn zero() -> Self {
        Self::splat(Vector3::zeros())
    }
    /// `v` in every lane.
    #[inline(always)]
    pub fn splat(v: Vector3<f64>) -> Self {
        Self::new(L::splat(v.x), L::splat(v.y), L::splat(v.z))
    }
    #[inline(always)]
    pub fn dot(self, o: Self) -> L {
        self.x * o.x + self.y * o.y + self.z * o.z
    }
    #[inline(always)]
    pub fn cross(self, b: Self) -> Self {
        Self::new(
            self.y * b.z - self.z * b.y,
            self.z * b.x - self.x * b.z,
            self.x * b.y - self.y * b.x,
        )
    }
    /// `a` in the lanes where `m` holds, `b` in the others.
    #[inline(always)]
    pub fn select(m: L::Mask, a: Self, b: Self) -> Self {
        Self::new(
            L::select(m, a.x, b.x),
            L::select(m, a.y, b.y),
            L::select(m, a.z, b.z),
        )
    }
}

impl<L: Lane> Add for V3<L> {
    type Output = Self;
    #[inline(always)]
    fn add(self, o: Self) -> Self {
        Self::new(self.x + o.x, self.y + o.y, self.z + o.z)
    }
}

impl<L: Lane> Sub for V3<L> {
    type Output = Self;
    #[inline(always)]
    fn sub(self, o: Self) -> Self {
        Self::new(self.x - o.x, self.y - o.y, self.z - o.z)
    }
}

impl<L: Lane> Neg for V3<L> {
    type Output = Self;
    #[inline(always)]
    fn neg(self) -> Self {
        Self::new(-self.x, -self.y, -self.z)
    }
}

/// Each component times the lane's scalar.
impl<L: Lane> Mul<L> for V3<L> {
    type Output = Self;
    #[inline(always)]
    fn mul(self, s: L) -> Self {
        Self::new(self.x * s, self.y * s, self.z * s)
    }
}

/// Each component divided by the lane's scalar.
impl<L: Lane> Div<L> for V3<L> {
    type Output = Self;
    #[inline(always)]
    fn div(self, s: L) -> Self {
        Self::new(self.x / s, self.y / s, self.z / s)
    }
}

impl From<Vector3<f64>> for V3<f64> {
    #[inline(always)]
    fn from(v: Vector3<f64>) -> Self {
        Self::new(v.x, v.y, v.z)
    }
}

impl From<V3<f64>> for Vector3<f64> {
    #[inline(always)]
    fn from(v: V3<f64>) -> Self {
        Vector3::new(v.x, v.y, v.z)
    }
}

impl V3<F64x4> {
    /// Lane `l` is `f(l)`.
    #[inline(always)]
    pub fn from_fn(mut f: impl FnMut(usize) -> Vector3<f64>) -> Self {
        let v: [Vector3<f64>; LANES] = std::array::from_fn(&mut f);
        Self::new(
            F64x4::from_fn(|l| v[l].x),
            F64x4::from_fn(|l| v[l].y),
            F64x4::from_fn(|l| v[l].z),
        )
    }
    /// Lane `l`.
    #[inline(always)]
    pub fn get(&self, l: usize) -> Vector3<f64> {
        Vector3::new(self.x.0[l], self.y.0[l], self.z.0[l])
    }
}
