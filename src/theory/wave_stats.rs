//! Wave statistics over one period (seed eqs 2.3, 3.1, 3.15, 3.17; §3.4.2).
//!
//! The slice functions take uniform samples x_i = x(t₀ + i·dt), i = 0..n−1, covering exactly one
//! period without repeating the end point; the time average ⟨x⟩ = (1/n) Σ x_i is then the periodic
//! trapezoid rule, exact for a trigonometric polynomial of degree < n (so ⟨u³⟩ of the five-harmonic
//! eq 2.1 is exact for n > 15). The same functions serve simulation output. [`WaveStats::of_waveform`]
//! samples a [`Waveform`] and computes the impulse from its analytic acceleration.

use super::quadrature::gauss_legendre;
use super::waveform::{wrap_time, Waveform};

/// Samples per period that [`WaveStats::of_waveform`] uses when asked for fewer (see there).
pub const MIN_SAMPLES: usize = 16;

/// Relative variance below which a series counts as constant and has no skewness.
use crate::validate::OutOfRange;

const CONSTANT_RELATIVE_VARIANCE: f64 = 1e-20;

/// Invalid input to the statistics.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum StatsError {
    #[error("samples are empty: need at least one sample per period")]
    Empty,
    /// Too few samples, or a bad time step.
    #[error(transparent)]
    OutOfRange(#[from] OutOfRange),
    #[error("velocity and acceleration series differ in length ({u} and {a})")]
    LengthMismatch { u: usize, a: usize },
    #[error("sample {index} is not finite ({value})")]
    NonFinite { index: usize, value: f64 },
}

fn check_samples(x: &[f64]) -> Result<(), StatsError> {
    if x.is_empty() {
        return Err(StatsError::Empty);
    }
    match x.iter().position(|v| !v.is_finite()) {
        Some(index) => Err(StatsError::NonFinite {
            index,
            value: x[index],
        }),
        None => Ok(()),
    }
}

/// The error for `n` samples, fewer than [`MIN_SAMPLES`].
fn too_few(n: usize) -> StatsError {
    OutOfRange::new("samples", n, format!(">= {MIN_SAMPLES}")).into()
}

fn check_dt(dt: f64) -> Result<(), StatsError> {
    if dt.is_finite() && dt > 0.0 {
        Ok(())
    } else {
        Err(OutOfRange::new("dt", format!("{dt} s"), "finite and > 0").into())
    }
}

fn average(x: &[f64], f: impl Fn(f64) -> f64) -> f64 {
    x.iter().map(|&v| f(v)).sum::<f64>() / x.len() as f64
}

/// Time average ⟨x⟩ (ū of eq 3.1).
pub fn mean(x: &[f64]) -> Result<f64, StatsError> {
    check_samples(x)?;
    Ok(average(x, |v| v))
}

/// ⟨u³⟩ (eqs 2.3, 3.2, 3.18), m³ s⁻³ for u in m s⁻¹.
pub fn mean_cube(u: &[f64]) -> Result<f64, StatsError> {
    check_samples(u)?;
    Ok(average(u, |v| v * v * v))
}

/// ⟨|u|³⟩ (eqs 2.3, 3.1), m³ s⁻³.
pub fn mean_abs_cube(u: &[f64]) -> Result<f64, StatsError> {
    check_samples(u)?;
    Ok(average(u, |v| v.abs() * v * v))
}

/// Skewness ⟨x̃³⟩/⟨x̃²⟩^{3/2} of the fluctuation x̃ = x − ⟨x⟩ (Elgar 1987): velocity skewness for u,
/// acceleration skewness a_skew for a. `None` for a constant series (⟨x̃²⟩ ≤ 10⁻²⁰ ⟨x²⟩, i.e. the
/// fluctuation is round-off).
pub fn skewness(x: &[f64]) -> Result<Option<f64>, StatsError> {
    check_samples(x)?;
    let m = average(x, |v| v);
    let var = average(x, |v| (v - m) * (v - m));
    if var == 0.0 || var <= CONSTANT_RELATIVE_VARIANCE * average(x, |v| v * v) {
        return Ok(None);
    }
    Ok(Some(average(x, |v| (v - m).powi(3)) / var.powf(1.5)))
}

