//! Range checks of a [`ReposeSetup`], shared by the library and the CLI (field names as in
//! the scene file).

use super::{GrainShape, ReposeError, ReposeSetup};
use crate::shape::composite::Composite;
use crate::validate::{require, OutOfRange};

fn check(
    field: &'static str,
    value: f64,
    ok: bool,
    allowed: &'static str,
) -> Result<f64, ReposeError> {
    Ok(require(field, value, ok, allowed)?)
}

/// Every field of `s` in its allowed range.
pub fn validate(s: &ReposeSetup) -> Result<(), ReposeError> {
    let n = s.grains as f64;
    check("grains", n, (1.0..=100_000.0).contains(&n), "[1, 100000]")?;
    check(
        "radius_m",
        s.radius,
        s.radius > 0.0 && s.radius < 1.0,
        "(0, 1) m",
    )?;
    check("density", s.density, s.density > 0.0, "> 0 kg/m3")?;
    check("material.k1_n_m", s.k1, s.k1 > 0.0, "> 0 N/m")?;
    check(
        "material.restitution",
        s.restitution,
        s.restitution > 0.0 && s.restitution <= 1.0,
        "(0, 1]",
    )?;
    check("material.friction", s.friction, s.friction >= 0.0, ">= 0")?;
    for v in s.box_d {
        check("box_d", v, v >= 2.0, ">= 2 grain diameters")?;
    }
    check(
        "stopper_d",
        s.stopper_d,
        s.stopper_d > 0.0 && s.stopper_d <= s.box_d[1],
        "(0, box_d[1]] grain diameters",
    )?;
    check(
        "steps_per_collision",
        s.steps_per_collision,
        s.steps_per_collision >= 5.0,
        ">= 5",
    )?;
    check(
        "settle.ke",
        s.settle_ke,
        s.settle_ke > 0.0,
        "> 0 (units of m g d)",
    )?;
    check(
        "settle.max_s",
        s.settle_max_s,
        s.settle_max_s > 0.0,
        "> 0 s",
    )?;
    if let Some(v) = s.settle_max_speed {
        check("settle.max_speed_m_s", v, v > 0.0, "> 0 m/s")?;
    }
    let t = &s.tilt;
    check(
        "tilt.start_deg",
        t.start_deg,
        (0.0..89.0).contains(&t.start_deg),
        "[0, 89) deg",
    )?;
    check(
        "tilt.step_deg",
        t.step_deg,
        t.step_deg > 0.0 && t.step_deg <= 10.0,
        "(0, 10] deg",
    )?;
    check("tilt.hold_s", t.hold_s, t.hold_s > 0.0, "> 0 s")?;
    check("tilt.ramp_s", t.ramp_s, t.ramp_s >= 0.0, ">= 0 s")?;
    check(
        "tilt.max_deg",
        t.max_deg,
        t.max_deg >= t.start_deg && t.max_deg < 90.0,
        "[tilt.start_deg, 90) deg",
    )?;
    if s.failure.speeds.is_empty() {
        return Err(OutOfRange::new(
            "failure.speeds_sqrt_gd",
            f64::NAN,
            "a non-empty list of values > 0 (units of sqrt(g d))",
        )
        .into());
    }
    for &v in &s.failure.speeds {
        check(
            "failure.speeds_sqrt_gd",
            v,
            v > 0.0,
            "> 0 (units of sqrt(g d))",
        )?;
    }
    check(
        "failure.sustain_s",
        s.failure.sustain_s,
        (0.0..=100.0).contains(&s.failure.sustain_s),
        "[0, 100] s",
    )?;
    let w = s.failure.end_window;
    check(
        "failure.end_window",
        w,
        w > 0.0 && w <= 1.0,
        "(0, 1] of a hold",
    )?;
    check(
        "failure.end_window",
        w,
        w * t.hold_s >= 5e-3,
        ">= 5 ms of simulated time (end_window * tilt.hold_s)",
    )?;
    if let GrainShape::Composite { ratio, gamma2 } = s.shape {
        Composite::new(s.radius, ratio, gamma2)?;
    }
    Ok(())
}
