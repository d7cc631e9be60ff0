//! The granular engine: a [`World`] holding state and scratch, stepped by named stages
//! (seed §§2.2.1, 3.2.1, 3.3.1, 5.3). See spec/engine.md.
//!
//! A step is: integrator stage(s) → `update_elements` → `start_sums` (gravity) →
//! neighbour list (if needed) → `pair_forces` → `add_pair_results` → `plane_forces` →
//! `add_plane_results` (a fixed-order sum onto bodies; the fast engine, `fast.rs`,
//! fuses the pair stage and its sum in the same order). Each
//! effect (gravity, contacts, plane, rotation) is a switch; a stage that is off is
//! skipped, and the arrays only it uses (plane history, neighbour search, Gear state)
//! are not allocated. The per-body torque sums are, even with rotation off (24 bytes a
//! body), so that `World::torque` always answers.

mod fast;
mod forces;
pub mod rest;
mod steppers;
mod threads;
pub mod timestep;

pub use crate::contact::ContactModel;
pub use fast::Engine;
pub use steppers::Stepper;
pub use threads::Threads;
pub use timestep::{DtCheck, DtPolicy, TimeStepReport};

use crate::contact::list::ContactList;
use crate::contact::neighbour::NeighbourSearch;
use crate::contact::periodic::PeriodicBox;
use crate::contact::ContactError;
use crate::particle::{Bodies, BodyKind, Elements, ParticleError, ParticleSet};
use nalgebra::{UnitQuaternion, Vector3};
use thiserror::Error;

/// Errors building or running a world.
#[derive(Debug, Error, PartialEq)]
pub enum EngineError {
    #[error(transparent)]
    Contact(#[from] ContactError),
    #[error(transparent)]
    Particle(#[from] ParticleError),
    #[error(
        "time step dt = {dt:e} s exceeds the limit {limit:e} s = collision time {collision_time:e} s \
         / {steps_per_collision} (smallest pair, k1); reduce dt or set run.dt_policy = \"warn\""
    )]
    TimeStepTooLarge {
        dt: f64,
        limit: f64,
        collision_time: f64,
        steps_per_collision: f64,
    },
    #[error("dt = {0} s must be finite and > 0")]
    BadTimeStep(f64),
    #[error("the world has no particles")]
    Empty,
    #[error("threads = {0} is out of range: allowed 1 to 64")]
    BadThreads(usize),
    #[error("cannot start {0} threads: {1}")]
    ThreadPool(usize, String),
}

/// Parts of the step a scene turns on. What is off is not run.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Effects {
    /// Gravitational acceleration (m/s²), any direction (a tilted bed, eq 4.5).
    pub gravity: Option<Vector3<f64>>,
    /// Grain–grain contacts (and the neighbour search).
    pub contacts: bool,
    /// Contacts with the smooth plane z = 0.
    pub plane: bool,
    /// Torques and rotation; when off, spins stay at their initial values.
    pub rotation: bool,
}

impl Default for Effects {
    fn default() -> Self {
        Self {
            gravity: Some(Vector3::new(0.0, 0.0, -crate::constants::GRAVITY)),
            contacts: true,
            plane: true,
            rotation: true,
        }
    }
}

/// Everything a world needs besides the particles.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Config {
    /// Time step (s).
    pub dt: f64,
    pub stepper: Stepper,
    pub effects: Effects,
    pub contact: ContactModel,
    /// Periodic lengths in x and y (m).
    pub box_lengths: [f64; 2],
    /// Verlet skin (m); None gives 0.1 × the largest element diameter.
    pub skin: Option<f64>,
    pub dt_check: DtCheck,
}

/// Counters and extremes seen so far.
#[derive(Clone, Copy, Debug, Default, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Stats {
    pub steps: u64,
    /// Largest overlap seen, as a fraction of the smaller diameter of the pair.
    pub max_overlap_fraction: f64,
}

