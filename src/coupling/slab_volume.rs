//! Volume of a grain inside each fluid slab, for the slab concentrations N_i and
//! the volume weights of eq 3.12's forces: exact spherical-cap differences for a
//! sphere; for a composite (union of two overlapping balls, seed §5.2) the integral
//! of the union's horizontal cross-section by piecewise Gauss–Legendre quadrature
//! (spec/coupling.md, "Composite particles").
//!
//! The slabs tile 0 ≤ z < n·h. A grain's volume below z = 0 (a contact overlap
//! with the bottom plane) is counted in the bottom slab, and its volume above the
//! top of the stack in the top slab, so the weights of every grain sum to its
//! full volume and the equal-and-opposite forces conserve momentum exactly.

use nalgebra::Vector3;
use std::f64::consts::PI;
use std::sync::OnceLock;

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
/// apart (the lens subtracted in A = A1 + A2 − lens, eq 3.12's V for a composite):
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

/// Gauss–Legendre points on each sub-piece of the one piece of A(z) that is not a
/// polynomial (both discs present and crossing; [`BallPair::pieces`]). There, after
/// the endpoint map and the geometric cuts, every integrand is analytic on a Bernstein
/// ellipse clear of its interval, so the rule converges geometrically. Measured on
/// 20 000 random composites (R2:R1 in [0.05, 1], γ2 in [0, π], any orientation and
/// height, 5 slabs), worst |Σ slabs / V − 1|: 8 points 5.8e-9, 12 points 8.0e-13,
/// 16 and 20 points 1.7e-15 (round-off). 20 keeps the 1e-12 requirement with three
/// orders of margin. (Without the geometric cuts, 20 points give 1.3e-9: poles just
/// outside the crossing piece, as for two nearly equal spheres side by side, stall it.)
const CROSSING_POINTS: usize = 20;

/// Nodes and weights of the `N`-point Gauss–Legendre rule on [−1, 1]: the roots of
/// the Legendre polynomial P_N by Newton's method from x ≈ cos(π(i + 3/4)/(N + 1/2)),
/// with P_N from the three-term recurrence k P_k = (2k − 1) x P_{k−1} − (k − 1) P_{k−2},
/// P_N' = N (x P_N − P_{N−1})/(x² − 1), and weights 2/((1 − x²) P_N'²).
fn gauss_legendre<const N: usize>() -> ([f64; N], [f64; N]) {
    let (mut nodes, mut weights) = ([0.0; N], [0.0; N]);
    let legendre = |x: f64| {
        let (mut p_prev, mut p) = (1.0, x);
        for k in 2..=N {
            let kf = k as f64;
            (p_prev, p) = (p, ((2.0 * kf - 1.0) * x * p - (kf - 1.0) * p_prev) / kf);
        }
        (p, N as f64 * (x * p - p_prev) / (x * x - 1.0))
    };
    for i in 0..N.div_ceil(2) {
        let mut x = (PI * (i as f64 + 0.75) / (N as f64 + 0.5)).cos();
        for _ in 0..100 {
            let (p, dp) = legendre(x);
            let step = p / dp;
            x -= step;
            if step.abs() <= 1e-16 {
                break;
            }
        }
        let (_, dp) = legendre(x);
        let w = 2.0 / ((1.0 - x * x) * dp * dp);
        (nodes[i], nodes[N - 1 - i]) = (x, -x);
        (weights[i], weights[N - 1 - i]) = (w, w);
    }
    if N % 2 == 1 {
        nodes[N / 2] = 0.0;
    }
    (nodes, weights)
}

/// The 24-point rule, computed once.
fn crossing_rule() -> &'static ([f64; CROSSING_POINTS], [f64; CROSSING_POINTS]) {
    static RULE: OnceLock<([f64; CROSSING_POINTS], [f64; CROSSING_POINTS])> = OnceLock::new();
    RULE.get_or_init(gauss_legendre::<CROSSING_POINTS>)
}