/// a_spike = ⟨a³⟩/⟨a²⟩ (eq 3.17), m s⁻², with a the SIGNED acceleration.
///
/// The seed calls a "the magnitude of the fluid acceleration", but with |a| a_spike would be
/// positive for every unsteady flow, and the seed's identity a_spike = ⟨a²⟩^{1/2} a_skew (§3.4.2)
/// holds only for signed a (with ⟨a⟩ = 0, as over a period). `None` when a ≡ 0.
pub fn a_spike(a: &[f64]) -> Result<Option<f64>, StatsError> {
    check_samples(a)?;
    let a2 = average(a, |v| v * v);
    if a2 == 0.0 {
        return Ok(None);
    }
    Ok(Some(average(a, |v| v * v * v) / a2))
}

/// Central difference du/dt_i = (u_{i+1} − u_{i−1})/(2dt) with periodic wrap; error O(dt²) for
/// smooth periodic u. For velocity records without an acceleration series.
pub fn periodic_derivative(u: &[f64], dt: f64) -> Result<Vec<f64>, StatsError> {
    check_samples(u)?;
    check_dt(dt)?;
    let n = u.len();
    Ok((0..n)
        .map(|i| (u[(i + 1) % n] - u[(i + n - 1) % n]) / (2.0 * dt))
        .collect())
}

/// The impulse of eq 3.15: I = ∫ a dt from the acceleration up-crossing t_up to the down-crossing
/// t_down that bracket the largest positive acceleration (Fig. 3.7), m s⁻¹.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Impulse {
    /// Up-crossing time, s, in [0, T).
    pub t_up: f64,
    /// Down-crossing time, s, in (t_up, t_up + T); exceeds T when the lobe wraps around.
    pub t_down: f64,
    /// I, m s⁻¹.
    pub value: f64,
}

/// Sample offsets (first, last) of the positive lobe of periodic `a` around its maximum, relative
/// to the index of the maximum; `None` when max a ≤ 0 or a > 0 everywhere.
fn positive_lobe(a: &[f64]) -> Option<(usize, isize, isize)> {
    let n = a.len() as isize;
    let peak = (0..a.len()).max_by(|&i, &j| a[i].total_cmp(&a[j]))?;
    if a[peak] <= 0.0 {
        return None;
    }
    let at = |k: isize| a[(peak as isize + k).rem_euclid(n) as usize];
    let (mut first, mut last) = (0isize, 0isize);
    while at(first - 1) > 0.0 {
        first -= 1;
        if last - first >= n {
            return None;
        }
    }
    while at(last + 1) > 0.0 {
        last += 1;
        if last - first >= n {
            return None;
        }
    }
    Some((peak, first, last))
}

/// Eq 3.15 on samples a_i = a(i·dt) of one period: the lobe around the largest a_i, crossings by
/// linear interpolation, and I as the exact integral of the piecewise-linear interpolant (trapezoid
/// rule): error O(dt²) for smooth a, O(dt) where a jumps. `None` when a has no positive lobe.
pub fn impulse(a: &[f64], dt: f64) -> Result<Option<Impulse>, StatsError> {
    check_samples(a)?;
    check_dt(dt)?;
    let Some((peak, first, last)) = positive_lobe(a) else {
        return Ok(None);
    };
    let n = a.len() as isize;
    let at = |k: isize| a[(peak as isize + k).rem_euclid(n) as usize];
    let time = |k: isize| (peak as isize + k) as f64 * dt;
    // Zero of the line through (t_{k}, a_k ≤ 0) and (t_{k+1}, a_{k+1} > 0), or the reverse.
    let (before, after) = (at(first - 1), at(last + 1));
    let t_up = time(first - 1) + dt * (-before) / (at(first) - before);
    let t_down = time(last) + dt * at(last) / (at(last) - after);
    let mut value = 0.5 * at(first) * (time(first) - t_up) + 0.5 * at(last) * (t_down - time(last));
    for k in first..last {
        value += 0.5 * dt * (at(k) + at(k + 1));
    }
    let period = n as f64 * dt;
    let shift = wrap_time(t_up, period) - t_up;
    Ok(Some(Impulse {
        t_up: t_up + shift,
        t_down: t_down + shift,
        value,
    }))
}

