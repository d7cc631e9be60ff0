//! The granular engine and the slab column stepped together through eq 3.12
//! (seed §3.2.3). See spec/coupling.md for the step order and its time-centering.
//!
//! One step of [`CoupledWorld`], from t to t + dt, with a∞ = a∞(t + dt/2):
//! (a) slab concentrations N_i = Σ V_i / (Lx Ly h) over every body (fixed ones too),
//!     V_i the body's volume in slab i (a composite's union volume: lens counted once);
//! (b) mixing-length origin z0 = top of the highest slab with N > N_z (0 if none);
//! (c) for each mobile grain, the volume-weighted slab velocity (start of step) and
//!     acceleration (over the previous step) give eq 3.12's explicit force and added
//!     mass, written into the engine's external arrays;
//! (d) the engine step (added mass implicit, external force held over the step);
//! (e) each grain's reaction, with du_s/dt = (v_new − v_old)/dt, spread over the
//!     slabs by the same volume weights, per unit bed area;
//! (f) the column step under a∞.
//! Explicit coupling: first order in dt.
//!
//! Composite bodies (seed §5.6.1) take V = the union of their two balls, the drag area
//! of [`CoupledWorld::with_drag_area`] (default `Projected`: the silhouette along the
//! relative velocity at the start of each step; or a constant fixed at set-up, e.g. the
//! blend A = A_min + w (A_max − A_min), w = [`DEFAULT_AREA_WEIGHT`] unless set by
//! [`CoupledWorld::with_area_weight`]) and D = the equal-volume diameter
//! ([`FluidGeometry::ball_pair`]); the fluid force acts at the CM and exerts no torque
//! (seed §3.2.3: no rotational drag), unless [`CoupledWorld::with_drag_torque`] puts a
//! composite's drag at its silhouette's centroid. The slabs carry only horizontal momentum, so the
//! vertical part of a grain's reaction has no slab to act on and is not applied (a 1-D
//! fluid, seed §3.2.2).

use super::closures::Closures;
pub use super::grain_force::DEFAULT_AREA_WEIGHT;
use super::grain_force::{
    fluid_force, per_slab_drag, CompositeDragArea, FluidAtGrain, FluidForce, FluidGeometry,
    ForceTerms, Silhouette,
};
use super::slab_volume::{for_each_body_slab, BallPair, SlabBody};
use crate::engine::{Engine, World};
use crate::fluid::column::SlabColumn;
use crate::forcing::Forcing;
use crate::particle::{Bodies, BodyKind, Elements};
use crate::validate::{require, OutOfRange};
use nalgebra::Vector3;

/// N_z: concentration above which a slab counts as bed for the mixing-length origin
/// (seed §3.2.2).
pub const DEFAULT_MIXING_THRESHOLD: f64 = 0.4;

/// Which fluid acceleration Du_f/Dt eq 3.12's fluid-acceleration and added-mass terms use.
///
/// `Slabs` (the volume-weighted slab accelerations of the previous step) makes the
/// coupling an explicit iteration whose gain on a slab of concentration N is
/// (1 + c_m) N / (1 − N): above N = 0.4, i.e. inside any packed bed, it grows without
/// bound (spec/coupling.md, `tests/coupling_stability.rs`). `FreeStream` uses a∞, the
/// boundary-layer pressure acceleration −(1/ρ)∂p/∂x, which is the same at every height;
/// the drag still carries the slab velocities. It is the default.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub enum FluidAcceleration {
    FreeStream,
    Slabs,
}

/// Where eq 3.11's mixing length starts, given the highest slab i whose concentration
/// exceeds N_z (seed §3.2.2: "where the volume concentration of particles N_z exceeds a
/// fixed value"; spec/fluid.md, "The mixing length's origin").
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum MixingOrigin {
    /// The top face of slab i, (i + 1) h (the default).
    #[default]
    SlabTop,
    /// The centre of slab i, (i + ½) h.
    SlabCentre,
    /// Where N crosses N_z on the line between the centres of slab i and slab i + 1 (the
    /// centre of slab i when it is the top slab).
    Interpolated,
}