/// Per-element contact with the plane: history and results.
#[derive(Clone, Debug, Default, serde::Serialize, serde::Deserialize)]
struct PlaneContacts {
    a_max: Vec<f64>,
    xi: Vec<Vector3<f64>>,
    force: Vec<Vector3<f64>>,
    torque: Vec<Vector3<f64>>,
}

/// Per-body force, added mass and torque supplied from outside the engine (the fluid of
/// eq 3.12, `coupling::coupled`). Held constant over a step. `torque` is empty unless
/// [`World::enable_external_torque`] asked for it (a composite's drag acting off its CM).
#[derive(Clone, Debug, serde::Serialize, serde::Deserialize)]
struct External {
    force: Vec<Vector3<f64>>,
    added_mass: Vec<f64>,
    torque: Vec<Vector3<f64>>,
}

/// State plus scratch of one simulation.
#[derive(Clone, Debug, serde::Serialize, serde::Deserialize)]
pub struct World {
    config: Config,
    bx: PeriodicBox,
    bodies: Bodies,
    elements: Elements,
    force: Vec<Vector3<f64>>,
    torque: Vec<Vector3<f64>>,
    contacts: ContactList,
    neighbours: Option<NeighbourSearch>,
    plane: PlaneContacts,
    gear: Option<steppers::GearState>,
    /// Allocated only by [`World::enable_external`]; None keeps the plain engine.
    external: Option<External>,
    report: Option<TimeStepReport>,
    stats: Stats,
    /// Which implementation runs the grain–grain contact stage; not state (both give the
    /// same bits). Starts at `Engine::default()`, as a scene does.
    #[serde(skip)]
    engine: Engine,
    /// The fast engine's pass-1 results (empty for the reference).
    #[serde(skip)]
    fast: fast::Scratch,
    /// The worker threads of the step (none for one thread, the default); not state
    /// (every count gives the same bits).
    #[serde(skip)]
    threads: Threads,
}

crate::memory::heap_bytes_of_fields!(PlaneContacts: a_max, xi, force, torque);
crate::memory::heap_bytes_of_fields!(External: force, added_mass);
// Bodies, elements, force and torque arrays, the contact list, the neighbour search,
// the plane contacts, the Gear state, the external arrays (if any) and the fast engine's
// scratch.
crate::memory::heap_bytes_of_fields!(World: bodies, elements, force, torque, contacts,
    neighbours, plane, gear, external, fast);

impl World {
    /// Builds a world: checks dt, moves positions into the periodic representation,
    /// builds the neighbour list and computes the initial forces.
    pub fn new(config: Config, particles: ParticleSet) -> Result<Self, EngineError> {
        if !(config.dt.is_finite() && config.dt > 0.0) {
            return Err(EngineError::BadTimeStep(config.dt));
        }
        if particles.is_empty() {
            return Err(EngineError::Empty);
        }
        let bx = PeriodicBox::new(config.box_lengths[0], config.box_lengths[1])?;
        crate::contact::check_range(
            "dt_check.steps_per_collision",
            config.dt_check.steps_per_collision,
            0.0,
            f64::MAX,
            false,
            "finite and > 0",
        )?;
        let ParticleSet {
            mut bodies,
            elements,
        } = particles;
        for p in &mut bodies.position {
            *p = bx.to_stored(p);
        }
        let effects = &config.effects;
        // The world checks the dt it is given with the one rule (`timestep::choose_dt`);
        // under `DtPolicy::Warn` it is built and `time_step_report` says the limit was
        // exceeded (the command line tells the user, spec/scene.md).
        let collision_time = (effects.contacts || effects.plane)
            .then(|| timestep::smallest_collision_time(&bodies, config.contact.normal.k1))
            .flatten();
        let report = match timestep::choose_dt(Some(config.dt), collision_time, config.dt_check) {
            Ok((_, report)) => report,
            Err(timestep::DtRefusal::TooLarge(r)) => {
                return Err(EngineError::TimeStepTooLarge {
                    dt: r.dt,
                    limit: r.limit,
                    collision_time: r.collision_time,
                    steps_per_collision: config.dt_check.steps_per_collision,
                })
            }
            // Only without a requested dt.
            Err(timestep::DtRefusal::Required) => None,
        };
        let neighbours = if effects.contacts {
            let rmax = elements.radius.iter().cloned().fold(0.0, f64::max);
            let skin = config.skin.unwrap_or(0.2 * rmax);
            Some(NeighbourSearch::new(&bx, rmax, skin)?)
        } else {
            None
        };
        let ne = elements.radius.len();
        let nb = bodies.mass.len();
        let plane = if effects.plane {
            PlaneContacts {
                a_max: vec![0.0; ne],
                xi: vec![Vector3::zeros(); ne],
                force: vec![Vector3::zeros(); ne],
                torque: vec![Vector3::zeros(); ne],
            }
        } else {
            PlaneContacts::default()
        };
        let mut world = Self {
            config,
            bx,
            bodies,
            elements,
            force: vec![Vector3::zeros(); nb],
            torque: vec![Vector3::zeros(); nb],
            contacts: ContactList::default(),
            neighbours,
            plane,
            gear: None,
            external: None,
            report,
            stats: Stats::default(),
            engine: Engine::default(),
            fast: fast::Scratch::default(),
            threads: Threads::default(),
        };
        world.compute_forces(0.0);
        if config.stepper == Stepper::Gear {
            world.gear = Some(steppers::GearState::new(&world));
        }
        Ok(world)
    }

