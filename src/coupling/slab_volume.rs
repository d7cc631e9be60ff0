//! Volume of a grain inside each fluid slab, for the slab concentrations N_i and
//! the volume weights of eq 3.12's forces: exact spherical-cap differences for a
//! sphere; for a composite (union of two overlapping balls, seed §5.2) the same
//! differences of a closed form, the union's volume below a plane: two caps less the
//! lens, each half of the lens a ball cut by two non-parallel planes
//! (spec/coupling.md, "Composite particles").
//!
//! The slabs tile 0 ≤ z < n·h. A grain's volume below z = 0 (a contact overlap
//! with the bottom plane) is counted in the bottom slab, and its volume above the
//! top of the stack in the top slab, so the weights of every grain sum to its
//! full volume and the equal-and-opposite forces conserve momentum exactly.

use nalgebra::Vector3;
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
    let slab_of = |height: f64| slab_index(height, h, top);
    let (first, last) = (slab_of(z - r), slab_of(z + r));
    // Slab i's volume is the ball below its upper face minus the ball below its lower
    // face; the lower face is the previous slab's upper one, so each face is computed once.
    let lower = if first == 0 {
        f64::NEG_INFINITY
    } else {
        first as f64 * h
    };
    let mut below = ball_volume_below(r, lower - z);
    for i in first..=last {
        let upper = if i == top {
            f64::INFINITY
        } else {
            (i + 1) as f64 * h
        };
        let above = ball_volume_below(r, upper - z);
        let v = above - below;
        if v > 0.0 {
            visit(i, v);
        }
        below = above;
    }
}

/// The slab (0..=top, thickness h) holding `height`: ⌊height/h⌋ clamped to the column.
/// Truncation equals floor for a quotient ≥ 0, and max(0) sends the rest (and NaN) to 0.
#[inline(always)]
fn slab_index(height: f64, h: f64, top: usize) -> usize {
    (((height / h).max(0.0)) as usize).min(top)
}

/// Area of the intersection of two discs of radii `a` and `b` whose centres are `s`
/// apart (the lens subtracted from a composite's silhouette across its axis, seed
/// §5.6.1's A_max):
/// 0 if s ≥ a + b, π min(a, b)² if s ≤ |a − b|, else the two circular segments on
/// either side of the common chord, a² θa + b² θb − s y, with y the half-chord from
/// Heron's formula in factored form (no cancellation near tangency).
pub fn disc_overlap_area(s: f64, a: f64, b: f64) -> f64 {
    if a <= 0.0 || b <= 0.0 || s >= a + b {
        return 0.0;
    }
    if s <= (a - b).abs() {
        let m = a.min(b);
        return PI * m * m;
    }
    let q = (a + b + s) * (a + b - s) * (s + a - b) * (s - a + b);
    let y = q.sqrt() / (2.0 * s);
    let d1 = (s * s + (a - b) * (a + b)) / (2.0 * s);
    a * a * y.atan2(d1) + b * b * y.atan2(s - d1) - s * y
}

/// Volume of the intersection of two balls of radii `r1`, `r2` whose centres are `d`
/// apart (the lens counted once in a composite's V, eq 5.2): the two spherical caps
/// π h²(3r − h)/3 on either side of the radical plane, with heights
/// h1 = (r1 + r2 − d)(r2 − r1 + d)/(2d) and h2 = (r1 + r2 − d)(r1 − r2 + d)/(2d).
pub fn ball_overlap_volume(d: f64, r1: f64, r2: f64) -> f64 {
    if d >= r1 + r2 {
        return 0.0;
    }
    if d <= (r1 - r2).abs() {
        let m = r1.min(r2);
        return 4.0 / 3.0 * PI * m * m * m;
    }
    let gap = r1 + r2 - d;
    let h1 = gap * (r2 - r1 + d) / (2.0 * d);
    let h2 = gap * (r1 - r2 + d) / (2.0 * d);
    PI * (h1 * h1 * (3.0 * r1 - h1) + h2 * h2 * (3.0 * r2 - h2)) / 3.0
}

/// Volume of the union of two balls (m³): V1 + V2 − lens. For the two spheres of a
/// [`crate::shape::composite::Composite`] this is eq 5.2's V.
pub fn ball_pair_volume(d: f64, r1: f64, r2: f64) -> f64 {
    4.0 / 3.0 * PI * (r1 * r1 * r1 + r2 * r2 * r2) - ball_overlap_volume(d, r1, r2)
}

/// Two overlapping balls in space as the slabs see them (a composite particle, seed
/// §5.2): centre heights, radii, and the horizontal distance between the centres.
/// The union is symmetric about the vertical plane through both centres, so these five
/// numbers fix every horizontal section, hence every slab volume.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BallPair {
    pub z: [f64; 2],
    pub r: [f64; 2],
    pub horizontal: f64,
}