impl MixingOrigin {
    /// z0 (m) for the concentrations `n` of slabs of thickness `h` and threshold `n_z`;
    /// 0 when no slab exceeds it.
    pub fn height(self, n: &[f64], h: f64, n_z: f64) -> f64 {
        let Some(i) = n.iter().rposition(|&c| c > n_z) else {
            return 0.0;
        };
        let centre = (i as f64 + 0.5) * h;
        match self {
            MixingOrigin::SlabTop => (i + 1) as f64 * h,
            MixingOrigin::SlabCentre => centre,
            MixingOrigin::Interpolated => match n.get(i + 1) {
                Some(&above) => centre + h * (n[i] - n_z) / (n[i] - above),
                None => centre,
            },
        }
    }
}

/// One mobile grain's share of the current step.
#[derive(Clone, Copy, Default)]
struct GrainStep {
    body: usize,
    /// Σ of the slab volumes (the weights' denominator, equal to V up to round-off).
    slab_volume: f64,
    velocity: Vector3<f64>,
    force: FluidForce,
    /// The drag's torque about the CM (zero unless `drag_torque`).
    torque: Vector3<f64>,
    /// Force on the fluid, known once the engine has stepped.
    reaction: Vector3<f64>,
}

/// Grains in a task at least when step (c) runs on several threads.
const GRAINS_PER_TASK: usize = 16;

/// What step (c) reads: the same for every grain.
struct GrainContext<'a> {
    fluid: crate::fluid::column::FluidProperties,
    gravity: Vector3<f64>,
    bodies: &'a Bodies,
    elements: &'a Elements,
    column: &'a SlabColumn,
    shapes: &'a [FluidGeometry],
    slab_weights: &'a [(usize, f64)],
    weight_start: &'a [usize],
    a_inf: Vector3<f64>,
    terms: ForceTerms,
    closures: Closures,
    projected: bool,
    drag_torque: bool,
    fluid_acceleration: FluidAcceleration,
}

impl GrainContext<'_> {
    /// Eq 3.12's force on the grain of `g` (its body fixed at set-up).
    fn update(&self, g: &mut GrainStep) {
        let (b, bodies, column) = (g.body, self.bodies, self.column);
        let (u, a) = (
            [column.velocity(0), column.velocity(1)],
            [column.acceleration(0), column.acceleration(1)],
        );
        let weights = &self.slab_weights[self.weight_start[b]..self.weight_start[b + 1]];
        let (mut slab_volume, mut u_sum, mut a_sum) = (0.0, [0.0; 2], [0.0; 2]);
        for &(i, v) in weights {
            slab_volume += v;
            u_sum = [u_sum[0] + v * u[0][i], u_sum[1] + v * u[1][i]];
            a_sum = [a_sum[0] + v * a[0][i], a_sum[1] + v * a[1][i]];
        }
        let closures = &self.closures;
        let n_at_grain = if closures.needs_concentration() {
            let concentration = column.concentration();
            weights
                .iter()
                .map(|&(i, v)| v * concentration[i])
                .sum::<f64>()
                / slab_volume
        } else {
            0.0
        };
        let at = FluidAtGrain {
            velocity: Vector3::new(u_sum[0], u_sum[1], 0.0) / slab_volume,
            acceleration: match self.fluid_acceleration {
                FluidAcceleration::FreeStream => self.a_inf,
                FluidAcceleration::Slabs => Vector3::new(a_sum[0], a_sum[1], 0.0) / slab_volume,
            },
            pressure_acceleration: self.a_inf,
            concentration: n_at_grain,
        };
        let velocity = bodies.velocity[b];
        // A composite's silhouette: along the relative velocity under `Projected`, and
        // where its drag acts under `drag_torque`.
        let composite = bodies.kind[b] == BodyKind::Composite;
        let outline = (composite && (self.projected || self.drag_torque))
            .then(|| silhouette(bodies, self.elements, b));
        let shape = match (&outline, self.projected) {
            (Some(o), true) => self.shapes[b].facing(o, &(at.velocity - velocity)),
            _ => self.shapes[b],
        };
        let (terms, fluid) = (self.terms, &self.fluid);
        let mut force = fluid_force(
            terms,
            fluid,
            &self.gravity,
            &shape,
            &velocity,
            &at,
            closures,
        );
        if terms.drag && closures.drag_per_slab {
            force.add_drag(per_slab_drag(
                fluid,
                &shape,
                closures,
                n_at_grain,
                weights,
                [u[0], u[1]],
                &velocity,
                outline.as_ref().filter(|_| self.projected),
            ));
        }
        let torque = match outline.as_ref().filter(|_| self.drag_torque) {
            Some(o) => o.drag_torque(
                &self.elements.arm[bodies.first_element[b] as usize],
                &force.drag,
            ),
            None => Vector3::zeros(),
        };
        *g = GrainStep {
            body: b,
            slab_volume,
            velocity,
            force,
            torque,
            reaction: Vector3::zeros(),
        };
    }
}

