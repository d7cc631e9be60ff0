//! The failure rule of the tilt test (spec/repose.md, "Failure = sustained motion"): the
//! hold record and the critical and stop angles computed from it, and the displacement rule
//! it replaced (kept to compare against, `surfdem repose-table`).

/// Failure test (module docs, spec/repose.md).
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct Failure {
    /// Speeds v* (units of √(g d)); the first gives the reported angles, all are listed.
    pub speeds: Vec<f64>,
    /// The end of a hold over which the speed is measured, as a fraction of the hold.
    pub end_window: f64,
    /// Motion must last this long after the end of the failing hold (s).
    pub sustain_s: f64,
}

impl Failure {
    /// Holds after the failing one that must also end moving: [`following_holds`] of
    /// `sustain_s`.
    pub fn following_holds(&self, hold_s: f64) -> usize {
        following_holds(self.sustain_s, hold_s)
    }
}

/// Holds of `hold_s` after the failing one that must also end moving for the motion to
/// last `sustain_s`: ⌈sustain_s / hold_s⌉ (less 1e-9, so that 1 s of 0.5 s holds is 2 holds
/// whatever the rounding of the quotient).
pub fn following_holds(sustain_s: f64, hold_s: f64) -> usize {
    (sustain_s / hold_s - 1e-9).ceil().max(0.0) as usize
}

/// One hold of the tilt schedule.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct Hold {
    pub angle_deg: f64,
    /// On the way back after failure.
    pub rotating_back: bool,
    /// Mean down-slope displacement of the mobile grains over the hold (units of d).
    pub mean_downslope_d: f64,
    /// Mean down-slope speed over the hold's end window (units of √(g d)).
    pub end_speed: f64,
    /// Largest KE per grain seen in the hold, units of m g d.
    pub peak_ke: f64,
    /// Largest overlap of the run so far (settling included), fraction of a diameter.
    pub max_overlap_fraction: f64,
}

/// Critical angle for v* (units of √(g d)): θ of the first tilt-up hold that ends with the
/// bed moving faster than v*, as do the `following` tilt-up holds after it (sustained
/// motion, [`Failure::following_holds`]).
pub fn critical_angle(holds: &[Hold], v: f64, following: usize) -> Option<f64> {
    tilt_up(holds)
        .windows(following + 1)
        .find(|run| run.iter().all(|h| h.end_speed > v))
        .map(|run| run[0].angle_deg)
}

/// The tilt-up holds: those before the first rotate-back hold.
pub(crate) fn tilt_up(holds: &[Hold]) -> &[Hold] {
    let up = holds.iter().take_while(|h| !h.rotating_back).count();
    &holds[..up]
}

/// Stop angle for v*: θ of the first rotate-back hold that ends with the bed slower than v*,
/// for a bed that failed at v*.
pub fn stop_angle(holds: &[Hold], v: f64, following: usize) -> Option<f64> {
    critical_angle(holds, v, following)?;
    holds
        .iter()
        .filter(|h| h.rotating_back)
        .find(|h| h.end_speed < v)
        .map(|h| h.angle_deg)
}

/// Angle by the displacement rule of session 2, which sustained motion replaced
/// (spec/repose.md, "Why sustained motion, not a displacement threshold"): θ of the first
/// tilt-up hold after the θ0 hold whose mean down-slope displacement exceeds `d` grain
/// diameters. An arrested slip larger than `d` fires it.
pub fn displacement_angle(holds: &[Hold], d: f64) -> Option<f64> {
    tilt_up(holds)
        .iter()
        .skip(1)
        .find(|h| h.mean_downslope_d > d)
        .map(|h| h.angle_deg)
}