    /// Advances one time step.
    pub fn step(&mut self) {
        self.threads.clone().enter(|| self.step_here());
    }

    /// One step on the calling thread (in the pool, if any).
    fn step_here(&mut self) {
        match self.config.stepper {
            Stepper::VelocityVerlet => self.verlet_step(),
            Stepper::Gear => self.gear_step(),
        }
        self.stats.steps += 1;
    }

    /// Advances `n` steps (entering the thread pool once).
    pub fn run(&mut self, n: u64) {
        self.threads
            .clone()
            .enter(|| (0..n).for_each(|_| self.step_here()));
    }

    /// Allocates the per-body external force and added mass (both zero). From then
    /// on both steppers integrate translation as (m + m_added) dv/dt = F + F_ext,
    /// eq 3.12 with its added-mass term moved to the left-hand side. A world that
    /// never calls this allocates nothing and steps exactly as before.
    pub fn enable_external(&mut self) {
        if self.external.is_none() {
            let n = self.len();
            self.external = Some(External {
                force: vec![Vector3::zeros(); n],
                added_mass: vec![0.0; n],
                torque: Vec::new(),
            });
        }
    }

    /// Allocates the per-body external torque (zero; the external force and added mass
    /// too, if not yet). From then on both steppers add it to the contact torque
    /// (L += (τ + τ_ext) dt/2). Without this call the torque costs nothing.
    pub fn enable_external_torque(&mut self) {
        self.enable_external();
        let n = self.len();
        if let Some(x) = self.external.as_mut().filter(|x| x.torque.is_empty()) {
            x.torque = vec![Vector3::zeros(); n];
        }
    }

    /// External torque (N m) per body about its CM, to be set before each step (None
    /// until [`World::enable_external_torque`]). Entries of fixed bodies are unused.
    pub fn external_torque_mut(&mut self) -> Option<&mut [Vector3<f64>]> {
        self.external
            .as_mut()
            .filter(|x| !x.torque.is_empty())
            .map(|x| x.torque.as_mut_slice())
    }

    /// External force (N) and added mass (kg) per body, to be set before each
    /// step (None until [`World::enable_external`]). Entries of fixed bodies are unused.
    pub fn external_mut(&mut self) -> Option<(&mut [Vector3<f64>], &mut [f64])> {
        self.external
            .as_mut()
            .map(|x| (x.force.as_mut_slice(), x.added_mass.as_mut_slice()))
    }

