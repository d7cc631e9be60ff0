//! The generic rest loop: step a world (or anything that steps like one) a fixed number
//! of steps at a time until a rest measure falls below its threshold or a check limit
//! passes. The settle phase of a generated bed (`run::settle`, seed §3.3.1) and the tilt
//! test (`repose`, spec/repose.md "Protocol") each run it with their own measure.

use super::World;

/// What a settle loop steps: a dry world here, a model with its fluid in `run::settle`.
pub trait CappedStep {
    /// One time step, then every speed capped at `cap` if given (a gentle deposition).
    fn step_capped(&mut self, cap: Option<f64>);
}

impl CappedStep for World {
    fn step_capped(&mut self, cap: Option<f64>) {
        self.step();
        if let Some(v) = cap {
            self.cap_speeds(v);
        }
    }
}

/// When a settle loop checks for rest and when it gives up.
#[derive(Debug, Clone, Copy)]
pub struct RestRule {
    /// Steps between checks.
    pub check_every: u64,
    /// Checks before giving up.
    pub max_checks: u64,
    /// Speed cap after every step (m/s), if any.
    pub cap: Option<f64>,
    /// At rest when the measure falls below this.
    pub threshold: f64,
}

/// Steps `sim` `rule.check_every` steps at a time until `measure` falls below
/// `rule.threshold` or `rule.max_checks` checks have run; `on_check` sees each check's
/// measure. Returns (at rest, the last measure).
pub fn until_rest<S: CappedStep>(
    sim: &mut S,
    rule: &RestRule,
    measure: impl Fn(&S) -> f64,
    mut on_check: impl FnMut(&S, f64),
) -> (bool, f64) {
    let mut m = measure(sim);
    for _ in 0..rule.max_checks {
        for _ in 0..rule.check_every {
            sim.step_capped(rule.cap);
        }
        m = measure(sim);
        on_check(sim, m);
        if m < rule.threshold {
            return (true, m);
        }
    }
    (false, m)
}