/// A [`World`] and a [`SlabColumn`] exchanging the forces of eq 3.12 under the
/// [`Forcing`]'s a∞(t). It is saved as its carried state; the scratch is rebuilt on load.
#[derive(serde::Deserialize)]
#[serde(from = "CoupledState")]
pub struct CoupledWorld {
    /// What is carried from step to step (and checkpointed).
    state: CoupledState,
    /// V, A, D of every body (eq 3.12), fixed by its elements, `drag_area` and `area_weight`.
    shapes: Vec<FluidGeometry>,
    /// (slab, V_i) of every body at the last concentration update, body b's entries
    /// at `slab_weights[weight_start[b]..weight_start[b + 1]]`: the concentrations and
    /// the weights of step (c) and (e) come from the same numbers.
    slab_weights: Vec<(usize, f64)>,
    weight_start: Vec<usize>,
    /// Per-step scratch, one entry per mobile body in body order (set up once).
    grains: Vec<GrainStep>,
}

/// The body as the slabs see it at its current position and orientation: a ball
/// (sphere, fixed sphere) or the union of a composite's two balls, centres CM + arm.
fn slab_body(bodies: &Bodies, elements: &Elements, b: usize) -> SlabBody {
    let e = bodies.first_element[b] as usize;
    let z = bodies.position[b].z;
    if bodies.kind[b] == BodyKind::Composite {
        let centre = |k: usize| elements.arm[k] + Vector3::new(0.0, 0.0, z);
        let r = [elements.radius[e], elements.radius[e + 1]];
        SlabBody::Pair(BallPair::from_centres(&centre(e), &centre(e + 1), r))
    } else {
        SlabBody::Sphere {
            z,
            r: elements.radius[e],
        }
    }
}

/// V, A, D of body `b` (eq 3.12): [`FluidGeometry::sphere`] of its radius, or for a
/// composite [`FluidGeometry::ball_pair`] of its two radii and the (body-frame, constant)
/// distance between their centres, with the constant area of `area` and `area_weight`.
fn fluid_geometry(
    bodies: &Bodies,
    elements: &Elements,
    b: usize,
    area: CompositeDragArea,
    area_weight: f64,
) -> FluidGeometry {
    let e = bodies.first_element[b] as usize;
    if bodies.kind[b] == BodyKind::Composite {
        let d = (elements.offset_body[e + 1] - elements.offset_body[e]).norm();
        let r = [elements.radius[e], elements.radius[e + 1]];
        FluidGeometry::ball_pair(r[0], r[1], d, area, area_weight)
    } else {
        FluidGeometry::sphere(elements.radius[e])
    }
}

/// Composite body `b`'s silhouette at its current orientation: c2 − c1 from the elements'
/// space-frame arms, and the two radii.
fn silhouette(bodies: &Bodies, elements: &Elements, b: usize) -> Silhouette {
    let e = bodies.first_element[b] as usize;
    Silhouette {
        axis: elements.arm[e + 1] - elements.arm[e],
        radii: [elements.radius[e], elements.radius[e + 1]],
    }
}

// The world, the column, and the coupling's shapes, slab weights and per-grain scratch.
// The forcing (e.g. a time-series forcing's table) is not counted.
crate::memory::heap_bytes_of_fields!(CoupledWorld: state.world, state.column, shapes,
    slab_weights, weight_start, grains);

impl CoupledWorld {
    /// Couples `world` (spheres, composites, fixed spheres) to `column` under the a∞(t)
    /// of `forcing`, with the eq 3.12 terms `terms`, N_z = 0.4 and composite drag area
    /// weight w = [`DEFAULT_AREA_WEIGHT`].
    pub fn new(
        mut world: World,
        column: SlabColumn,
        terms: ForceTerms,
        forcing: Forcing,
    ) -> Result<CoupledWorld, OutOfRange> {
        world.enable_external();
        let state = CoupledState {
            world,
            column,
            forcing,
            terms,
            mixing_threshold: DEFAULT_MIXING_THRESHOLD,
            mixing_origin: 0.0,
            fluid_acceleration: FluidAcceleration::FreeStream,
            area_weight: DEFAULT_AREA_WEIGHT,
            drag_area: CompositeDragArea::default(),
            drag_torque: false,
            closures: Closures::SEED,
            mixing_origin_rule: MixingOrigin::SlabTop,
        };
        Ok(CoupledWorld::from(state))
    }

