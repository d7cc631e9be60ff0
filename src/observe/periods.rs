//! Per-wave-period statistics of a flux time series (summary.json; seed §§2.4, 3.4).
//!
//! Samples are the flux.csv rows (uniform cadence Δt). For each complete period
//! [kT, (k+1)T): net flux ⟨q_x⟩, onshore and offshore transport ∫ q_x± dt (kg m⁻¹) and
//! their magnitudes' sum ∫ |q_x| dt (the total transport of seed Fig. 3.7 and the q_c
//! of eq 4.2), the transverse transport q_t = −∫ q_y dt (eq 4.2's, along the seed's
//! transverse axis z′ = −y: positive down a slope α > 0, spec/bed-frame.md) and its
//! fraction q_t/q_c of the total (the ordinate of seed Fig. 4.4 bottom, k α by eq 4.2)
//! and q_t/|∫ q_x dt| of the net (Fig. 4.4 top),
//! peak flux (the signed q_x of largest magnitude) and the peak onshore and offshore
//! fluxes (largest and smallest q_x, 0 if none; §4.3.2.3 compares onshore peaks across
//! slopes), transport in each half cycle (King's
//! half-sine pulses put all forcing in the first), and the forcing statistics ⟨u³⟩,
//! a_spike (eq 3.17) and impulse (eq 3.15) from the sampled u∞ and a∞
//! (`theory::wave_stats`), and the seed's incipient-motion points (§4.4.2): in the
//! onshore (u∞ > 0) and the offshore (u∞ < 0) part of each period, u∞ at the first
//! sample whose flux exceeds [`ONSET_FLUX`] in the direction of the flow. Period 0 is
//! flagged transient: the seed discards the first half period for the size sorting of
//! the initial bed.
//!
//! The seed's King protocol (§3.3.2: "mean rates calculated from at least three half
//! periods, and transport rates during the first half period of a simulation are
//! excluded"): a half period [kT, kT + T/2) or [kT + T/2, (k+1)T) *counts* when the free
//! stream flows in it (some |u∞| > 0) and it is not the run's first; its transport is
//! along its flow, sign(Σ u∞) ∫ q_x dt. Each period carries how many of its halves count
//! and their mean transport; the run's protocol value is the mean over every counted half
//! ([`half_period_mean`]; spec/wave-statistics.md, "The half-period protocol").

use crate::theory::wave_stats::WaveStats;
use serde::Serialize;

/// The seed's incipient-motion flux (§4.4.2): "the time when the instantaneous flux
/// value exceeds 0.1 kg m⁻¹ s⁻¹, roughly corresponding to a bedload layer thickness of
/// 1 to 2 grain diameters".
pub const ONSET_FLUX: f64 = 0.1;

/// u∞ at the first sample with u∞ of sign `sign` and flux beyond `sign` × ONSET_FLUX.
fn onset(samples: &[Sample], sign: f64) -> Option<f64> {
    samples
        .iter()
        .find(|s| s.u * sign > 0.0 && s.q * sign > ONSET_FLUX)
        .map(|s| s.u)
}

/// One flux.csv sample used by the statistics: time, u∞ and a∞ along the flow, and the
/// flux along the flow (q, i.e. q_x) and across it (q_y).
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Sample {
    pub t: f64,
    pub u: f64,
    pub a: f64,
    pub q: f64,
    pub q_y: f64,
    /// The sorting index and the sheet's median diameter (m) at this sample
    /// (`observe::sorting`); NaN in the flux.csv of a run made before they were recorded.
    pub sorting: f64,
    pub sheet_d50: f64,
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
    /// Onshore plus offshore magnitude, ∫|q_x| dt (seed Fig. 3.7's total transport).
    pub total_transport_kg_m: f64,
    /// Eq 4.2's q_t for one period, −∫ q_y dt: transport along the seed's transverse
    /// axis z′ = −y, so positive down a transverse slope α > 0 (spec/bed-frame.md).
    pub transverse_transport_kg_m: f64,
    /// q_t / q_c with q_c the total transport (None when nothing moved): eq 4.2 gives k α.
    pub transverse_fraction: Option<f64>,
    /// q_t / |∫ q_x dt|, over the period's net transport (seed Fig. 4.4 top; None when the
    /// net is zero).
    pub transverse_net_fraction: Option<f64>,
    pub peak_flux_kg_m_s: f64,
    /// Largest q_x ≥ 0 (0 if none): the peak onshore flux of §4.3.2.3.
    pub peak_onshore_flux_kg_m_s: f64,
    /// Smallest q_x ≤ 0 (0 if none).
    pub peak_offshore_flux_kg_m_s: f64,
    pub first_half_transport_kg_m: f64,
    pub second_half_transport_kg_m: f64,
    /// How many of this period's two halves count in the seed's protocol (0–2).
    pub counted_half_periods: usize,
    /// Mean transport along the flow of this period's counted halves (None if none count).
    pub half_period_transport_kg_m: Option<f64>,
    /// The period's mean sorting index and its value at the period's last sample
    /// (`observe::sorting`; None where not recorded).
    pub sorting_index: Option<f64>,
    pub sorting_index_end: Option<f64>,
    /// Mean over the period's samples with grains in the sheet of their median diameter, m.
    pub sheet_median_diameter_m: Option<f64>,
    pub mean_u_cubed_m3_s3: Option<f64>,
    pub a_spike_m_s2: Option<f64>,
    pub impulse_m_s: Option<f64>,
    /// u∞ at incipient motion in the onshore part (None if the flux never exceeds 0.1).
    pub onset_onshore_u_m_s: Option<f64>,
    /// u∞ (negative) at incipient motion in the offshore part.
    pub onset_offshore_u_m_s: Option<f64>,
}