impl BallPair {
    /// From the two centres (m) and radii (m).
    pub fn from_centres(c1: &Vector3<f64>, c2: &Vector3<f64>, r: [f64; 2]) -> BallPair {
        BallPair {
            z: [c1.z, c2.z],
            r,
            horizontal: (c2.x - c1.x).hypot(c2.y - c1.y),
        }
    }

    /// Union volume (m³), closed form: [`ball_pair_volume`] of the centre distance.
    pub fn volume(&self) -> f64 {
        let delta = self.z[1] - self.z[0];
        ball_pair_volume(self.horizontal.hypot(delta), self.r[0], self.r[1])
    }

    /// Calls `visit(slab, volume)` for every slab the union of the two balls occupies,
    /// in increasing slab order (slabs of thickness `h` numbered 0..n_slabs, volume
    /// below 0 in slab 0 and above the top in the top slab, as [`for_each_slab`]).
    ///
    /// Slab i's volume (its share of eq 5.2's V: the weight of slab i in eq 3.12's
    /// volume-weighted fluid velocity and reaction, and the grain's part of N_i) is
    /// U(upper face) − U(lower face), U(c) the union's volume below the plane z = c in
    /// closed form ([`UnionBelow`], spec/coupling.md "Composite particles"); each face is
    /// evaluated once. U is 0 at the lower face of the lowest slab and the whole volume
    /// at the upper face of the highest, so those two are not evaluated (a face that
    /// rounding puts an ulp inside the grain loses nothing) and the weights telescope to
    /// U(+∞) = V to round-off.
    pub fn for_each_slab(&self, h: f64, n_slabs: usize, mut visit: impl FnMut(usize, f64)) {
        let union = UnionBelow::new(self);
        let (lo, hi) = (
            (self.z[0] - self.r[0]).min(self.z[1] - self.r[1]),
            (self.z[0] + self.r[0]).max(self.z[1] + self.r[1]),
        );
        let top = n_slabs - 1;
        let slab_of = |height: f64| slab_index(height, h, top);
        let (first, last) = (slab_of(lo), slab_of(hi));
        let mut below = 0.0;
        for i in first..=last {
            let above = if i == last {
                union.total()
            } else {
                union.below((i + 1) as f64 * h)
            };
            let v = above - below;
            if v > 0.0 {
                visit(i, v);
            }
            below = above;
        }
    }
}

/// U(c), the volume of the union of a [`BallPair`]'s balls below the plane z = c, by
/// inclusion–exclusion (eq 5.2's V, cut at c):
///
///   U(c) = B1(c) + B2(c) − L(c),   L(c) = W1(c) + W2(c),
///
/// B_k(c) the spherical cap of ball k below c ([`ball_volume_below`]), L(c) the lens
/// ball1 ∩ ball2 below c. The radical plane (where the two spheres' powers are equal,
/// containing their intersection circle) splits the lens into ball 1's part beyond it
/// (towards c2) and ball 2's part beyond it (towards c1): W_k(c) is ball k cut by two
/// half-spaces, the radical plane's and z < c ([`LensPart`]). Nested balls (d ≤ |r1 −
/// r2|) are the larger ball alone, disjoint ones (d ≥ r1 + r2) have no lens.
#[derive(Clone, Copy, Debug)]
struct UnionBelow {
    z: [f64; 2],
    r: [f64; 2],
    /// The balls that count: 1 if one holds the other (then `z[0]`, `r[0]` are the
    /// larger's), else 2.
    balls: usize,
    /// Each ball's part of the lens, if the balls overlap without nesting.
    lens: Option<[LensPart; 2]>,
}

impl UnionBelow {
    fn new(pair: &BallPair) -> UnionBelow {
        let ([z1, z2], [r1, r2], s) = (pair.z, pair.r, pair.horizontal);
        let delta = z2 - z1;
        let d = s.hypot(delta);
        if d <= (r1 - r2).abs() {
            let k = usize::from(r2 > r1);
            return UnionBelow {
                z: [pair.z[k], 0.0],
                r: [pair.r[k], 0.0],
                balls: 1,
                lens: None,
            };
        }
        let lens = (d < r1 + r2).then(|| {
            // Cap heights of the lens on either side of the radical plane, in factored
            // form (as `ball_overlap_volume`): no cancellation near tangency (gap → 0) or
            // nesting (r2 − r1 + d → 0).
            let gap = r1 + r2 - d;
            let h1 = gap * (r2 - r1 + d) / (2.0 * d);
            let h2 = gap * (r1 - r2 + d) / (2.0 * d);
            // γ1: angle between ball 1's downward vertical and its normal (s, δ)/d.
            let gamma1 = s.atan2(-delta);
            [
                LensPart::new(z1, r1, h1, s / d, delta / d, gamma1),
                LensPart::new(z2, r2, h2, s / d, -delta / d, PI - gamma1),
            ]
        });
        UnionBelow {
            z: pair.z,
            r: pair.r,
            balls: 2,
            lens,
        }
    }

