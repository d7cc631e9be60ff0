//! Angle of repose by tilting gravity (seed §5.5, §4.4.4, Fig. 5.4). Spec: `spec/repose.md`.
//!
//! Protocol: `n` identical grains (spheres, or composites R2:R1, γ2 of seed §5.2) are
//! placed on a jittered cubic lattice ([`crate::bed::lattice`]) above the smooth plane
//! z = 0, which carries one row of fixed spherical stoppers along y (normal to the tilt
//! direction x); x and y are periodic and there is no fluid. The grains settle under
//! g = (0, 0, −g) until the kinetic energy per grain falls below a threshold. Gravity is
//! then rotated about y, g = (−g sin θ, 0, −g cos θ) (eq 4.5 with α = 0, β = θ, in the
//! simulation frame: [`Slope::gravity_sim_frame`]), so down-slope is −x. θ starts at θ0
//! and grows by Δθ after every hold of t_h seconds (seed: 0.1° per 1 s).
//!
//! Failure is sustained motion: the bed is *moving at the end* of the hold at θ and at the
//! end of every following hold until `sustain_s` has passed (seed §5.5: "one second of
//! real time is sufficient for complete failure of the bed to develop"). "Moving" means the
//! mean down-slope speed of the mobile grains over the last `end_window` of the hold,
//! −⟨Δx⟩/Δt (unwrapped across the periodic seam), exceeds v* (units of √(g d), d = 2 R1).
//! An arrested slip, which stops within that time, is not a failure. The critical angle for v* is that θ (the seed's convention: the
//! angle at which failure is observed, precision Δθ). Several v* are tracked in one run.
//! After failure gravity is rotated back by Δθ per hold (seed §5.5); the stop angle for v*
//! is the first tilt on the way back at which the bed is at rest (end speed < v*).

use crate::bed::lattice::{fixed_centres, lattice_centres, FixedLayer, Lattice};
use crate::bed::BedError;
use crate::constants::{GRAVITY, QUARTZ_DENSITY};
use crate::contact::ContactError;
use crate::engine::timestep::smallest_collision_time;
use crate::engine::{
    Config, ContactModel, DtCheck, DtPolicy, Effects, EngineError, Stepper, World,
};
use crate::particle::{BodyKind, ParticleError, ParticleSet};
use crate::shape::composite::Composite;
use crate::shape::ShapeError;
use crate::theory::bed_frame::Slope;
use nalgebra::{Quaternion, UnitQuaternion, Vector3};
use rand::{RngExt, SeedableRng};
use rand_pcg::Pcg64;

