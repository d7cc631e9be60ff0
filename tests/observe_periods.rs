//! Per-period statistics of summary.json (spec/run.md).

use std::f64::consts::PI;
use surfdem::observe::periods::{period_stats, Sample};

/// Two periods of u∞ = cos w, w = 2πt/T, sampled n times a period, with a∞ = du∞/dt and
/// the fluxes q(w), q_y(w).
fn cosine_wave(
    t_wave: f64,
    n: usize,
    q: impl Fn(f64) -> f64,
    q_y: impl Fn(f64) -> f64,
) -> Vec<Sample> {
    let dt = t_wave / n as f64;
    (0..2 * n)
        .map(|i| {
            let t = i as f64 * dt;
            let w = 2.0 * PI * t / t_wave;
            Sample {
                t,
                u: w.cos(),
                a: -w.sin() * 2.0 * PI / t_wave,
                q: q(w),
                q_y: q_y(w),
                sorting: 0.0,
                sheet_d50: 0.0,
            }
        })
        .collect()
}

/// q = Q sin(2πt/T) sampled n times a period over two periods: net flux 0, onshore and
/// offshore transport ±QT/π, half-cycle transports, peak Q (onshore +Q, offshore −Q);
/// across the flow q_y = q̄_y + Q sin gives eq 4.2's q_t = −q̄_y T (along z′ = −y) and its fraction
/// q_t/q_c = −q̄_y π/(2Q) of the total transport q_c = 2QT/π; u = cos gives
/// ⟨u³⟩ = 0; the first period is flagged transient.
#[test]
fn sinusoidal_flux_gives_the_analytic_period_statistics() {
    let (t_wave, n, q_amp, q_y_mean) = (6.0, 600, 0.8, -0.03);
    let dt = t_wave / n as f64;
    let samples = cosine_wave(
        t_wave,
        n,
        |w| q_amp * w.sin(),
        |w| q_y_mean + q_amp * w.sin(),
    );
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
        // ∫|q| over a period is both halves' magnitudes: 2QT/π.
        assert!((s.total_transport_kg_m - 2.0 * half).abs() < 1e-4 * half);
        // The mean's integral is exact; the sine's is round-off over a whole period.
        let q_t = -q_y_mean * t_wave;
        assert!(
            (s.transverse_transport_kg_m - q_t).abs() < 1e-12,
            "{}",
            s.transverse_transport_kg_m
        );
        let fraction = s.transverse_fraction.unwrap();
        assert!((fraction - q_t / (2.0 * half)).abs() < 1e-4 * fraction.abs());
        assert!((s.first_half_transport_kg_m - half).abs() < 1e-4 * half);
        assert!((s.second_half_transport_kg_m + half).abs() < 1e-4 * half);
        assert!((s.peak_flux_kg_m_s.abs() - q_amp).abs() < 1e-9);
        // Samples fall on the crests (n divisible by 4): the extremes are ±Q to round-off.
        assert!((s.peak_onshore_flux_kg_m_s - q_amp).abs() < 1e-12);
        assert!((s.peak_offshore_flux_kg_m_s + q_amp).abs() < 1e-12);
        assert!(s.mean_u_cubed_m3_s3.unwrap().abs() < 1e-12);
    }
}