    /// Replaces w in a composite's drag area A = A_min + w (A_max − A_min) (w in [0, 1];
    /// seed §5.6.1). Spheres are unaffected.
    pub fn with_area_weight(mut self, w: f64) -> Result<CoupledWorld, OutOfRange> {
        self.state.area_weight = require(
            "coupling.area_weight",
            w,
            (0.0..=1.0).contains(&w),
            "[0, 1]",
        )?;
        self.update_shapes();
        Ok(self)
    }

    /// Chooses a composite's drag area (seed §5.6.1; spec/coupling.md, "Composite drag
    /// area"). Spheres are unaffected.
    pub fn with_drag_area(mut self, area: CompositeDragArea) -> CoupledWorld {
        self.state.drag_area = area;
        self.update_shapes();
        self
    }

    /// Puts a composite's drag at the centroid of its silhouette seen along the drag, not at
    /// its CM, so that it exerts the torque of [`Silhouette::drag_torque`] (spec/coupling.md,
    /// "Drag torque"). Off (the default, the seed's §3.2.3) there is no fluid torque and the
    /// engine carries no torque array. Spheres are unaffected.
    pub fn with_drag_torque(mut self, on: bool) -> CoupledWorld {
        self.state.drag_torque = on;
        if on {
            self.state.world.enable_external_torque();
        }
        self
    }

    /// V, A, D of body `b` as eq 3.12 uses them (A the constant one: under
    /// `CompositeDragArea::Projected` a composite's A is found each step, and this is its
    /// orientation mean).
    pub fn fluid_geometry(&self, b: usize) -> FluidGeometry {
        self.shapes[b]
    }

    fn update_shapes(&mut self) {
        let (bodies, elements) = (self.state.world.bodies(), self.state.world.elements());
        let (area, w) = (self.state.drag_area, self.state.area_weight);
        self.shapes = (0..bodies.kind.len())
            .map(|b| fluid_geometry(bodies, elements, b, area, w))
            .collect();
    }

    /// Replaces N_z (in (0, 1)).
    pub fn with_mixing_threshold(mut self, n_z: f64) -> Result<CoupledWorld, OutOfRange> {
        self.state.mixing_threshold = require(
            "coupling.mixing_threshold",
            n_z,
            n_z > 0.0 && n_z < 1.0,
            "(0, 1)",
        )?;
        self.update_concentration();
        Ok(self)
    }

    /// Chooses the drag and added-mass closures (spec/coupling.md, "Closure options");
    /// the drag multiplier must be finite and > 0.
    pub fn with_closures(mut self, closures: Closures) -> Result<CoupledWorld, OutOfRange> {
        let m = closures.drag_multiplier;
        require(
            "coupling.drag_multiplier",
            m,
            m.is_finite() && m > 0.0,
            "> 0",
        )?;
        self.state.closures = closures;
        Ok(self)
    }

    /// Chooses where the mixing length starts (see [`MixingOrigin`]).
    pub fn with_mixing_origin(mut self, rule: MixingOrigin) -> CoupledWorld {
        self.state.mixing_origin_rule = rule;
        self.update_concentration();
        self
    }

    /// Chooses the fluid acceleration at the grains (see [`FluidAcceleration`]).
    pub fn with_fluid_acceleration(mut self, source: FluidAcceleration) -> CoupledWorld {
        self.state.fluid_acceleration = source;
        self
    }

    pub fn world(&self) -> &World {
        &self.state.world
    }

    /// The grains, to change between steps (a settle phase's speed cap).
    pub fn world_mut(&mut self) -> &mut World {
        &mut self.state.world
    }

    /// The engine of the grains ([`World::set_engine`]).
    pub fn set_engine(&mut self, engine: Engine) {
        self.state.world.set_engine(engine);
    }

    pub fn column(&self) -> &SlabColumn {
        &self.state.column
    }

    /// The column, e.g. to set an initial velocity profile.
    pub fn column_mut(&mut self) -> &mut SlabColumn {
        &mut self.state.column
    }

    /// Simulated time (s).
    pub fn time(&self) -> f64 {
        self.state.world.time()
    }