    /// Changes the gravity vector between steps (a bed tilted by rotating gravity,
    /// eq 4.5; seed §5.5). The force already evaluated for the coming half kick is
    /// corrected by m Δg, so with velocity Verlet the change takes effect exactly at
    /// this step boundary (the Gear stepper's stored derivatives keep the old value).
    pub fn set_gravity(&mut self, gravity: Option<Vector3<f64>>) {
        let old = self.config.effects.gravity.unwrap_or_else(Vector3::zeros);
        let dg = gravity.unwrap_or_else(Vector3::zeros) - old;
        for (f, &m) in self.force.iter_mut().zip(&self.bodies.mass) {
            *f += dg * m;
        }
        self.config.effects.gravity = gravity;
    }

    /// Chooses the implementation of the contact stages from the next step on. The
    /// state, and so every later state, is the same bit for bit with either.
    pub fn set_engine(&mut self, engine: Engine) {
        self.engine = engine;
    }

    pub fn engine(&self) -> Engine {
        self.engine
    }

    /// Steps on `threads` from the next step on (spec/fast-path.md, "Threads"): the fast
    /// engine's pair stage and the fluid coupling's per-grain stages split their work
    /// over them; the state, and so every later state, is the same bit for bit with any
    /// count. One thread (the default) builds no pool and runs the single-threaded code.
    pub fn set_threads(&mut self, threads: Threads) {
        self.threads = threads;
    }

    pub fn threads(&self) -> &Threads {
        &self.threads
    }

    /// Forces a neighbour-list rebuild at the next force evaluation (history is kept).
    pub fn rebuild_neighbours(&mut self) {
        if let Some(n) = self.neighbours.as_mut() {
            n.invalidate();
        }
    }

    pub fn config(&self) -> &Config {
        &self.config
    }

    pub fn stats(&self) -> Stats {
        self.stats
    }

    /// Simulated time (s).
    pub fn time(&self) -> f64 {
        self.stats.steps as f64 * self.config.dt
    }

    /// The time-step check made at construction (None without contacts).
    pub fn time_step_report(&self) -> Option<TimeStepReport> {
        self.report
    }

    /// Number of bodies.
    pub fn len(&self) -> usize {
        self.bodies.mass.len()
    }

    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// The periodic box (rounded lengths in `x.length`, `y.length`).
    pub fn periodic_box(&self) -> &PeriodicBox {
        &self.bx
    }

    /// Body state (positions in stored coordinates: use [`World::position`] for users).
    pub fn bodies(&self) -> &Bodies {
        &self.bodies
    }

    pub fn elements(&self) -> &Elements {
        &self.elements
    }

    /// Candidate pairs and their contact history.
    pub fn contacts(&self) -> &ContactList {
        &self.contacts
    }

    /// CM of body `b`, x and y in [0, L) (m).
    pub fn position(&self, b: usize) -> Vector3<f64> {
        self.bx.to_user(&self.bodies.position[b])
    }

    /// Minimum-image separation from body a to body b (m), exact in x and y.
    pub fn separation(&self, a: usize, b: usize) -> Vector3<f64> {
        self.bx
            .separation(&self.bodies.position[a], &self.bodies.position[b])
    }

    pub fn velocity(&self, b: usize) -> Vector3<f64> {
        self.bodies.velocity[b]
    }

    /// Angular velocity, space frame (rad/s).
    pub fn omega(&self, b: usize) -> Vector3<f64> {
        self.bodies.omega[b]
    }

    pub fn orientation(&self, b: usize) -> UnitQuaternion<f64> {
        self.bodies.orientation[b]
    }

    /// Total force on body b at the last force evaluation (N), excluding the external force.
    pub fn force(&self, b: usize) -> Vector3<f64> {
        self.force[b]
    }

    /// Total torque about the CM of body b at the last force evaluation (N m).
    pub fn torque(&self, b: usize) -> Vector3<f64> {
        self.torque[b]
    }

