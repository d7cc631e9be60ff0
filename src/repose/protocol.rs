//! One run of the tilt test: settle, ramp to θ0, tilt up hold by hold until failure, rotate
//! back until the bed is at rest (seed §5.5; spec/repose.md, "Protocol" 4–8).

use super::{critical_angle, stop_angle, Hold, ReposeResult, ReposeSetup};
use crate::constants::GRAVITY;
use crate::engine::rest::{until_rest, RestRule};
use crate::engine::World;
use crate::particle::BodyKind;
use crate::theory::bed_frame::Slope;
use nalgebra::Vector3;

/// Step counts of one hold: the whole hold, and the end window in which the speed is taken.
struct HoldTiming {
    sample: u64,
    steps: u64,
    end_steps: u64,
    /// Duration of the end window (s).
    end_s: f64,
}

impl HoldTiming {
    fn new(s: &ReposeSetup, dt: f64, sample: u64) -> Self {
        let steps = ((s.tilt.hold_s / dt).round() as u64).max(1);
        let end_steps = ((s.failure.end_window * steps as f64).round() as u64).clamp(1, steps);
        Self {
            sample,
            steps,
            end_steps,
            end_s: end_steps as f64 * dt,
        }
    }

    /// Runs one hold; returns the summed x displacement of `movers` over the hold and over
    /// its end window, and the largest KE per grain seen (sampled every `sample` steps).
    fn run(
        &self,
        w: &mut World,
        movers: &[usize],
        ke_per_grain: &dyn Fn(&World) -> f64,
    ) -> (f64, f64, f64) {
        let window_start = self.steps - self.end_steps;
        let mut prev: Vec<Vector3<f64>> = movers.iter().map(|&i| w.bodies().position[i]).collect();
        let (mut dx, mut dx_end, mut peak) = (0.0, 0.0, 0.0f64);
        let mut done = 0;
        while done < self.steps {
            // Chunks end exactly at the window's start, so the window is whole steps.
            let next = if done < window_start {
                window_start
            } else {
                self.steps
            };
            let n = self.sample.min(next - done);
            w.run(n);
            done += n;
            let bx = *w.periodic_box();
            let mut step_dx = 0.0;
            for (p, &i) in prev.iter_mut().zip(movers) {
                let now = w.bodies().position[i];
                step_dx += bx.separation(p, &now).x;
                *p = now;
            }
            dx += step_dx;
            if done > window_start {
                dx_end += step_dx;
            }
            peak = peak.max(ke_per_grain(w));
        }
        (dx, dx_end, peak)
    }
}

/// Gravity tilted by θ about y (eq 4.5 with α = 0, β = θ, simulation frame).
fn gravity_at(theta_deg: f64) -> Option<Vector3<f64>> {
    let g = Slope::new(0.0, theta_deg.to_radians())
        .expect("theta < 90 deg")
        .gravity_sim_frame(GRAVITY);
    Some(Vector3::from(g))
}

/// Runs until the KE per grain is below `settle.ke` (checked every 10 ms of simulated
/// time) or `settle.max_s` has passed, with speeds capped after every step if the scene
/// asks for a gentle deposition; returns (settled, KE per grain at the end). The loop is
/// the run's settle loop ([`until_rest`]) with the tilt test's own rest measure.
fn settle(w: &mut World, s: &ReposeSetup, ke_per_grain: &dyn Fn(&World) -> f64) -> (bool, f64) {
    let dt = w.config().dt;
    let chunk = ((0.01 / dt).round() as u64).max(1);
    let rule = RestRule {
        check_every: chunk,
        max_checks: (s.settle_max_s / (chunk as f64 * dt)).ceil() as u64,
        cap: s.settle_max_speed,
        threshold: s.settle_ke,
    };
    until_rest(w, &rule, ke_per_grain, |_, _| {})
}

/// Turns gravity from the normal to θ0 over `tilt.ramp_s`, updated every `sample` steps
/// (not a hold: no failure test).
fn ramp(w: &mut World, s: &ReposeSetup, sample: u64) {
    let ramp_steps = (s.tilt.ramp_s / w.config().dt).round() as u64;
    let mut done = 0;
    while done < ramp_steps {
        let n = sample.min(ramp_steps - done);
        w.set_gravity(gravity_at(
            s.tilt.start_deg * done as f64 / ramp_steps as f64,
        ));
        w.run(n);
        done += n;
    }
}

fn mobile(w: &World) -> Vec<usize> {
    (0..w.len())
        .filter(|&i| w.bodies().kind[i] != BodyKind::Fixed)
        .collect()
}