/// Panels of the composite Gauss–Legendre rule for the waveform impulse: each panel spans at most
/// T/256, where the fifth harmonic turns by ≤ 0.13 rad, so the degree-9 rule is exact to round-off.
const GAUSS_PANELS: usize = 256;

/// Boundary between f(lo) ≤ 0 and f(hi) > 0 (or the reverse), by bisection to the last bit of t;
/// returns the end of the final bracket on the positive side, so the lobe never includes a ≤ 0.
fn bisect_sign_change(f: impl Fn(f64) -> f64, mut lo: f64, mut hi: f64) -> f64 {
    let positive_at_lo = f(lo) > 0.0;
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if mid <= lo || mid >= hi {
            break;
        }
        if (f(mid) > 0.0) == positive_at_lo {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    if positive_at_lo {
        lo
    } else {
        hi
    }
}

/// Eq 3.15 on a waveform: the lobe found on `n` samples, its crossings refined by bisection on the
/// analytic acceleration, and I = ∫ a dt by composite Gauss–Legendre quadrature of a(t).
pub fn waveform_impulse(w: &Waveform, n: usize) -> Result<Option<Impulse>, StatsError> {
    if n < MIN_SAMPLES {
        return Err(too_few(n));
    }
    let (dt, _, a) = w.sample(n);
    let Some((peak, first, last)) = positive_lobe(&a) else {
        return Ok(None);
    };
    let time = |k: isize| (peak as isize + k) as f64 * dt;
    let acc = |t: f64| w.acceleration(t);
    let t_up = bisect_sign_change(acc, time(first - 1), time(first));
    let t_down = bisect_sign_change(acc, time(last), time(last + 1));
    let value = gauss_legendre(acc, t_up, t_down, GAUSS_PANELS);
    let shift = wrap_time(t_up, w.period()) - t_up;
    Ok(Some(Impulse {
        t_up: t_up + shift,
        t_down: t_down + shift,
        value,
    }))
}

/// The statistics the seed uses, over one period.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WaveStats {
    /// ū, m s⁻¹.
    pub mean: f64,
    /// ⟨u³⟩, m³ s⁻³.
    pub u3: f64,
    /// ⟨|u|³⟩, m³ s⁻³.
    pub abs_u3: f64,
    /// ⟨ũ³⟩/⟨ũ²⟩^{3/2}; `None` for steady flow.
    pub velocity_skewness: Option<f64>,
    /// a_skew = ⟨ã³⟩/⟨ã²⟩^{3/2}; `None` when a ≡ 0.
    pub acceleration_skewness: Option<f64>,
    /// a_spike of eq 3.17, m s⁻²; `None` when a ≡ 0.
    pub a_spike: Option<f64>,
    /// Eq 3.15; `None` when a has no positive lobe.
    pub impulse: Option<Impulse>,
}

impl WaveStats {
    /// Statistics of sampled velocity `u` and acceleration `a` (same length, one period, step dt).
    pub fn from_samples(u: &[f64], a: &[f64], dt: f64) -> Result<Self, StatsError> {
        if u.len() != a.len() {
            return Err(StatsError::LengthMismatch {
                u: u.len(),
                a: a.len(),
            });
        }
        Ok(Self {
            mean: mean(u)?,
            u3: mean_cube(u)?,
            abs_u3: mean_abs_cube(u)?,
            velocity_skewness: skewness(u)?,
            acceleration_skewness: skewness(a)?,
            a_spike: a_spike(a)?,
            impulse: impulse(a, dt)?,
        })
    }

    /// Statistics of a waveform from `n` ≥ 16 samples per period, with the impulse from
    /// [`waveform_impulse`]. Series waveforms give exact moments for n > 15; the half-sine pulse
    /// (kinked u, jumping a) converges as O(1/n²) for u moments and O(1/n) for a moments.
    pub fn of_waveform(w: &Waveform, n: usize) -> Result<Self, StatsError> {
        if n < MIN_SAMPLES {
            return Err(too_few(n));
        }
        let (dt, u, a) = w.sample(n);
        Ok(Self {
            impulse: waveform_impulse(w, n)?,
            ..Self::from_samples(&u, &a, dt)?
        })
    }
}
