//! Free-stream velocity waveforms u(t) and their accelerations du/dt (seed §§2.2.4, 3.4.1, 4.3).
//!
//! * eq 2.1 (canonical): u = u₀ Σ_{k=1..5} 2^{1−k} cos(kωt + (k−1)φ), onshore-skewed for φ < π/2.
//! * eq 3.14 / 4.1 (literal): the forcing F ∝ Σ_{i=0..4} 2^{−i} sin((i+1)ωt + iφ) taken as du/dt and
//!   integrated to a zero-mean velocity; this has the opposite skewness sign (see `spec/waveforms.md`).
//! * King (1991) half-sine pulse: u = U_max sin(2πt/T) on the first half of each period, 0 on the second.
//! * A pure sine u = U_max sin(2πt/T): the continuous reading of King's "half-period sine waves"
//!   (seed §3.3.2), whose onshore and offshore halves each move sand.
//! * Steady flow u = U.
//!
//! Series waveforms are scaled so that max_t u(t) = U_max exactly (to round-off): see
//! [`HarmonicSeries::maximum`]. Velocity and acceleration are both analytic.

use std::f64::consts::{FRAC_PI_2, TAU};

/// Number of harmonics in the seed's truncated series (eqs 2.1, 3.14, 4.1).
pub const SEED_HARMONICS: usize = 5;

use crate::validate::OutOfRange;

/// Samples per period used to bracket every local maximum before refinement.
const BRACKET_SAMPLES: usize = 1024;

/// Invalid waveform parameters, naming the parameter and its allowed range.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum WaveformError {
    /// period, u_max, phi or a velocity sample out of range (the value with its unit).
    #[error(transparent)]
    OutOfRange(#[from] OutOfRange),
    #[error("harmonic amplitudes and phases must be finite and equally many (got {amplitudes} and {phases})")]
    Harmonics { amplitudes: usize, phases: usize },
}

/// `value` if `ok` and finite; the message gives the value with its unit.
fn check(
    name: &'static str,
    value: f64,
    unit: &str,
    ok: bool,
    allowed: &'static str,
) -> Result<f64, WaveformError> {
    if ok && value.is_finite() {
        Ok(value)
    } else {
        Err(OutOfRange::new(name, format!("{value} {unit}"), allowed).into())
    }
}

fn check_period(period: f64) -> Result<f64, WaveformError> {
    check("period", period, "s", period > 0.0, "finite and > 0")
}

fn check_u_max(u_max: f64) -> Result<f64, WaveformError> {
    check("u_max", u_max, "m/s", u_max >= 0.0, "finite and >= 0")
}

fn check_phi(phi: f64) -> Result<f64, WaveformError> {
    check("phi", phi, "rad", true, "finite")
}

/// t reduced to [0, period) (`rem_euclid` can round a tiny negative t up to `period` itself).
pub(crate) fn wrap_time(t: f64, period: f64) -> f64 {
    let r = t.rem_euclid(period);
    if r < period {
        r
    } else {
        0.0
    }
}

/// A truncated cosine series u(t) = Σ_{k=1..n} A_k cos(kωt + p_k) with ω = 2π/T (zero mean).
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct HarmonicSeries {
    omega: f64,
    amplitudes: Vec<f64>,
    phases: Vec<f64>,
}

impl HarmonicSeries {
    /// Series with amplitudes A_k (m s⁻¹) and phases p_k (rad) of harmonics k = 1, 2, ….
    pub fn new(period: f64, amplitudes: Vec<f64>, phases: Vec<f64>) -> Result<Self, WaveformError> {
        let period = check_period(period)?;
        let finite = amplitudes.iter().chain(&phases).all(|x| x.is_finite());
        if amplitudes.len() != phases.len() || !finite {
            return Err(WaveformError::Harmonics {
                amplitudes: amplitudes.len(),
                phases: phases.len(),
            });
        }
        Ok(Self {
            omega: TAU / period,
            amplitudes,
            phases,
        })
    }

    /// Angular frequency ω = 2π/T, rad s⁻¹.
    pub fn omega(&self) -> f64 {
        self.omega
    }

    /// Amplitudes A_k, k = 1, 2, … (m s⁻¹).
    pub fn amplitudes(&self) -> &[f64] {
        &self.amplitudes
    }

    /// Phases p_k, k = 1, 2, … (rad).
    pub fn phases(&self) -> &[f64] {
        &self.phases
    }

    /// Σ_k A_k (kω)^order cos(kωt + p_k + order·π/2): the `order`-th time derivative of u.
    fn derivative(&self, t: f64, order: i32) -> f64 {
        let shift = f64::from(order) * FRAC_PI_2;
        let mut sum = 0.0;
        for (k, (a, p)) in self.amplitudes.iter().zip(&self.phases).enumerate() {
            let kw = (k + 1) as f64 * self.omega;
            sum += a * kw.powi(order) * (kw * t + p + shift).cos();
        }
        sum
    }