/// The mean of the values, None if there are none or one is not finite (not recorded).
fn finite_mean(values: impl Iterator<Item = f64>) -> Option<f64> {
    let (sum, n, finite) = values.fold((0.0, 0usize, true), |(s, n, f), x| {
        (s + x, n + 1, f && x.is_finite())
    });
    (n > 0 && finite).then(|| sum / n as f64)
}

/// Transport of one half period along its flow: sign(Σ u∞) ∫ q_x dt (kg m⁻¹).
fn along_flow_transport(half: &[Sample], dt: f64) -> f64 {
    let sign = half.iter().map(|x| x.u).sum::<f64>().signum();
    sign * half.iter().map(|x| x.q).sum::<f64>() * dt
}

/// The seed's protocol over a run's periods: (counted half periods, their mean transport
/// along the flow, kg m⁻¹), `None` when no half period counts. The seed asks for at least
/// three (§3.3.2); the count is reported so the caller can hold a run to that.
pub fn half_period_mean(periods: &[PeriodStats]) -> Option<(usize, f64)> {
    let n: usize = periods.iter().map(|p| p.counted_half_periods).sum();
    let sum: f64 = periods
        .iter()
        .filter_map(|p| {
            p.half_period_transport_kg_m
                .map(|m| m * p.counted_half_periods as f64)
        })
        .sum();
    (n > 0).then(|| (n, sum / n as f64))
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
            let counted: Vec<f64> = [(&s[..half], 0), (&s[half..], 1)]
                .into_iter()
                .filter(|&(h, i)| (k, i) != (0, 0) && h.iter().any(|x| x.u != 0.0))
                .map(|(h, _)| along_flow_transport(h, dt))
                .collect();
            let q_c = q.iter().map(|x| x.abs()).sum::<f64>() * dt;
            let q_t = -s.iter().map(|x| x.q_y).sum::<f64>() * dt;
            let net = integral(&q);
            PeriodStats {
                period: k,
                t_start_s: s[0].t,
                transient: k == 0,
                net_flux_kg_m_s: net / (per as f64 * dt),
                onshore_transport_kg_m: q.iter().filter(|&&x| x > 0.0).sum::<f64>() * dt,
                offshore_transport_kg_m: q.iter().filter(|&&x| x < 0.0).sum::<f64>() * dt,
                total_transport_kg_m: q_c,
                transverse_transport_kg_m: q_t,
                transverse_fraction: (q_c > 0.0).then(|| q_t / q_c),
                transverse_net_fraction: (net.abs() > 0.0).then(|| q_t / net.abs()),
                peak_flux_kg_m_s: peak,
                peak_onshore_flux_kg_m_s: q.iter().fold(0.0, |m: f64, &x| m.max(x)),
                peak_offshore_flux_kg_m_s: q.iter().fold(0.0, |m: f64, &x| m.min(x)),
                first_half_transport_kg_m: integral(&q[..half]),
                second_half_transport_kg_m: integral(&q[half..]),
                counted_half_periods: counted.len(),
                half_period_transport_kg_m: (!counted.is_empty())
                    .then(|| counted.iter().sum::<f64>() / counted.len() as f64),
                sorting_index: finite_mean(s.iter().map(|x| x.sorting)),
                sorting_index_end: s.last().map(|x| x.sorting).filter(|x| x.is_finite()),
                sheet_median_diameter_m: finite_mean(
                    s.iter().map(|x| x.sheet_d50).filter(|&d| d != 0.0),
                ),
                mean_u_cubed_m3_s3: wave.map(|w| w.u3),
                a_spike_m_s2: wave.and_then(|w| w.a_spike),
                impulse_m_s: wave.and_then(|w| w.impulse.map(|i| i.value)),
                onset_onshore_u_m_s: onset(s, 1.0),
                onset_offshore_u_m_s: onset(s, -1.0),
            }
        })
        .collect()
}
