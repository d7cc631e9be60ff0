//! A scene's `[forcing.<kind>]` table → a [`Forcing`] (spec/forcing.md, spec/scene.md).

use super::file::*;
use super::limits::within;
use super::load::{LoadedScene, SceneError};
use crate::forcing::{Forcing, TimeSeries};
use crate::theory::waveform::Waveform;

fn direction(deg: f64) -> [f64; 2] {
    let a = deg.to_radians();
    [a.cos(), a.sin()]
}

/// The range checks of a wave table's keys (`phi` is None for King's pulse).
fn wave_keys(
    s: &LoadedScene,
    table: &str,
    [period, u_max, dir]: [f64; 3],
    phi: Option<f64>,
) -> Result<(), SceneError> {
    let key = |name: &str| (format!("forcing.{name}"), format!("forcing.{table}.{name}"));
    let values = [
        ("period_s", period),
        ("u_max_m_s", u_max),
        ("direction_deg", dir),
    ];
    for (name, v) in values.into_iter().chain(phi.map(|p| ("phi_deg", p))) {
        let (k, field) = key(name);
        within(s, &k, &field, v)?;
    }
    Ok(())
}

/// The `[forcing.<kind>]` table as a [`Forcing`], every key's range checked.
pub(super) fn forcing(s: &LoadedScene, f: &ForcingSection) -> Result<Forcing, SceneError> {
    let wave =
        |table: &str, w: Result<Waveform, crate::theory::waveform::WaveformError>, dir: f64| {
            w.map(|waveform| Forcing::Wave {
                waveform,
                direction: direction(dir),
                origin: 0.0,
            })
            .map_err(|e| {
                s.error(
                    &format!("forcing.{table}.period_s"),
                    format!("forcing.{table}: {e}"),
                )
            })
        };
    match f {
        ForcingSection::Eq21(w) | ForcingSection::Eq314Literal(w) => {
            let table = if matches!(f, ForcingSection::Eq21(_)) {
                "eq_2_1"
            } else {
                "eq_3_14_literal"
            };
            wave_keys(
                s,
                table,
                [w.period_s, w.u_max_m_s, w.direction_deg],
                Some(w.phi_deg),
            )?
        }
        ForcingSection::KingHalfSine(w) | ForcingSection::Sine(w) => wave_keys(
            s,
            if matches!(f, ForcingSection::Sine(_)) {
                "sine"
            } else {
                "king_half_sine"
            },
            [w.period_s, w.u_max_m_s, w.direction_deg],
            None,
        )?,
        _ => {}
    }
    match f {
        ForcingSection::Eq21(w) => wave(
            "eq_2_1",
            Waveform::eq_2_1(w.period_s, w.phi_deg.to_radians(), w.u_max_m_s),
            w.direction_deg,
        ),
        ForcingSection::Eq314Literal(w) => wave(
            "eq_3_14_literal",
            Waveform::eq_3_14_literal(w.period_s, w.phi_deg.to_radians(), w.u_max_m_s),
            w.direction_deg,
        ),
        ForcingSection::KingHalfSine(w) => wave(
            "king_half_sine",
            Waveform::king_half_sine(w.period_s, w.u_max_m_s),
            w.direction_deg,
        ),
        ForcingSection::Sine(w) => wave(
            "sine",
            Waveform::sine(w.period_s, w.u_max_m_s),
            w.direction_deg,
        ),
        ForcingSection::SteadyPressureGradient(p) => Ok(Forcing::PressureGradient {
            acceleration: [
                within(
                    s,
                    "forcing.a_m_s2",
                    "forcing.steady_pressure_gradient.a_x_m_s2",
                    p.a_x_m_s2,
                )?,
                within(
                    s,
                    "forcing.a_m_s2",
                    "forcing.steady_pressure_gradient.a_y_m_s2",
                    p.a_y_m_s2,
                )?,
            ],
        }),
        ForcingSection::TimeSeries(ts) => TimeSeries::read(&s.resolve(&ts.path))
            .map(Forcing::Series)
            .map_err(|e| s.error("forcing.time_series.path", e.to_string())),
    }
}
