//! Per-period statistics of summary.json (spec/run.md).

use std::f64::consts::PI;
use surfdem::observe::periods::{period_stats, Sample};

/// q = Q sin(2πt/T) + q̄ sampled n times a period over two periods: net flux q̄,
/// onshore and offshore transport ±QT/π + q̄-shares, half-cycle transports, peak Q + q̄;
/// u = cos gives ⟨u³⟩ = 0; the first period is flagged transient.
#[test]
fn sinusoidal_flux_gives_the_analytic_period_statistics() {
    let (t_wave, n, q_amp) = (6.0, 600, 0.8);
    let dt = t_wave / n as f64;
    let samples: Vec<Sample> = (0..2 * n)
        .map(|i| {
            let t = i as f64 * dt;
            let w = 2.0 * PI * t / t_wave;
            Sample {
                t,
                u: w.cos(),
                a: -w.sin() * 2.0 * PI / t_wave,
                q: q_amp * w.sin(),
            }
        })
        .collect();
    let p = period_stats(&samples, dt, t_wave);
    assert_eq!(p.len(), 2);
    assert!(p[0].transient && !p[1].transient);
    for s in &p {
        // Riemann sums of a smooth periodic function over whole periods are exact to
        // round-off; half periods of sin carry O(dt) error from the end points (sin = 0 there, so ~1e-15).
        assert!(s.net_flux_kg_m_s.abs() < 1e-12);
        let half = q_amp * t_wave / PI;
        assert!(
            (s.onshore_transport_kg_m - half).abs() < 1e-4 * half,
            "{}",
            s.onshore_transport_kg_m
        );
        assert!((s.offshore_transport_kg_m + half).abs() < 1e-4 * half);
        assert!((s.first_half_transport_kg_m - half).abs() < 1e-4 * half);
        assert!((s.second_half_transport_kg_m + half).abs() < 1e-4 * half);
        assert!((s.peak_flux_kg_m_s.abs() - q_amp).abs() < 1e-9);
        assert!(s.mean_u_cubed_m3_s3.unwrap().abs() < 1e-12);
    }
}