    /// u(t), m s⁻¹.
    pub fn velocity(&self, t: f64) -> f64 {
        self.derivative(t, 0)
    }

    /// du/dt(t) = −Σ A_k kω sin(kωt + p_k), m s⁻².
    pub fn acceleration(&self, t: f64) -> f64 {
        self.derivative(t, 1)
    }

    /// The same series multiplied by `factor`.
    fn scaled(mut self, factor: f64) -> Self {
        self.amplitudes.iter_mut().for_each(|a| *a *= factor);
        self
    }

    /// Global maximum (t_max in [0, T), u(t_max)) of u over one period.
    ///
    /// Every local maximum of u sampled at 1024 points per period is refined by bisection on
    /// du/dt = 0 inside its bracket [t_{i−1}, t_{i+1}] (du/dt > 0 at the left end, < 0 at the
    /// right end for a smooth maximum), to the last bit of t; the best refined maximum wins, so
    /// two nearly equal peaks cannot be confused by the sampling. A series of zero amplitude
    /// returns (0, 0).
    pub fn maximum(&self) -> (f64, f64) {
        let period = TAU / self.omega;
        let dt = period / BRACKET_SAMPLES as f64;
        let u: Vec<f64> = (0..BRACKET_SAMPLES)
            .map(|i| self.velocity(i as f64 * dt))
            .collect();
        let mut best = (0.0, u[0]);
        for i in 0..BRACKET_SAMPLES {
            let (prev, next) = (
                u[(i + BRACKET_SAMPLES - 1) % BRACKET_SAMPLES],
                u[(i + 1) % BRACKET_SAMPLES],
            );
            if u[i] < prev || u[i] < next {
                continue;
            }
            let t = self
                .refine_stationary(i as f64 * dt - dt, i as f64 * dt + dt)
                .unwrap_or(i as f64 * dt);
            let value = self.velocity(t);
            if value > best.1 {
                best = (wrap_time(t, period), value);
            }
        }
        best
    }

