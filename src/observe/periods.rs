//! Per-wave-period statistics of a flux time series (summary.json; seed §§2.4, 3.4).
//!
//! Samples are the flux.csv rows (uniform cadence Δt). For each complete period
//! [kT, (k+1)T): net flux ⟨q_x⟩, onshore and offshore transport ∫ q_x± dt (kg m⁻¹),
//! peak flux (the signed q_x of largest magnitude), transport in each half cycle (King's
//! half-sine pulses put all forcing in the first), and the forcing statistics ⟨u³⟩,
//! a_spike (eq 3.17) and impulse (eq 3.15) from the sampled u∞ and a∞
//! (`theory::wave_stats`). Period 0 is flagged transient: the seed discards the first
//! half period for the size sorting of the initial bed.

use crate::theory::wave_stats::WaveStats;
use serde::Serialize;

/// One flux.csv sample used by the statistics.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Sample {
    pub t: f64,
    pub u: f64,
    pub a: f64,
    pub q: f64,
}

/// Statistics of one wave period.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct PeriodStats {
    pub period: usize,
    pub t_start_s: f64,
    pub transient: bool,
    pub net_flux_kg_m_s: f64,
    pub onshore_transport_kg_m: f64,
    pub offshore_transport_kg_m: f64,
    pub peak_flux_kg_m_s: f64,
    pub first_half_transport_kg_m: f64,
    pub second_half_transport_kg_m: f64,
    pub mean_u_cubed_m3_s3: Option<f64>,
    pub a_spike_m_s2: Option<f64>,
    pub impulse_m_s: Option<f64>,
}

/// Statistics of every complete period of length `period` in `samples` taken every `dt`.
pub fn period_stats(samples: &[Sample], dt: f64, period: f64) -> Vec<PeriodStats> {
    let per = (period / dt).round() as usize;
    if per == 0 {
        return Vec::new();
    }
    samples
        .chunks_exact(per)
        .enumerate()
        .map(|(k, s)| {
            let q: Vec<f64> = s.iter().map(|x| x.q).collect();
            let half = per / 2;
            let integral = |x: &[f64]| x.iter().sum::<f64>() * dt;
            let peak = q
                .iter()
                .cloned()
                .fold(0.0, |m: f64, x| if x.abs() > m.abs() { x } else { m });
            let u: Vec<f64> = s.iter().map(|x| x.u).collect();
            let a: Vec<f64> = s.iter().map(|x| x.a).collect();
            let wave = WaveStats::from_samples(&u, &a, dt).ok();
            PeriodStats {
                period: k,
                t_start_s: s[0].t,
                transient: k == 0,
                net_flux_kg_m_s: integral(&q) / (per as f64 * dt),
                onshore_transport_kg_m: q.iter().filter(|&&x| x > 0.0).sum::<f64>() * dt,
                offshore_transport_kg_m: q.iter().filter(|&&x| x < 0.0).sum::<f64>() * dt,
                peak_flux_kg_m_s: peak,
                first_half_transport_kg_m: integral(&q[..half]),
                second_half_transport_kg_m: integral(&q[half..]),
                mean_u_cubed_m3_s3: wave.map(|w| w.u3),
                a_spike_m_s2: wave.and_then(|w| w.a_spike),
                impulse_m_s: wave.and_then(|w| w.impulse.map(|i| i.value)),
            }
        })
        .collect()
}