/// The bed `w` of `s` settled, nothing more: (world, settled, KE per grain in units of
/// m g d, mean grain height in d). For comparing deposition protocols.
pub fn settled_bed(s: &ReposeSetup, mut w: World) -> (World, bool, f64, f64) {
    let d = 2.0 * s.radius;
    let movers = mobile(&w);
    let nm = movers.len() as f64;
    let mass: f64 = movers.iter().map(|&i| w.bodies().mass[i]).sum::<f64>() / nm;
    let ke_per_grain = |w: &World| w.kinetic_energy() / nm / (mass * GRAVITY * d);
    let (settled, ke) = settle(&mut w, s, &ke_per_grain);
    let height = movers.iter().map(|&i| w.position(i).z).sum::<f64>() / nm / d;
    (w, settled, ke, height)
}

/// Settles the bed `w` of `s` (as `scene::repose::world` builds it), ramps to θ0, tilts up
/// until every v* has failed or the hold at `tilt.max_deg` has run, then (with
/// `tilt.rotate_back`) rotates back until the bed is at rest.
pub fn run(s: &ReposeSetup, mut w: World) -> ReposeResult {
    let start = std::time::Instant::now();
    let dt = w.config().dt;
    let d = 2.0 * s.radius;
    let movers = mobile(&w);
    let nm = movers.len() as f64;
    let mass: f64 = movers.iter().map(|&i| w.bodies().mass[i]).sum::<f64>() / nm;
    let ke_unit = mass * GRAVITY * d;
    let ke_per_grain = |w: &World| w.kinetic_energy() / nm / ke_unit;

    let (settled, ke) = settle(&mut w, s, &ke_per_grain);
    let settle_s = w.time();
    let bed_height_d = movers.iter().map(|&i| w.position(i).z).sum::<f64>() / nm / d;

    // Tilting. Displacements are accumulated every `sample` steps by minimum image,
    // which is exact while no grain moves half a box in 1 ms (it would need > 12 m/s).
    let sample = ((1e-3 / dt).round() as u64).max(1);
    ramp(&mut w, s, sample);
    let timing = HoldTiming::new(s, dt, sample);
    let unit_speed = (GRAVITY * d).sqrt();
    let hold = |w: &mut World, theta: f64, rotating_back: bool| {
        w.set_gravity(gravity_at(theta));
        let (dx, dx_end, peak) = timing.run(w, &movers, &ke_per_grain);
        Hold {
            angle_deg: theta,
            rotating_back,
            mean_downslope_d: -dx / nm / d,
            end_speed: -dx_end / nm / timing.end_s / unit_speed,
            peak_ke: peak,
            max_overlap_fraction: w.stats().max_overlap_fraction,
        }
    };
    let speeds = &s.failure.speeds;
    let mut holds: Vec<Hold> = Vec::new();
    let m = s.failure.following_holds(s.tilt.hold_s);
    let all_failed = |holds: &[Hold]| {
        speeds
            .iter()
            .all(|&v| critical_angle(holds, v, m).is_some())
    };
    let n_holds = ((s.tilt.max_deg - s.tilt.start_deg) / s.tilt.step_deg + 1e-9).floor() as u64 + 1;
    for k in 0..n_holds {
        let theta = s.tilt.start_deg + k as f64 * s.tilt.step_deg;
        holds.push(hold(&mut w, theta, false));
        if all_failed(&holds) {
            break;
        }
    }
    // Rotate back until the bed is at rest for every v* that failed (or θ = 0).
    let last = holds.last().map_or(s.tilt.start_deg, |h| h.angle_deg);
    let waiting = |holds: &[Hold]| {
        speeds
            .iter()
            .any(|&v| critical_angle(holds, v, m).is_some() && stop_angle(holds, v, m).is_none())
    };
    let mut k = 1;
    while s.tilt.rotate_back && waiting(&holds) {
        let theta = (last - k as f64 * s.tilt.step_deg).max(0.0);
        holds.push(hold(&mut w, theta, true));
        if theta == 0.0 {
            break;
        }
        k += 1;
    }
    let angles: Vec<Option<f64>> = speeds
        .iter()
        .map(|&v| critical_angle(&holds, v, m))
        .collect();
    let stops = speeds.iter().map(|&v| stop_angle(&holds, v, m)).collect();
    ReposeResult {
        critical_angle_deg: angles[0],
        angles_by_threshold: angles,
        stop_by_threshold: stops,
        sphericity: s.sphericity(),
        settled,
        settle_s,
        settle_ke: ke,
        bed_height_d,
        dt,
        steps: w.stats().steps,
        max_overlap_fraction: w.stats().max_overlap_fraction,
        simulated_s: w.time(),
        wall_s: start.elapsed().as_secs_f64(),
        holds,
    }
}