    /// Bisection for du/dt = 0 in [lo, hi] given du/dt(lo) > 0 > du/dt(hi); `None` if not bracketed.
    fn refine_stationary(&self, mut lo: f64, mut hi: f64) -> Option<f64> {
        if !(self.acceleration(lo) > 0.0 && self.acceleration(hi) < 0.0) {
            return None;
        }
        for _ in 0..200 {
            let mid = 0.5 * (lo + hi);
            if mid <= lo || mid >= hi {
                break;
            }
            if self.acceleration(mid) > 0.0 {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        Some(0.5 * (lo + hi))
    }

    /// This series rescaled so that its maximum equals `u_max` (zero series stay zero).
    fn scaled_to_max(self, u_max: f64) -> Self {
        let (_, peak) = self.maximum();
        // A zero-mean series that is not identically zero has a positive maximum.
        let factor = if peak > 0.0 { u_max / peak } else { 0.0 };
        self.scaled(factor)
    }
}

/// A free-stream velocity waveform with analytic u(t) and du/dt(t).
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Waveform {
    period: f64,
    shape: Shape,
}

#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
enum Shape {
    Series(HarmonicSeries),
    HalfSine { u_max: f64 },
    Sine { u_max: f64 },
    Steady { u: f64 },
}

impl Waveform {
    /// Eq 2.1 (canonical): u = u₀ Σ_{k=1..5} 2^{1−k} cos(kωt + (k−1)φ), u₀ chosen so max u = U_max.
    pub fn eq_2_1(period: f64, phi: f64, u_max: f64) -> Result<Self, WaveformError> {
        let (phi, u_max) = (check_phi(phi)?, check_u_max(u_max)?);
        let amplitudes = (0..SEED_HARMONICS).map(|i| 0.5f64.powi(i as i32)).collect();
        let phases = (0..SEED_HARMONICS).map(|i| i as f64 * phi).collect();
        Self::series(HarmonicSeries::new(period, amplitudes, phases)?.scaled_to_max(u_max))
    }

    /// Eq 3.14 / 4.1 taken literally: du/dt = c Σ_{i=0..4} 2^{−i} sin((i+1)ωt + iφ) with c > 0, so
    /// u = −(c/ω) Σ_{k=1..5} 2^{1−k}/k cos(kωt + (k−1)φ) (zero mean), c chosen so max u = U_max.
    pub fn eq_3_14_literal(period: f64, phi: f64, u_max: f64) -> Result<Self, WaveformError> {
        let (phi, u_max) = (check_phi(phi)?, check_u_max(u_max)?);
        let amplitudes = (0..SEED_HARMONICS)
            .map(|i| -(0.5f64.powi(i as i32)) / (i + 1) as f64)
            .collect();
        let phases = (0..SEED_HARMONICS).map(|i| i as f64 * phi).collect();
        Self::series(HarmonicSeries::new(period, amplitudes, phases)?.scaled_to_max(u_max))
    }

    /// King (1991) half-cycle pulse: u = U_max sin(2πτ/T) for 0 ≤ τ < T/2 and u = 0 for
    /// T/2 ≤ τ < T, with τ = t mod T. One-signed (onshore) pulses, repeated every period T.
    pub fn king_half_sine(period: f64, u_max: f64) -> Result<Self, WaveformError> {
        Ok(Self {
            period: check_period(period)?,
            shape: Shape::HalfSine {
                u_max: check_u_max(u_max)?,
            },
        })
    }

    /// A pure sine u = U_max sin(2πτ/T), τ = t mod T: zero up-crossing exactly at t = 0, so a
    /// rest start begins its onshore half (seed §3.3.2's continuous reading of King's waves).
    pub fn sine(period: f64, u_max: f64) -> Result<Self, WaveformError> {
        Ok(Self {
            period: check_period(period)?,
            shape: Shape::Sine {
                u_max: check_u_max(u_max)?,
            },
        })
    }

    /// Steady flow u = U (any sign); `period` is the averaging window used by the statistics.
    pub fn steady(period: f64, u: f64) -> Result<Self, WaveformError> {
        check("u", u, "m/s", true, "finite")?;
        Ok(Self {
            period: check_period(period)?,
            shape: Shape::Steady { u },
        })
    }

    /// Any harmonic series (e.g. a measured or random waveform).
    pub fn series(series: HarmonicSeries) -> Result<Self, WaveformError> {
        Ok(Self {
            period: TAU / series.omega,
            shape: Shape::Series(series),
        })
    }

    /// Period T, s.
    pub fn period(&self) -> f64 {
        self.period
    }

    /// The harmonic series behind eq 2.1 / eq 3.14 waveforms (`None` for the half-sine, the
    /// sine and steady flow).
    pub fn harmonics(&self) -> Option<&HarmonicSeries> {
        match &self.shape {
            Shape::Series(s) => Some(s),
            _ => None,
        }
    }

    /// u(t), m s⁻¹ (any real t; the waveform is T-periodic).
    pub fn velocity(&self, t: f64) -> f64 {
        match &self.shape {
            Shape::Series(s) => s.velocity(t),
            Shape::HalfSine { u_max } => {
                let tau = t.rem_euclid(self.period);
                if tau < 0.5 * self.period {
                    u_max * (TAU * tau / self.period).sin()
                } else {
                    0.0
                }
            }
            Shape::Sine { u_max } => u_max * (TAU * t.rem_euclid(self.period) / self.period).sin(),
            Shape::Steady { u } => *u,
        }
    }

    /// du/dt(t), m s⁻². For the half-sine pulse du/dt jumps at τ = 0 and τ = T/2; there the value
    /// on the right of the jump is returned (U_max·2π/T at τ = 0, 0 at τ = T/2).
    pub fn acceleration(&self, t: f64) -> f64 {
        match &self.shape {
            Shape::Series(s) => s.acceleration(t),
            Shape::HalfSine { u_max } => {
                let tau = t.rem_euclid(self.period);
                if tau < 0.5 * self.period {
                    let omega = TAU / self.period;
                    u_max * omega * (omega * tau).cos()
                } else {
                    0.0
                }
            }
            Shape::Sine { u_max } => {
                let omega = TAU / self.period;
                u_max * omega * (omega * t.rem_euclid(self.period)).cos()
            }
            Shape::Steady { .. } => 0.0,
        }
    }

    /// The first zero up-crossing t₀ ∈ [0, T) of u: u(t₀) = 0 with u rising through it
    /// (t₀ = 0 when u(0) = 0 and du/dt(0) ≥ 0, as for King's pulse); None if u never
    /// rises through zero (a non-zero steady flow). Found on 4096 samples of the period,
    /// then by bisection to the last bit of t.
    pub fn zero_upcrossing(&self) -> Option<f64> {
        if self.velocity(0.0) == 0.0 && self.acceleration(0.0) >= 0.0 {
            return Some(0.0);
        }
        const SAMPLES: usize = 4096;
        let t = |i: usize| self.period * i as f64 / SAMPLES as f64;
        let i =
            (0..SAMPLES).find(|&i| self.velocity(t(i)) <= 0.0 && self.velocity(t(i + 1)) > 0.0)?;
        // u(lo) <= 0 < u(hi) throughout.
        let (mut lo, mut hi) = (t(i), t(i + 1));
        loop {
            let mid = 0.5 * (lo + hi);
            if mid <= lo || mid >= hi {
                return Some(hi);
            }
            if self.velocity(mid) <= 0.0 {
                lo = mid;
            } else {
                hi = mid;
            }
        }
    }

    /// `n` uniform samples over one period, t_i = iT/n (i = 0..n−1): (dt, u_i, a_i).
    pub fn sample(&self, n: usize) -> (f64, Vec<f64>, Vec<f64>) {
        let dt = self.period / n as f64;
        let u = (0..n).map(|i| self.velocity(i as f64 * dt)).collect();
        let a = (0..n).map(|i| self.acceleration(i as f64 * dt)).collect();
        (dt, u, a)
    }
}