/// The peak onshore flux of §4.3.2.3 is the largest q_x, not the signed extreme: with a
/// stronger offshore lobe (q = 0.5 sin onshore, 0.9 sin offshore, as the sawtooth on
/// β = +10°) the peak flux is −0.9 but the onshore peak 0.5; a period with no offshore
/// flux (q = 0.5 max(sin, 0)) has an offshore peak of 0, not of its smallest positive q.
#[test]
fn onshore_and_offshore_peaks_are_the_largest_and_smallest_flux() {
    let (t_wave, n) = (6.0, 600);
    let dt = t_wave / n as f64;
    let samples: Vec<Sample> = (0..2 * n)
        .map(|i| {
            let t = i as f64 * dt;
            let w = (2.0 * PI * t / t_wave).sin();
            let offshore = if i < n { 0.9 } else { 0.0 };
            Sample {
                t,
                u: w,
                a: 0.0,
                q: if w > 0.0 { 0.5 * w } else { offshore * w },
                q_y: 0.0,
                sorting: 0.0,
                sheet_d50: 0.0,
            }
        })
        .collect();
    let p = period_stats(&samples, dt, t_wave);
    // The crests are samples (n divisible by 4): extremes exact to round-off.
    let close = |a: f64, b: f64| (a - b).abs() < 1e-12;
    assert!(close(p[0].peak_flux_kg_m_s, -0.9), "{:?}", p[0]);
    assert!(close(p[0].peak_onshore_flux_kg_m_s, 0.5), "{:?}", p[0]);
    assert!(close(p[0].peak_offshore_flux_kg_m_s, -0.9), "{:?}", p[0]);
    assert!(close(p[1].peak_onshore_flux_kg_m_s, 0.5), "{:?}", p[1]);
    assert_eq!(p[1].peak_offshore_flux_kg_m_s, 0.0, "{:?}", p[1]);
}

/// The seed's incipient-motion criterion (§4.4.2): u = sin(2πt/T); the flux follows the
/// flow once |u| exceeds a threshold u_c: q = Q (|u| − u_c) sign(u) for |u| > u_c, else 0.
/// The first sample with q beyond 0.1 in the flow's direction sits where
/// |u| = u_c + 0.1/Q, so the reported u∞ is that value to within one sample's change of u.
#[test]
fn onset_is_u_inf_where_the_flux_first_exceeds_0_1_in_each_half_cycle() {
    let (t_wave, n) = (6.0, 6000);
    let dt = t_wave / n as f64;
    // Onshore: u_c = 0.5, Q = 1 → onset at u = 0.6; offshore: u_c = 0.7, Q = 0.5 → −0.9;
    // a third period whose flux stays below 0.1 offshore has no offshore onset.
    let samples: Vec<Sample> = (0..3 * n)
        .map(|i| {
            let t = i as f64 * dt;
            let u = (2.0 * PI * t / t_wave).sin();
            let (uc, q_amp) = if u > 0.0 { (0.5, 1.0) } else { (0.7, 0.5) };
            let q_amp = if i >= 2 * n && u < 0.0 { 0.2 } else { q_amp };
            let q = if u.abs() > uc {
                q_amp * (u.abs() - uc) * u.signum()
            } else {
                0.0
            };
            Sample {
                t,
                u,
                a: 0.0,
                q,
                q_y: 0.0,
                sorting: 0.0,
                sheet_d50: 0.0,
            }
        })
        .collect();
    let p = period_stats(&samples, dt, t_wave);
    // |du| per sample ≤ 2π dt / T = 1.05e-3.
    let step = 2.0 * PI * dt / t_wave;
    for s in &p[..2] {
        let on = s.onset_onshore_u_m_s.unwrap();
        let off = s.onset_offshore_u_m_s.unwrap();
        assert!(on > 0.6 && on - 0.6 <= step, "{on}");
        assert!(off < -0.9 && -0.9 - off <= step, "{off}");
    }
    assert!(p[2].onset_onshore_u_m_s.is_some());
    assert_eq!(p[2].onset_offshore_u_m_s, None); // 0.2 × (1 − 0.7) = 0.06 < 0.1
}