    /// U(c) (m³).
    #[inline]
    fn below(&self, c: f64) -> f64 {
        let mut v = ball_volume_below(self.r[0], c - self.z[0]);
        if self.balls == 2 {
            v += ball_volume_below(self.r[1], c - self.z[1]);
        }
        if let Some([w1, w2]) = &self.lens {
            v -= w1.below(c) + w2.below(c);
        }
        v
    }

    /// U(+∞): the union's volume, V1 + V2 − lens (eq 5.2), the lens as its two caps.
    fn total(&self) -> f64 {
        self.below(f64::INFINITY)
    }
}

/// One ball's part of a lens: the ball (centre height `z`, radius r) cut by the radical
/// plane, kept on the other ball's side, then by the plane z = c. In the ball's unit
/// coordinates (lengths / r; volumes × r³ on the way out), in the vertical plane through
/// both centres, with x horizontal towards the other centre and y = (z − z_k)/r: the
/// radical plane is n·w = p with n = (nx, ny), nx ≥ 0, p = 1 − h/r, and the face
/// is y = c. Integrating the ball across that plane leaves the 2-D integral
///
///   W(c) = ∫∫_D 2 √(1 − |w|²) dA,   D = unit disc ∩ {n·w ≥ p} ∩ {y ≤ c},
///
/// of a radial function over a disc cut by two lines. The lines are not parallel unless
/// the composite's axis is vertical (nx = 0), and where they cross inside the disc
/// (the corner X) D is bounded by two segments from X and an arc:
/// [`LensPart::corner_volume`]. Otherwise each line's chord lies on one side of the
/// other line and D is empty, a spherical cap, or the disc less two disjoint caps.
#[derive(Clone, Copy, Debug)]
struct LensPart {
    z: f64,
    inv_r: f64,
    r3: f64,
    nx: f64,
    ny: f64,
    p: f64,
    /// Unit volume of the whole part: the cap π ĥ²(3 − ĥ)/3, ĥ = h/r.
    cap: f64,
    /// π − γ, γ ∈ [0, π] the angle from the downward vertical to n (the arc's constant;
    /// see [`LensPart::corner_volume`]).
    corner: f64,
    /// p (1 + a²/2), a² = ĥ(2 − ĥ) the squared half-chord of the radical line.
    p_term: f64,
}

/// Volume of the unit ball below y = c (−1 ≤ c ≤ 1): π (1 + c)²(2 − c)/3.
#[inline(always)]
fn unit_ball_below(c: f64) -> f64 {
    PI * (1.0 + c) * (1.0 + c) * (2.0 - c) / 3.0
}

impl LensPart {
    fn new(z: f64, r: f64, h: f64, nx: f64, ny: f64, gamma: f64) -> LensPart {
        let hh = h / r;
        LensPart {
            z,
            inv_r: 1.0 / r,
            r3: r * r * r,
            nx,
            ny,
            p: 1.0 - hh,
            cap: PI * hh * hh * (3.0 - hh) / 3.0,
            corner: PI - gamma,
            p_term: (1.0 - hh) * (1.0 + 0.5 * hh * (2.0 - hh)),
        }
    }

    /// W_k(c) (m³).
    #[inline]
    fn below(&self, c: f64) -> f64 {
        self.r3 * self.unit_below((c - self.z) * self.inv_r)
    }

    /// W(c) in unit coordinates (c = face height above the centre / r).
    fn unit_below(&self, c: f64) -> f64 {
        if c >= 1.0 {
            return self.cap;
        }
        if c <= -1.0 {
            return 0.0;
        }
        let (nx, ny, p) = (self.nx, self.ny, self.p);
        if nx == 0.0 {
            // Vertical axis: parallel planes, a difference of caps.
            return if ny > 0.0 {
                if c > p {
                    unit_ball_below(c) - unit_ball_below(p)
                } else {
                    0.0
                }
            } else {
                unit_ball_below(c.min(-p))
            };
        }
        // ρ² = 1 − c²: squared half-chord of the face. The lines cross at
        // X = (x, c), nx·x = p − ny·c; X is inside the disc iff x² < ρ².
        let rho2 = (1.0 - c) * (1.0 + c);
        let num = p - ny * c;
        if num * num < rho2 * nx * nx {
            return self.corner_volume(c, rho2, num / nx);
        }
        // The chords do not cross. The face's chord lies in the radical half-space iff
        // X is on its negative side (x < 0); the radical chord lies below the face iff
        // X is at its positive end along t = (−ny, nx) (s_X = (c − p·ny)/nx > 0).
        let face_chord_in_part = num < 0.0;
        let radical_chord_below = c - p * ny > 0.0;
        match (face_chord_in_part, radical_chord_below) {
            // D = disc below c less the disc outside the radical plane.
            (true, true) => unit_ball_below(c) + self.cap - 4.0 / 3.0 * PI,
            (true, false) => unit_ball_below(c),
            (false, true) => self.cap,
            (false, false) => 0.0,
        }
    }