/// Two overlapping balls in space as the slabs see them (a composite particle, seed
/// §5.2): centre heights, radii, and the horizontal distance between the centres
/// (constant in z, so the discs cut by a horizontal plane keep that distance).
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

    /// Squared radius of ball k's disc at height `z` (≤ 0 where the plane misses it).
    #[inline]
    fn disc_radius_squared(&self, k: usize, z: f64) -> f64 {
        let dz = z - self.z[k];
        (self.r[k] - dz) * (self.r[k] + dz)
    }

    /// A(z): area of the union of the two discs cut by the plane at height `z`,
    /// A1 + A2 − lens (the integrand of the union volume).
    pub fn cross_section(&self, z: f64) -> f64 {
        let p1 = self.disc_radius_squared(0, z).max(0.0);
        let p2 = self.disc_radius_squared(1, z).max(0.0);
        PI * (p1 + p2) - disc_overlap_area(self.horizontal, p1.sqrt(), p2.sqrt())
    }

    /// Whether the discs at height `z` cross (neither disjoint nor nested): the only
    /// regime where A(z) is not a quadratic polynomial in z.
    fn discs_cross(&self, z: f64) -> bool {
        let (p1, p2) = (
            self.disc_radius_squared(0, z),
            self.disc_radius_squared(1, z),
        );
        if p1 <= 0.0 || p2 <= 0.0 {
            return false;
        }
        let (a, b, s) = (p1.sqrt(), p2.sqrt(), self.horizontal);
        s < a + b && s > (a - b).abs()
    }

    /// Heights where A(z) has a kink, sorted: the poles z_k ± r_k (a disc appears or
    /// vanishes) and, when the two sphere surfaces intersect, the top and bottom of
    /// their intersection circle, where the discs are tangent (the lens formula's
    /// regime changes). With D the centre distance, δ = z2 − z1 and
    /// m = D² + r1² − r2², that circle lies at distance m/(2D) from c1 along the axis
    /// and has radius √(4D²r1² − m²)/(2D), so its extreme heights are
    /// z1 + δm/(2D²) ± s√(4D²r1² − m²)/(2D²) (s = horizontal distance): the two roots
    /// of the quadratic Heron product (ρ1 + ρ2)² − s²)(s² − (ρ1 − ρ2)²) = 0 in z.
    fn kinks(&self) -> ([f64; 6], usize) {
        let ([z1, z2], [r1, r2], s) = (self.z, self.r, self.horizontal);
        let mut k = [z1 - r1, z1 + r1, z2 - r2, z2 + r2, 0.0, 0.0];
        let mut n = 4;
        let delta = z2 - z1;
        let d2 = s * s + delta * delta;
        let d = d2.sqrt();
        if d > (r1 - r2).abs() && d < r1 + r2 {
            let m = d2 + (r1 - r2) * (r1 + r2);
            // 4D²r1² − m² = (2Dr1 − m)(2Dr1 + m), = −((D − r1)² − r2²)((D + r1)² − r2²).
            let disc = ((r2 - d + r1) * (r2 + d - r1) * ((d + r1) * (d + r1) - r2 * r2)).max(0.0);
            let (centre, half) = (z1 + delta * m / (2.0 * d2), s * disc.sqrt() / (2.0 * d2));
            k[4] = centre - half;
            k[5] = centre + half;
            n = 6;
        }
        k[..n].sort_by(f64::total_cmp);
        (k, n)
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
    /// Each slab's volume is ∫ A(z) dz over the slab, split at the kinks of A(z)
    /// (`BallPair::kinks`) so that each piece has one formula; `BallPair::pieces`
    /// gives the rule used on each (spec/coupling.md).
    pub fn for_each_slab(&self, h: f64, n_slabs: usize, mut visit: impl FnMut(usize, f64)) {
        let (pieces, n_pieces) = self.pieces();
        let pieces = &pieces[..n_pieces];
        let (lo, hi) = (pieces[0].from, pieces[n_pieces - 1].to);
        let top = n_slabs - 1;
        let slab_of = |height: f64| slab_index(height, h, top);
        let mut first_piece = 0;
        for i in slab_of(lo)..=slab_of(hi) {
            let lower = if i == 0 { lo } else { lo.max(i as f64 * h) };
            let upper = if i == top {
                hi
            } else {
                hi.min((i + 1) as f64 * h)
            };
            let mut v = 0.0;
            for (k, piece) in pieces.iter().enumerate().skip(first_piece) {
                if piece.from >= upper {
                    break;
                }
                let (from, to) = (piece.from.max(lower), piece.to.min(upper));
                if to > from {
                    v += self.integral(piece, from, to);
                }
                if piece.to <= upper {
                    first_piece = k + 1;
                }
            }
            if v > 0.0 {
                visit(i, v);
            }
        }
    }

    /// The integration pieces of A(z), in increasing z, covering [min(z_k − r_k),
    /// max(z_k + r_k)]:
    /// * between kinks where A is a quadratic (no disc, one disc, disjoint or nested
    ///   discs): 2-point Gauss–Legendre, exact;
    /// * the piece [t1, t2] where the discs cross. There A behaves like (z − t)^{3/2}
    ///   at the tangency heights t (the lens grows as its half-chord cubed), and its
    ///   only other singularities are the poles z_k ± r_k (log-type, from the segment
    ///   angles), which lie outside [t1, t2] but can be arbitrarily close to it (two
    ///   nearly equal spheres side by side). The piece is cut geometrically towards
    ///   each end, the first cut at the distance δ from that end to the nearest pole and
    ///   each next sub-piece twice as long, so every sub-piece is at least its own
    ///   length (half of it for the middle one) away from a pole; the two sub-pieces
    ///   touching t1 or t2 are mapped by z = a + (b − a) sin²(πθ/2), θ ∈ [0, 1],
    ///   which turns (z − a)^{k/2} into sin^k(πθ/2) (analytic). Every sub-piece's
    ///   integrand is then analytic on a Bernstein ellipse well clear of the interval,
    ///   so [`CROSSING_POINTS`]-point Gauss–Legendre converges geometrically.
    fn pieces(&self) -> ([Piece; MAX_PIECES], usize) {
        let (kinks, n_kinks) = self.kinks();
        let mut out = [Piece {
            from: 0.0,
            to: 0.0,
            rule: Rule::Quadratic,
        }; MAX_PIECES];
        let mut n = 0;
        let mut push = |from: f64, to: f64, rule: Rule| {
            out[n] = Piece { from, to, rule };
            n += 1;
        };
        for w in kinks[..n_kinks].windows(2) {
            let (a, b) = (w[0], w[1]);
            if b <= a {
                continue;
            }
            if !self.discs_cross(0.5 * (a + b)) {
                push(a, b, Rule::Quadratic);
                continue;
            }
            let poles = [
                self.z[0] - self.r[0],
                self.z[0] + self.r[0],
                self.z[1] - self.r[1],
                self.z[1] + self.r[1],
            ];
            let len = b - a;
            // Distance to the nearest pole, floored at 2⁻³⁰ (b − a): at most 30 cuts
            // per end (a pole *at* a tangency height is a degenerate case of measure
            // zero whose log singularity has a vanishing amplitude).
            let gap = |x: f64| {
                poles
                    .iter()
                    .map(|p| (p - x).abs())
                    .fold(f64::INFINITY, f64::min)
                    .max(len * GRADING_FLOOR)
            };
            let mid = 0.5 * (a + b);
            let mut right_cuts = [0.0; GRADING_LEVELS];
            let mut n_right = 0;
            let (mut x, mut step) = (b, gap(b));
            while x - step > mid && n_right < GRADING_LEVELS {
                x -= step;
                right_cuts[n_right] = x;
                n_right += 1;
                step *= 2.0;
            }
            let (mut x, mut step) = (a, gap(a));
            let mut from = a;
            let mut n_left = 0;
            while x + step < mid && n_left < GRADING_LEVELS {
                x += step;
                push(from, x, if from == a { Rule::Mapped } else { Rule::Plain });
                from = x;
                n_left += 1;
                step *= 2.0;
            }
            for &cut in right_cuts[..n_right].iter().rev() {
                let touches = from == a;
                push(from, cut, if touches { Rule::Mapped } else { Rule::Plain });
                from = cut;
            }
            push(from, b, Rule::Mapped); // touches t2
        }
        (out, n)
    }

    /// ∫ A(z) dz over [from, to] ⊂ [piece.from, piece.to] with the piece's rule.
    fn integral(&self, piece: &Piece, from: f64, to: f64) -> f64 {
        let (nodes, weights) = crossing_rule();
        match piece.rule {
            Rule::Quadratic => {
                // 2-point Gauss–Legendre, nodes ±1/√3: exact for the quadratic A(z).
                let (mid, half) = (0.5 * (from + to), 0.5 * (to - from));
                let off = half / 3f64.sqrt();
                half * (self.cross_section(mid - off) + self.cross_section(mid + off))
            }
            Rule::Plain => {
                let (mid, half) = (0.5 * (from + to), 0.5 * (to - from));
                let sum: f64 = nodes
                    .iter()
                    .zip(weights)
                    .map(|(x, w)| w * self.cross_section(mid + half * x))
                    .sum();
                half * sum
            }
            Rule::Mapped => {
                let (a, len) = (piece.from, piece.to - piece.from);
                let theta = |z: f64| 2.0 / PI * ((z - a) / len).clamp(0.0, 1.0).sqrt().asin();
                let (t0, t1) = (theta(from), theta(to));
                let (mid, half) = (0.5 * (t0 + t1), 0.5 * (t1 - t0));
                let mut sum = 0.0;
                for (x, w) in nodes.iter().zip(weights) {
                    let t = mid + half * x;
                    let s = (0.5 * PI * t).sin();
                    let jacobian = len * 0.5 * PI * (PI * t).sin();
                    sum += w * self.cross_section(a + len * s * s) * jacobian;
                }
                half * sum
            }
        }
    }
}