/// The seed's half-period protocol (§3.3.2, spec/wave-statistics.md) on hand-built runs.
/// A sine flow u = sin(2πt/T) with flux q = Q_k sin(2πt/T) in half period k (k = 0, 1, …):
/// every half flows, so period 0 counts only its second half; the transport along the flow
/// of half k is (2 Q_k T/π)·(1/2)·… = Q_k T/π in magnitude, positive for both signs of u
/// (sand moving with the flow). King's pulses (u = 0 in each second half) count only the
/// pulses after the first. Tolerance: the midpoint-free Riemann sum of sin over a half
/// period is exact to O(dt²)·QT ≈ 1e-5 relative at 600 samples a period.
#[test]
fn half_period_protocol_counts_flowing_halves_after_the_first() {
    use surfdem::observe::periods::half_period_mean;
    let (t_wave, n) = (5.0, 600);
    let dt = t_wave / n as f64;
    let amplitudes = [9.0, 1.0, 2.0, 3.0, 4.0, 5.0]; // per half period; the first is excluded
    let run = |pulse: bool| -> Vec<Sample> {
        (0..3 * n)
            .map(|i| {
                let t = i as f64 * dt;
                let w = (2.0 * PI * t / t_wave).sin();
                let half = i / (n / 2);
                let u = if pulse && half % 2 == 1 { 0.0 } else { w };
                Sample {
                    t,
                    u,
                    a: 0.0,
                    q: amplitudes[half] * w,
                    q_y: 0.0,
                    sorting: 0.0,
                    sheet_d50: 0.0,
                }
            })
            .collect()
    };
    let unit = t_wave / PI; // ∫ |sin(2πt/T)| over a half period
    let close = |a: f64, b: f64| (a - b).abs() < 1e-4 * b.abs();

    let p = period_stats(&run(false), dt, t_wave);
    assert_eq!(
        p.iter().map(|s| s.counted_half_periods).collect::<Vec<_>>(),
        [1, 2, 2]
    );
    assert!(close(p[0].half_period_transport_kg_m.unwrap(), 1.0 * unit));
    assert!(close(p[1].half_period_transport_kg_m.unwrap(), 2.5 * unit));
    let (count, mean) = half_period_mean(&p).unwrap();
    assert_eq!(count, 5);
    assert!(close(mean, 3.0 * unit), "{mean} vs {}", 3.0 * unit);

    // King's pulses: halves 1, 3, 5 carry no flow (their flux is ignored), so the pulses of
    // periods 1 and 2 count: (2 + 4)/2.
    let p = period_stats(&run(true), dt, t_wave);
    assert_eq!(
        p.iter().map(|s| s.counted_half_periods).collect::<Vec<_>>(),
        [0, 1, 1]
    );
    assert_eq!(p[0].half_period_transport_kg_m, None);
    let (count, mean) = half_period_mean(&p).unwrap();
    assert_eq!(count, 2);
    assert!(close(mean, 3.0 * unit));
    assert_eq!(half_period_mean(&p[..1]), None);
}

/// Seed Fig. 4.4 top: q_t over the period's net transport. q = Q0 + Q sin(2πt/T) moves
/// Q0 T net (the sine's whole periods cancel to round-off) and q_y = q̄_y gives
/// q_t = −q̄_y T, so the fraction is −q̄_y / Q0 in every period, whatever Q, and keeps
/// q_t's sign when the net runs offshore; a period with no flux at all gives None.
#[test]
fn transverse_net_fraction_is_q_t_over_the_net_transport() {
    let (t_wave, n, q0, q_amp, q_y_mean) = (6.0, 600, 0.05, 0.8, -0.01);
    let dt = t_wave / n as f64;
    let series =
        |q0: f64, q_amp: f64, q_y: f64| cosine_wave(t_wave, n, |w| q0 + q_amp * w.sin(), |_| q_y);
    for s in period_stats(&series(q0, q_amp, q_y_mean), dt, t_wave) {
        let fraction = s.transverse_net_fraction.unwrap();
        // Sums of 600 terms of size ≤ 0.85: round-off ~1e-13 on a net of 0.3, so ~1e-13
        // relative on the fraction of 0.2; 1e-11 leaves a hundredfold margin.
        assert!(
            (fraction - (-q_y_mean / q0)).abs() < 1e-11,
            "{fraction} against {} ({:e} off)",
            -q_y_mean / q0,
            fraction + q_y_mean / q0
        );
    }
    // Offshore net flux: the fraction keeps q_t's sign (down the slope), not the net's.
    for s in period_stats(&series(-q0, q_amp, q_y_mean), dt, t_wave) {
        assert!((s.transverse_net_fraction.unwrap() - (-q_y_mean / q0)).abs() < 1e-11);
    }
    for s in period_stats(&series(0.0, 0.0, 0.0), dt, t_wave) {
        assert_eq!(s.transverse_net_fraction, None);
        assert_eq!(s.transverse_fraction, None);
    }
}