/// A parameter outside its range, or a failure of a lower layer.
#[derive(Debug, thiserror::Error)]
pub enum ReposeError {
    #[error("{field} = {value} is out of range: allowed {allowed}")]
    OutOfRange {
        field: &'static str,
        value: f64,
        allowed: &'static str,
    },
    #[error(transparent)]
    Bed(#[from] BedError),
    #[error(transparent)]
    Engine(#[from] EngineError),
    #[error(transparent)]
    Contact(#[from] ContactError),
    #[error(transparent)]
    Shape(#[from] ShapeError),
    #[error(transparent)]
    Particle(#[from] ParticleError),
}

/// Grain shape.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub enum GrainShape {
    Sphere,
    /// Two overlapping spheres (seed §5.2): R2 = ratio·R1, angle γ2 (rad).
    Composite {
        ratio: f64,
        gamma2: f64,
    },
}

/// Tilt schedule (seed §5.5: θ0 = 0, Δθ = 0.1°, t_h = 1 s).
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct Tilt {
    pub start_deg: f64,
    pub step_deg: f64,
    pub hold_s: f64,
    /// Give up (no failure) after the hold at this angle.
    pub max_deg: f64,
    /// Gravity is turned from the normal to θ0 linearly over this time (s) before the
    /// first hold (0: a jump). A sudden jump to θ0 loads the elastic contact network
    /// dynamically (overshoot) and made some beds fail at θ0 well below their angle.
    pub ramp_s: f64,
    /// After failure, rotate back by Δθ per hold until the bed is at rest (seed §5.5).
    pub rotate_back: bool,
}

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
    /// Holds after the failing one that must also end moving: ⌈sustain_s / hold_s⌉.
    pub fn following_holds(&self, hold_s: f64) -> usize {
        (self.sustain_s / hold_s - 1e-9).ceil().max(0.0) as usize
    }
}

/// Everything one run needs.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct ReposeSetup {
    pub grains: usize,
    /// Radius R1 of the (larger) sphere (m); d = 2 R1 is the length unit below.
    pub radius: f64,
    pub density: f64,
    pub shape: GrainShape,
    /// Walton–Braun loading stiffness k1 (N/m), restitution e, friction μ (eqs 3.7–3.10).
    pub k1: f64,
    pub restitution: f64,
    pub friction: f64,
    /// Periodic box [lx, ly] in units of d.
    pub box_d: [f64; 2],
    /// Stopper diameter in units of d (stoppers touch each other along y).
    pub stopper_d: f64,
    /// Lattice gap (fraction of the grain's bounding diameter) and jitter in [0, 1].
    pub lattice_gap: f64,
    pub lattice_jitter: f64,
    /// dt = (smallest collision time) / steps_per_collision.
    pub steps_per_collision: f64,
    /// Settled when KE per grain < settle_ke · m g d (checked every 10 ms).
    pub settle_ke: f64,
    /// Give up settling after this time (the run still proceeds; `settled` = false).
    pub settle_max_s: f64,
    pub tilt: Tilt,
    pub failure: Failure,
    pub seed: u64,
}

impl ReposeSetup {
    /// The seed's bed (§5.5): 250 quartz grains R1 = 2.5 mm, k1 = 1e5 N/m, e = 0.6, μ = 1,
    /// tilted 0.1° per second; box, stoppers and thresholds are our choices (spec/repose.md).
    pub fn seed_spheres() -> Self {
        Self {
            grains: 250,
            radius: 2.5e-3,
            density: QUARTZ_DENSITY,
            shape: GrainShape::Sphere,
            k1: 1e5,
            restitution: 0.6,
            friction: 1.0,
            box_d: [6.0, 6.0],
            stopper_d: 1.0,
            lattice_gap: 0.1,
            lattice_jitter: 0.5,
            steps_per_collision: 30.0,
            settle_ke: 1e-5,
            settle_max_s: 3.0,
            tilt: Tilt {
                start_deg: 0.0,
                step_deg: 0.1,
                hold_s: 1.0,
                max_deg: 60.0,
                ramp_s: 0.0,
                rotate_back: true,
            },
            failure: Failure {
                speeds: vec![1e-2, 1e-3, 1e-4],
                end_window: 0.2,
                sustain_s: 1.0,
            },
            seed: 1,
        }
    }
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

/// Result of one run.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct ReposeResult {
    /// Critical angle for `failure.speeds[0]` (degrees); None if the bed held to max_deg.
    pub critical_angle_deg: Option<f64>,
    /// Critical angle for each speed v*, in the order given.
    pub angles_by_threshold: Vec<Option<f64>>,
    /// Stop angle on the way back for each v* (None: not rotated back, or still moving at 0°).
    pub stop_by_threshold: Vec<Option<f64>>,
    pub sphericity: f64,
    pub settled: bool,
    /// Settling time (s).
    pub settle_s: f64,
    /// KE per grain at the end of settling, units of m g d.
    pub settle_ke: f64,
    /// Mean height of the grain centres after settling (units of d).
    pub bed_height_d: f64,
    pub dt: f64,
    pub steps: u64,
    /// Largest overlap of the run, as a fraction of the smaller diameter of the pair
    /// (seed §3.3.2 asks for < 1 %).
    pub max_overlap_fraction: f64,
    pub simulated_s: f64,
    pub wall_s: f64,
    pub holds: Vec<Hold>,
}

fn check(
    field: &'static str,
    value: f64,
    ok: bool,
    allowed: &'static str,
) -> Result<f64, ReposeError> {
    if ok && value.is_finite() {
        Ok(value)
    } else {
        Err(ReposeError::OutOfRange {
            field,
            value,
            allowed,
        })
    }
}

/// Range checks shared by the library and the CLI (field names as in the scene file).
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
        return Err(ReposeError::OutOfRange {
            field: "failure.speeds_sqrt_gd",
            value: f64::NAN,
            allowed: "a non-empty list of values > 0 (units of sqrt(g d))",
        });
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

/// Uniformly random rotation (Shoemake 1992, three uniforms).
fn random_orientation(rng: &mut Pcg64) -> UnitQuaternion<f64> {
    let (u1, u2, u3): (f64, f64, f64) = (rng.random(), rng.random(), rng.random());
    let tau = std::f64::consts::TAU;
    let (a, b) = ((1.0 - u1).sqrt(), u1.sqrt());
    UnitQuaternion::from_quaternion(Quaternion::new(
        b * (tau * u3).cos(),
        a * (tau * u2).sin(),
        a * (tau * u2).cos(),
        b * (tau * u3).sin(),
    ))
}

/// Builds the stoppers and the lattice of grains; returns the particles and the
/// sphericity of the grain shape (1 for spheres).
pub fn build(s: &ReposeSetup) -> Result<(ParticleSet, f64), ReposeError> {
    validate(s)?;
    let d = 2.0 * s.radius;
    let [lx, ly] = [s.box_d[0] * d, s.box_d[1] * d];
    let mut rng = Pcg64::seed_from_u64(s.seed);
    let mut p = ParticleSet::new();
    let ds = s.stopper_d * d;
    // One row along y at x = lx/2: a spacing ≥ lx gives a single column in x.
    let stoppers = FixedLayer {
        diameter: ds,
        spacing: [lx, ds],
    };
    for c in fixed_centres(&stoppers, lx, ly)? {
        p.add_fixed_sphere(c, 0.5 * ds, s.density)?;
    }
    let composite = match s.shape {
        GrainShape::Sphere => None,
        GrainShape::Composite { ratio, gamma2 } => Some(Composite::new(s.radius, ratio, gamma2)?),
    };
    // Bounding diameter about the CM, so lattice neighbours never overlap.
    let d_max = match &composite {
        None => d,
        Some(c) => {
            let [z1, z2] = c.sphere_centres_from_cm();
            2.0 * (z1.abs() + c.r1).max(z2.abs() + c.r2)
        }
    };
    let lattice = Lattice {
        d_max,
        gap: s.lattice_gap,
        jitter: s.lattice_jitter,
    };
    let z = Vector3::zeros();
    for c in lattice_centres(&lattice, s.grains, [lx, ly], ds, &mut rng)? {
        match &composite {
            None => {
                p.add_sphere(c, z, z, s.radius, s.density)?;
            }
            Some(shape) => {
                let q = random_orientation(&mut rng);
                p.add_composite_shape(shape, s.density, c, z, z, q)?;
            }
        }
    }
    let sphericity = composite.map_or(1.0, |c| c.sphericity());
    Ok((p, sphericity))
}

/// Builds the world (gravity normal to the bed) with dt = t_c / steps_per_collision.
pub fn world(s: &ReposeSetup) -> Result<(World, f64), ReposeError> {
    let (p, sphericity) = build(s)?;
    let tc = smallest_collision_time(&p.bodies, s.k1).expect("grains >= 1 move");
    // A hair below the limit so the check t_c/spc is never tripped by rounding.
    let dt = tc / s.steps_per_collision * (1.0 - 1e-9);
    let d = 2.0 * s.radius;
    let config = Config {
        dt,
        stepper: Stepper::VelocityVerlet,
        effects: Effects {
            gravity: Some(Vector3::new(0.0, 0.0, -GRAVITY)),
            contacts: true,
            plane: true,
            rotation: true,
        },
        contact: ContactModel::new(s.k1, s.restitution, s.friction)?,
        box_lengths: [s.box_d[0] * d, s.box_d[1] * d],
        skin: None,
        dt_check: DtCheck {
            steps_per_collision: s.steps_per_collision,
            policy: DtPolicy::Refuse,
        },
    };
    Ok((World::new(config, p)?, sphericity))
}

/// Critical angle for v* (units of √(g d)): θ of the first tilt-up hold that ends with the
/// bed moving faster than v*, as do the `following` tilt-up holds after it (sustained
/// motion, [`Failure::following_holds`]).
pub fn critical_angle(holds: &[Hold], v: f64, following: usize) -> Option<f64> {
    let up = holds.iter().take_while(|h| !h.rotating_back).count();
    holds[..up]
        .windows(following + 1)
        .find(|run| run.iter().all(|h| h.end_speed > v))
        .map(|run| run[0].angle_deg)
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

fn mobile(w: &World) -> Vec<usize> {
    (0..w.len())
        .filter(|&i| w.bodies().kind[i] != BodyKind::Fixed)
        .collect()
}

/// Settles, then tilts until every threshold has fired or `tilt.max_deg` is passed.
pub fn run(s: &ReposeSetup) -> Result<ReposeResult, ReposeError> {
    let start = std::time::Instant::now();
    let (mut w, sphericity) = world(s)?;
    let dt = w.config().dt;
    let d = 2.0 * s.radius;
    let movers = mobile(&w);
    let nm = movers.len() as f64;
    let mass: f64 = movers.iter().map(|&i| w.bodies().mass[i]).sum::<f64>() / nm;
    let ke_unit = mass * GRAVITY * d;
    let ke_per_grain = |w: &World| w.kinetic_energy() / nm / ke_unit;

    // Settling, checked every 10 ms of simulated time.
    let chunk = ((0.01 / dt).round() as u64).max(1);
    let max_chunks = (s.settle_max_s / (chunk as f64 * dt)).ceil() as u64;
    let mut settled = false;
    let mut ke = ke_per_grain(&w);
    for _ in 0..max_chunks {
        w.run(chunk);
        ke = ke_per_grain(&w);
        if ke < s.settle_ke {
            settled = true;
            break;
        }
    }
    let settle_s = w.time();
    let bed_height_d = movers.iter().map(|&i| w.position(i).z).sum::<f64>() / nm / d;

    // Tilting. Displacements are accumulated every `sample` steps by minimum image,
    // which is exact while no grain moves half a box in 1 ms (it would need > 12 m/s).
    let sample = ((1e-3 / dt).round() as u64).max(1);
    let gravity_at = |theta_deg: f64| {
        let g = Slope::new(0.0, theta_deg.to_radians())
            .expect("theta < 90 deg")
            .gravity_sim_frame(GRAVITY);
        Some(Vector3::from(g))
    };
    // Ramp from 0 to θ0, gravity updated every `sample` steps (not a hold: no failure test).
    let ramp_steps = (s.tilt.ramp_s / dt).round() as u64;
    let mut done = 0;
    while done < ramp_steps {
        let n = sample.min(ramp_steps - done);
        w.set_gravity(gravity_at(
            s.tilt.start_deg * done as f64 / ramp_steps as f64,
        ));
        w.run(n);
        done += n;
    }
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
    Ok(ReposeResult {
        critical_angle_deg: angles[0],
        angles_by_threshold: angles,
        stop_by_threshold: stops,
        sphericity,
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
    })
}