/// How a piece of A(z) is integrated (see [`BallPair::pieces`]).
#[derive(Clone, Copy, Debug)]
enum Rule {
    /// A is a quadratic: 2-point Gauss–Legendre.
    Quadratic,
    /// Analytic, no endpoint singularity: [`CROSSING_POINTS`]-point Gauss–Legendre.
    Plain,
    /// Endpoint singularity (z − t)^{3/2}: sin² map, then Gauss–Legendre in θ.
    Mapped,
}

#[derive(Clone, Copy, Debug)]
struct Piece {
    from: f64,
    to: f64,
    rule: Rule,
}

/// Most geometric cuts towards one end of the crossing piece.
const GRADING_LEVELS: usize = 30;
/// 2⁻³⁰: the smallest first cut relative to the crossing piece.
const GRADING_FLOOR: f64 = 1.0 / (1u64 << 30) as f64;
/// 5 quadratic pieces (6 kinks) plus the crossing piece cut at most 2 × 30 times.
const MAX_PIECES: usize = 5 + 2 * GRADING_LEVELS + 1;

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
/// order: the spherical-cap fast path [`for_each_slab`] for a sphere, the union
/// quadrature [`BallPair::for_each_slab`] for a composite (the lens counted once).
#[inline]
pub fn for_each_body_slab(body: &SlabBody, h: f64, n_slabs: usize, visit: impl FnMut(usize, f64)) {
    match body {
        SlabBody::Sphere { z, r } => for_each_slab(*z, *r, h, n_slabs, visit),
        SlabBody::Pair(pair) => pair.for_each_slab(h, n_slabs, visit),
    }
}