    /// Lx Ly (m²), the bed area the slab quantities are per.
    pub fn bed_area(&self) -> f64 {
        let bx = self.state.world.periodic_box();
        bx.x.length * bx.y.length
    }

    /// z0 set by the last concentration update (m).
    pub fn mixing_origin(&self) -> f64 {
        self.state.mixing_origin
    }

    /// Grain plus fluid momentum along x and y (kg m s⁻¹): Σ m_s v + Lx Ly Σ ρ(1 − N_i) h u_i,
    /// the fluid part with the concentrations of the last update.
    pub fn horizontal_momentum(&self) -> [f64; 2] {
        let grains = self.state.world.linear_momentum();
        let fluid = self.state.column.momentum();
        let area = self.bed_area();
        [grains.x + area * fluid[0], grains.y + area * fluid[1]]
    }

    /// Steps (a) and (b): every body's volume per slab (union volume for a composite)
    /// at its current position and orientation, the slab concentrations and the
    /// mixing-length origin. `step` starts with it; calling it between steps changes
    /// nothing but lets the fluid momentum be read at the step's N_i.
    pub fn update_concentration(&mut self) {
        let (n, h) = (self.state.column.len(), self.state.column.thickness());
        let scale = 1.0 / (self.bed_area() * h);
        let (bodies, elements) = (self.state.world.bodies(), self.state.world.elements());
        let (weights, start) = (&mut self.slab_weights, &mut self.weight_start);
        weights.clear();
        start.clear();
        let concentration = self.state.column.concentration_mut();
        concentration.fill(0.0);
        // Each slab's sum takes its bodies in body order.
        for b in 0..bodies.kind.len() {
            start.push(weights.len());
            let body = slab_body(bodies, elements, b);
            for_each_body_slab(&body, h, n, |i, v| {
                weights.push((i, v));
                concentration[i] += v;
            });
        }
        start.push(weights.len());
        concentration.iter_mut().for_each(|c| *c *= scale);
        self.state.mixing_origin =
            self.state
                .mixing_origin_rule
                .height(concentration, h, self.state.mixing_threshold);
        self.state
            .column
            .set_mixing_origin(self.state.mixing_origin);
    }

    /// Advances grains and fluid by one engine time step (see the module docs).
    pub fn step(&mut self) {
        let threads = self.state.world.threads().clone();
        threads.enter(|| self.step_here());
    }

    /// One step on the calling thread (in the world's pool, if any).
    fn step_here(&mut self) {
        let dt = self.state.world.config().dt;
        let a_inf = self
            .state
            .forcing
            .acceleration(self.state.world.time() + 0.5 * dt);
        self.update_concentration();
        if self.state.world.engine() == Engine::Fast && self.state.terms == ForceTerms::NONE {
            self.inert_exchange();
        } else {
            self.exchange(dt, a_inf);
        }
        self.state.column.step(dt, a_inf);
    }

    /// Steps (c)–(e): eq 3.12's forces on the grains, the engine step and the reactions.
    fn exchange(&mut self, dt: f64, a_inf: [f64; 2]) {
        self.grain_forces(Vector3::new(a_inf[0], a_inf[1], 0.0));
        let (force, added_mass) = self
            .state
            .world
            .external_mut()
            .expect("CoupledWorld::new enables the external arrays");
        for g in &self.grains {
            force[g.body] = g.force.on_grain;
            added_mass[g.body] = g.force.added_mass;
        }
        if let Some(torque) = self.state.world.external_torque_mut() {
            self.grains.iter().for_each(|g| torque[g.body] = g.torque);
        }
        self.state.world.step();
        for g in &mut self.grains {
            let du_dt = (self.state.world.velocity(g.body) - g.velocity) / dt;
            g.reaction = g.force.on_fluid(&du_dt);
        }
        self.spread_reactions();
    }

    /// Steps (c)–(e) of the fast engine when every eq 3.12 term is off. Then
    /// `fluid_force` gives every grain exactly +0.0 force, +0.0 added mass and a +0.0
    /// reaction (each is +0.0 plus products with a zero factor), so the exchange is
    /// written as those zeros and skipped, with the same bits (spec/fast-path.md).
    fn inert_exchange(&mut self) {
        let (force, added_mass) = self
            .state
            .world
            .external_mut()
            .expect("CoupledWorld::new enables the external arrays");
        force.fill(Vector3::zeros());
        added_mass.fill(0.0);
        if let Some(torque) = self.state.world.external_torque_mut() {
            torque.fill(Vector3::zeros());
        }
        self.state.world.step();
        for c in 0..2 {
            self.state.column.grain_force_mut(c).fill(0.0);
        }
    }