    /// W(c) when the radical line and the face y = c cross at X = (x, c) inside the unit
    /// disc. D's boundary, counter-clockwise: X → E1 along the radical line (to its end
    /// below the face), the arc E1 → E2, E2 = (ρ, c) → X along the face. Splitting D
    /// into signed triangles and sectors from the centre O, an edge on a line at signed
    /// distance d from O, from the foot of the perpendicular to the point at signed
    /// position t along the line, contributes
    ///
    ///   G(d, t) = ⅔ [ −atan Φ(d, t) + d (1 + a²/2) asin(t/a) + d t w/2 ],
    ///   Φ = t d (d² + t²) / ((1 + w)(d² w + t²)),  a² = 1 − d²,  w = √(a² − t²)
    ///
    /// (the integral over the triangle of F(ρ) = ⅔(1 − (1 − ρ²)^{3/2}), the ball's
    /// volume over a disc of radius ρ per unit angle; −atan Φ is the polar angle ψ less
    /// atan(t/(d w)), written as one angle so that it vanishes with d), and the arc
    /// from angle θ1 to θ2 contributes ⅔ (θ2 − θ1). Here
    ///   W = G(p, −a) − G(p, s_X) + ⅔ Δθ + G(c, ρ) − G(c, x),
    /// with Δθ = α1 + α2 − γ, α1 = acos p and α2 = acos(−c) the half-angles of the arcs
    /// beyond each line. At the chord ends (w = 0) G's atan and asin are the angles
    /// atan(p/a) and atan(c/ρ), which cancel α1 and α2 against π/2 each; what is left:
    ///
    ///   W = ⅔ [ π − γ + atan Φ(p, s_X) + atan Φ(c, x)
    ///           − p (1 + a²/2)(π/2 + asin(s_X/a)) + c (1 + ρ²/2)(π/2 − asin(x/ρ))
    ///           − (p s_X + c x) w_X / 2 ],
    ///
    /// w_X = √(1 − |X|²) the sphere's height above X, common to both lines, and
    /// asin(t/a) = atan2(t, w_X). The two atan Φ are added as one angle, the argument
    /// of (M1 + i N1)(M2 + i N2) (Φ = N/M, M ≥ 0, the sum lies in (−π, π)). Every term
    /// is bounded by a few times the unit ball, so the round-off is a few ulps of r³
    /// whatever the pose; the square root's argument cancels near the circle, but W's
    /// derivative in w_X vanishes there (the cap edge has zero slope), so that does not
    /// propagate.
    #[inline]
    fn corner_volume(&self, c: f64, rho2: f64, x: f64) -> f64 {
        let p = self.p;
        let s = self.nx * c - self.ny * x;
        let w = (rho2 - x * x).max(0.0).sqrt();
        let phi = |d: f64, t: f64| (t * d * (d * d + t * t), (1.0 + w) * (d * d * w + t * t));
        let ((n1, m1), (n2, m2)) = (phi(p, s), phi(c, x));
        let turn = (n1 * m2 + n2 * m1).atan2(m1 * m2 - n1 * n2);
        let half_pi = 0.5 * PI;
        2.0 / 3.0
            * (self.corner + turn - self.p_term * (half_pi + s.atan2(w))
                + c * (1.0 + 0.5 * rho2) * (half_pi - x.atan2(w))
                - 0.5 * (p * s + c * x) * w)
    }
}

/// A grain as the slabs see it: one ball, or the union of two (a composite).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum SlabBody {
    /// Centre height `z` and radius `r` (m).
    Sphere {
        z: f64,
        r: f64,
    },
    Pair(BallPair),
}

/// Calls `visit(slab, volume)` for every slab `body` occupies, in increasing slab
/// order: the spherical-cap fast path [`for_each_slab`] for a sphere, the closed-form
/// union [`BallPair::for_each_slab`] for a composite (the lens counted once).
#[inline]
pub fn for_each_body_slab(body: &SlabBody, h: f64, n_slabs: usize, visit: impl FnMut(usize, f64)) {
    match body {
        SlabBody::Sphere { z, r } => for_each_slab(*z, *r, h, n_slabs, visit),
        SlabBody::Pair(pair) => pair.for_each_slab(h, n_slabs, visit),
    }
}