    /// Visits every value of the physical state in a fixed order: per body its stored
    /// position, velocity, spin, angular momentum and orientation (w, i, j, k); per live
    /// grain–grain contact (a_max > 0, in (i, j) order) its element pair, a_max and ξ;
    /// per element its plane-contact a_max and ξ. Scratch (forces, candidate pairs that
    /// do not touch) is left out, so two engines that agree on the physics agree here.
    pub fn for_each_state_value(&self, mut eat: impl FnMut(f64)) {
        let b = &self.bodies;
        for k in 0..self.len() {
            let q = b.orientation[k].quaternion();
            let vectors = [
                b.position[k],
                b.velocity[k],
                b.omega[k],
                b.angular_momentum[k],
            ];
            vectors.iter().flat_map(|v| v.iter()).for_each(|&x| eat(x));
            [q.w, q.i, q.j, q.k].into_iter().for_each(&mut eat);
        }
        let c = &self.contacts;
        for k in (0..c.len()).filter(|&k| c.a_max[k] > 0.0) {
            [c.i[k] as f64, c.j[k] as f64, c.a_max[k]]
                .into_iter()
                .chain(c.xi[k].iter().copied())
                .for_each(&mut eat);
        }
        let p = &self.plane;
        for (a, xi) in p.a_max.iter().zip(&p.xi) {
            std::iter::once(*a)
                .chain(xi.iter().copied())
                .for_each(&mut eat);
        }
    }

    /// Gentle deposition (spec/bed.md, "Settling"): every moving body's speed and rim
    /// speed |ω| r (r: its farthest element surface from the CM) brought down to
    /// `v_max`, spin and angular momentum scaled together. Called between steps by a
    /// settle phase that asks for it; nothing else calls it.
    pub fn cap_speeds(&mut self, v_max: f64) {
        let (b, e) = (&mut self.bodies, &self.elements);
        for k in 0..b.kind.len() {
            if b.kind[k] == BodyKind::Fixed {
                continue;
            }
            let v = b.velocity[k].norm();
            if v > v_max {
                b.velocity[k] *= v_max / v;
            }
            let first = b.first_element[k] as usize;
            let reach = (first..e.body.len())
                .take_while(|&i| e.body[i] as usize == k)
                .map(|i| e.offset_body[i].norm() + e.radius[i])
                .fold(0.0, f64::max);
            let rim = b.omega[k].norm() * reach;
            if rim > v_max {
                let f = v_max / rim;
                b.omega[k] *= f;
                b.angular_momentum[k] *= f;
            }
        }
    }

    /// Number of touching pairs: grain–grain contacts with a_max > 0 (a live contact,
    /// eq 3.8 history) plus elements touching the plane.
    pub fn active_contacts(&self) -> usize {
        self.contacts.active() + self.plane.a_max.iter().filter(|&&a| a > 0.0).count()
    }

    /// Translational + rotational kinetic energy (J).
    pub fn kinetic_energy(&self) -> f64 {
        let b = &self.bodies;
        (0..self.len())
            .filter(|&i| b.kind[i] != BodyKind::Fixed)
            .map(|i| {
                0.5 * (b.mass[i] * b.velocity[i].norm_squared()
                    + b.omega[i].dot(&b.angular_momentum[i]))
            })
            .sum()
    }

    /// Total linear momentum of the moving bodies (kg m/s).
    pub fn linear_momentum(&self) -> Vector3<f64> {
        let b = &self.bodies;
        (0..self.len())
            .filter(|&i| b.kind[i] != BodyKind::Fixed)
            .map(|i| b.velocity[i] * b.mass[i])
            .sum()
    }

    /// Angular momentum (kg m²/s) of the moving bodies about the user point `point`
    /// (minimum image in x and y), orbital plus spin.
    pub fn angular_momentum_about(&self, point: &Vector3<f64>) -> Vector3<f64> {
        let b = &self.bodies;
        let p = self.bx.to_stored(point);
        (0..self.len())
            .filter(|&i| b.kind[i] != BodyKind::Fixed)
            .map(|i| {
                self.bx
                    .separation(&p, &b.position[i])
                    .cross(&(b.velocity[i] * b.mass[i]))
                    + b.angular_momentum[i]
            })
            .sum()
    }
}