    /// Advances `n` steps (entering the world's thread pool once).
    pub fn run(&mut self, n: u64) {
        let threads = self.state.world.threads().clone();
        threads.enter(|| (0..n).for_each(|_| self.step_here()));
    }

    /// Step (c): eq 3.12's force on every mobile grain from the volume-weighted slab
    /// velocity and acceleration (weights of the concentration update that starts the
    /// step), with pressure acceleration `a_inf`. Each grain writes only its own entry,
    /// so on several threads (`World::set_threads`) the grains are split among them.
    fn grain_forces(&mut self, a_inf: Vector3<f64>) {
        let s = &self.state;
        let cx = GrainContext {
            fluid: s.column.properties(),
            gravity: s
                .world
                .config()
                .effects
                .gravity
                .unwrap_or_else(Vector3::zeros),
            bodies: s.world.bodies(),
            elements: s.world.elements(),
            column: &s.column,
            shapes: &self.shapes,
            slab_weights: &self.slab_weights,
            weight_start: &self.weight_start,
            a_inf,
            terms: s.terms,
            closures: s.closures,
            projected: s.drag_area == CompositeDragArea::Projected,
            drag_torque: s.drag_torque,
            fluid_acceleration: s.fluid_acceleration,
        };
        let grains = &mut self.grains;
        match s.world.threads().pool() {
            None => grains.iter_mut().for_each(|g| cx.update(g)),
            Some(pool) => pool.install(|| {
                use rayon::prelude::*;
                grains
                    .par_iter_mut()
                    .with_min_len(GRAINS_PER_TASK)
                    .for_each(|g| cx.update(g))
            }),
        }
    }

    /// Step (e): each grain's horizontal reaction onto the slabs it occupied at the
    /// start of the step, weight V_i / V, per unit bed area.
    fn spread_reactions(&mut self) {
        let inv_area = 1.0 / self.bed_area();
        for c in 0..2 {
            let slab_force = self.state.column.grain_force_mut(c);
            slab_force.fill(0.0);
            for g in &self.grains {
                let per_volume = g.reaction[c] * inv_area / g.slab_volume;
                let weights =
                    &self.slab_weights[self.weight_start[g.body]..self.weight_start[g.body + 1]];
                for &(i, v) in weights {
                    slab_force[i] += per_volume * v;
                }
            }
        }
    }
}

/// Everything a [`CoupledWorld`] carries from step to step (its per-step scratch is
/// rebuilt each step), for checkpoints: restoring it and stepping on gives the same
/// numbers, bit for bit, as never having stopped.
#[derive(serde::Serialize, serde::Deserialize)]
struct CoupledState {
    world: World,
    column: SlabColumn,
    forcing: Forcing,
    terms: ForceTerms,
    mixing_threshold: f64,
    mixing_origin: f64,
    fluid_acceleration: FluidAcceleration,
    /// w of a composite's drag area (seed §5.6.1).
    area_weight: f64,
    /// Which drag area a composite takes (seed §5.6.1).
    drag_area: CompositeDragArea,
    /// Whether a composite's drag acts at its silhouette's centroid (a torque) or its CM.
    drag_torque: bool,
    closures: Closures,
    mixing_origin_rule: MixingOrigin,
}

impl serde::Serialize for CoupledWorld {
    /// The carried state only (no copy of the world).
    fn serialize<S: serde::Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        self.state.serialize(serializer)
    }
}

impl From<CoupledState> for CoupledWorld {
    /// Resumes from `state` (the world's external arrays already enabled).
    fn from(state: CoupledState) -> CoupledWorld {
        let kinds = &state.world.bodies().kind;
        let grains = (0..kinds.len())
            .filter(|&b| kinds[b] != BodyKind::Fixed)
            .map(|body| GrainStep {
                body,
                ..GrainStep::default()
            })
            .collect();
        let n_bodies = kinds.len();
        let mut coupled = CoupledWorld {
            state,
            shapes: Vec::with_capacity(n_bodies),
            slab_weights: Vec::new(),
            weight_start: Vec::with_capacity(n_bodies + 1),
            grains,
        };
        // The next step starts by recomputing the concentrations from the positions;
        // doing it here gives the same numbers.
        coupled.update_shapes();
        coupled.update_concentration();
        coupled
    }
}
