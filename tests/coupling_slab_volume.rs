//! Sphere volume per slab (src/coupling/slab_volume.rs) against Simpson quadrature,
//! which is exact here because the disc area π(r² − (ζ − z)²) is quadratic in ζ.
use proptest::prelude::*;
use std::f64::consts::PI;
use surfdem::coupling::slab_volume::{ball_volume_below, for_each_slab};

/// ∫ π(r² − (ζ − z)²) dζ over [a, b] ∩ [z − r, z + r] by Simpson's rule (exact for quadratics).
fn simpson_volume(z: f64, r: f64, a: f64, b: f64) -> f64 {
    let (lo, hi) = (a.max(z - r), b.min(z + r));
    if hi <= lo {
        return 0.0;
    }
    let area = |s: f64| PI * (r * r - (s - z) * (s - z));
    (hi - lo) / 6.0 * (area(lo) + 4.0 * area(0.5 * (lo + hi)) + area(hi))
}

#[test]
fn cap_formula_limits() {
    let r = 0.7;
    assert_eq!(ball_volume_below(r, -r), 0.0);
    let full = 4.0 / 3.0 * PI * r * r * r;
    assert!((ball_volume_below(r, r) - full).abs() < 1e-15 * full);
    assert!((ball_volume_below(r, 0.0) - full / 2.0).abs() < 1e-15 * full);
    assert_eq!(ball_volume_below(r, 5.0), ball_volume_below(r, r));
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 256, failure_persistence: None, ..ProptestConfig::default() })]

    /// Slab volumes sum to the grain volume, also for grains straddling slab
    /// boundaries, the bottom plane and the top of the stack; each slab's share
    /// equals the quadrature of its disc areas (bottom/top slabs unbounded).
    #[test]
    fn slab_volumes_sum_to_grain_volume_and_match_quadrature(
        z in -0.4e-3..12.4e-3f64, r in 0.2e-3..1.5e-3f64, h in 0.5e-3..2.0e-3f64,
    ) {
        let n = 6;
        let full = 4.0 / 3.0 * PI * r * r * r;
        let mut total = 0.0;
        let mut last = None;
        for_each_slab(z, r, h, n, |i, v| {
            let a = if i == 0 { f64::NEG_INFINITY } else { i as f64 * h };
            let b = if i == n - 1 { f64::INFINITY } else { (i + 1) as f64 * h };
            let q = simpson_volume(z, r, a, b);
            // Cap differences lose ~1e-15 relative to the full volume by cancellation.
            assert!((v - q).abs() < 1e-12 * full, "slab {i}: {v} vs {q}");
            assert!(last.is_none_or(|l| l < i), "slabs visited in increasing order");
            last = Some(i);
            total += v;
        });
        prop_assert!((total - full).abs() < 1e-12 * full, "sum {total} vs {full}");
    }
}
