//! Composite Gauss–Legendre quadrature, shared by the waveform impulse (eq 3.15,
//! `wave_stats`) and a composite's orientation-averaged projected area
//! (`coupling::grain_force`).

/// 5-point Gauss–Legendre nodes ±√(5 ∓ 2√(10/7))/3, 0 and weights (322 ± 13√70)/900, 128/225 on [−1, 1].
const GAUSS_NODES: [f64; 5] = [
    -0.906_179_845_938_664,
    -0.538_469_310_105_683_1,
    0.0,
    0.538_469_310_105_683_1,
    0.906_179_845_938_664,
];
const GAUSS_WEIGHTS: [f64; 5] = [
    0.236_926_885_056_189_1,
    0.478_628_670_499_366_5,
    0.568_888_888_888_888_9,
    0.478_628_670_499_366_5,
    0.236_926_885_056_189_1,
];

/// ∫_a^b f by the 5-point Gauss–Legendre rule (exact for degree ≤ 9) on each of `panels`
/// equal panels, summed panel by panel in order.
pub fn gauss_legendre(f: impl Fn(f64) -> f64, a: f64, b: f64, panels: usize) -> f64 {
    let h = (b - a) / panels as f64;
    let mut value = 0.0;
    for p in 0..panels {
        let centre = a + (p as f64 + 0.5) * h;
        for (x, wt) in GAUSS_NODES.iter().zip(GAUSS_WEIGHTS) {
            value += wt * 0.5 * h * f(centre + 0.5 * h * x);
        }
    }
    value
}
