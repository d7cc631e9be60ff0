//! The free-stream forcing (spec/forcing.md).

use surfdem::forcing::{Forcing, TimeSeries};
use surfdem::theory::waveform::Waveform;

/// u∞ is the linear interpolant of the samples, and the slope a∞ integrated over each
/// segment (exactly: it is constant there) returns the sample difference.
#[test]
fn time_series_interpolates_and_its_slope_integrates_to_the_samples() {
    let dir = std::path::PathBuf::from(env!("CARGO_TARGET_TMPDIR"));
    let path = dir.join("forcing_series.csv");
    let (t, u, v) = (
        [0.0, 0.1, 0.25, 0.6],
        [0.0, 0.4, -0.2, 0.1],
        [0.0, 0.1, 0.1, -0.3],
    );
    let mut text = String::from("time_s,u_m_s,v_m_s\n");
    for k in 0..4 {
        text += &format!("{},{},{}\n", t[k], u[k], v[k]);
    }
    std::fs::write(&path, text).unwrap();
    let f = Forcing::Series(TimeSeries::read(&path).unwrap());
    for k in 0..3 {
        let mid = 0.5 * (t[k] + t[k + 1]);
        let (um, a) = (f.velocity(mid), f.acceleration(mid));
        // Interpolation and slope are two or three flops: round-off only.
        assert!((um[0] - 0.5 * (u[k] + u[k + 1])).abs() < 1e-15);
        assert!((um[1] - 0.5 * (v[k] + v[k + 1])).abs() < 1e-15);
        assert!((a[0] * (t[k + 1] - t[k]) - (u[k + 1] - u[k])).abs() < 1e-15);
        assert!((a[1] * (t[k + 1] - t[k]) - (v[k + 1] - v[k])).abs() < 1e-15);
    }
    for k in 0..4 {
        assert!(
            (f.velocity(t[k])[0] - u[k]).abs() < 1e-15,
            "passes through sample {k}"
        );
    }
}

/// A wave at direction θ is eq 2.1 times (cos θ, sin θ), velocity and acceleration.
#[test]
fn wave_direction_rotates_eq_2_1() {
    let w = Waveform::eq_2_1(6.0, std::f64::consts::FRAC_PI_4, 1.0).unwrap();
    let th = 30f64.to_radians();
    let f = Forcing::Wave {
        waveform: w.clone(),
        direction: [th.cos(), th.sin()],
        origin: 0.0,
    };
    for i in 0..50 {
        let t = 0.12 * i as f64;
        let (u, a) = (f.velocity(t), f.acceleration(t));
        assert!((u[0] - w.velocity(t) * th.cos()).abs() < 1e-15);
        assert!((u[1] - w.velocity(t) * th.sin()).abs() < 1e-15);
        assert!((a[0] - w.acceleration(t) * th.cos()).abs() < 1e-15);
        assert!((a[1] - w.acceleration(t) * th.sin()).abs() < 1e-15);
    }
    assert_eq!(f.period(), Some(6.0));
}
