//! The simulation a scene asks for, and nothing more: grains alone (no fluid is
//! allocated), grains coupled to the slab column (eq 3.12), or the column alone (no
//! grains). [`Model::step`] advances any of them by one time step under the forcing it
//! holds as data; the model is what a checkpoint stores.

use crate::contact::ContactError;
use crate::coupling::coupled::CoupledWorld;
use crate::engine::{EngineError, World};
use crate::fluid::column::SlabColumn;
use crate::forcing::Forcing;
use crate::memory::HeapBytes;
use crate::particle::BodyKind;
use crate::scene::file::{FluidStart, FluidTop};
use crate::scene::{Scene, SceneError};
use serde::{Deserialize, Serialize};

/// The column stepped on its own: a fluid-only scene.
#[derive(Serialize, Deserialize)]
pub struct FluidOnly {
    pub column: SlabColumn,
    pub forcing: Forcing,
    pub steps: u64,
    pub dt: f64,
}

/// One of the three kinds of simulation. It serialises to what it carries from step to
/// step (a checkpoint); its engine choice is not part of it.
// One value per run: the size difference between variants costs nothing.
#[derive(Serialize, Deserialize)]
#[allow(clippy::large_enum_variant)]
pub enum Model {
    Grains(World),
    Coupled(CoupledWorld),
    Fluid(FluidOnly),
}

impl HeapBytes for Model {
    fn heap_bytes(&self) -> usize {
        match self {
            Model::Grains(w) => w.heap_bytes(),
            Model::Coupled(c) => c.heap_bytes(),
            Model::Fluid(f) => f.column.heap_bytes(),
        }
    }
}

impl Model {
    /// Builds the model of `scene` from its bodies, its fluid at rest or as a plug at u∞(0)
    /// (`fluid.start`), its top stress-free or held at u∞ (`fluid.top`).
    pub fn new(scene: &Scene) -> Result<Model, SceneError> {
        let engine_error = |e: &dyn std::fmt::Display| {
            scene
                .loaded
                .error("grains", format!("cannot build the grains: {e}"))
        };
        let world = match scene.config() {
            Some(config) if !scene.bodies.is_empty() => Some(
                World::new(config, scene.particle_set()?).map_err(|e| match e {
                    EngineError::Contact(ContactError::BoxTooSmall { axis, .. }) => {
                        scene.loaded.error(
                            &format!("domain.l{axis}_m"),
                            format!("domain.l{axis}_m: {e}"),
                        )
                    }
                    e => engine_error(&e),
                })?,
            ),
            _ => None,
        };
        let column = match (&scene.column, &scene.forcing) {
            (Some(c), Some(forcing)) => {
                let mut column =
                    SlabColumn::new(c.slabs, c.thickness, c.properties, c.mixing, c.theta)
                        .map_err(|e| scene.loaded.error("fluid", e.to_string()))?;
                // A new column is at rest; a plug start fills it with u∞(0).
                let u0 = forcing.velocity(0.0);
                if c.start == FluidStart::Plug {
                    for (k, u) in u0.iter().enumerate() {
                        column.velocity_mut(k).fill(*u);
                    }
                }
                if c.top == FluidTop::FreeStream {
                    column.hold_top_at_free_stream(u0);
                }
                Some((column, *c, forcing))
            }
            _ => None,
        };
        let mut model = match (world, column) {
            (Some(w), None) => Model::Grains(w),
            (Some(w), Some((column, spec, forcing))) => Model::Coupled(
                CoupledWorld::new(w, column, scene.terms, forcing.clone())
                    .and_then(|c| c.with_mixing_threshold(spec.mixing_threshold))
                    .and_then(|c| c.with_area_weight(spec.area_weight))
                    .map(|c| c.with_drag_area(spec.drag_area))
                    .map(|c| c.with_drag_torque(spec.drag_torque))
                    .and_then(|c| c.with_closures(spec.closures))
                    .map(|c| c.with_mixing_origin(spec.mixing_origin))
                    .map(|c| c.with_fluid_acceleration(spec.fluid_acceleration))
                    .map_err(|e| engine_error(&e))?,
            ),
            (None, Some((column, _, forcing))) => Model::Fluid(FluidOnly {
                column,
                forcing: forcing.clone(),
                steps: 0,
                dt: scene.dt,
            }),
            (None, None) => {
                return Err(scene.loaded.error(
                    "effects",
                    "the scene has neither grains nor a fluid: nothing to simulate",
                ))
            }
        };
        model.set_engine(scene.engine);
        model.set_threads(scene.threads).map_err(|e| {
            scene
                .loaded
                .error("run.threads", format!("run.threads: {e}"))
        })?;
        Ok(model)
    }

    /// Advances one time step.
    pub fn step(&mut self) {
        match self {
            Model::Grains(w) => w.step(),
            Model::Coupled(c) => c.step(),
            Model::Fluid(f) => {
                let t = f.steps as f64 * f.dt;
                f.column.step(f.dt, f.forcing.acceleration(t + 0.5 * f.dt));
                f.steps += 1;
            }
        }
    }

    /// Advances `n` steps (the grains' thread pool, if any, entered once).
    pub fn run(&mut self, n: u64) {
        match self {
            Model::Grains(w) => w.run(n),
            Model::Coupled(c) => c.run(n),
            Model::Fluid(_) => (0..n).for_each(|_| self.step()),
        }
    }

    /// Chooses the grains' engine (a fluid-only model has none).
    pub fn set_engine(&mut self, engine: crate::engine::Engine) {
        match self {
            Model::Grains(w) => w.set_engine(engine),
            Model::Coupled(c) => c.set_engine(engine),
            Model::Fluid(_) => {}
        }
    }

    /// Steps the grains on `threads` worker threads ([`World::set_threads`]; a
    /// fluid-only model has no grains and ignores it).
    pub fn set_threads(&mut self, threads: usize) -> Result<(), EngineError> {
        let threads = crate::engine::Threads::new(threads)?;
        match self {
            Model::Grains(w) => w.set_threads(threads),
            Model::Coupled(c) => c.world_mut().set_threads(threads),
            Model::Fluid(_) => {}
        }
        Ok(())
    }

    /// The grains' worker threads (one, no pool, for a fluid-only model).
    pub fn threads(&self) -> crate::engine::Threads {
        self.world()
            .map_or_else(Default::default, |w| w.threads().clone())
    }

    /// Simulated time (s).
    pub fn time(&self) -> f64 {
        match self {
            Model::Grains(w) => w.time(),
            Model::Coupled(c) => c.time(),
            Model::Fluid(f) => f.steps as f64 * f.dt,
        }
    }

    /// Steps taken.
    pub fn steps(&self) -> u64 {
        match self {
            Model::Grains(w) => w.stats().steps,
            Model::Coupled(c) => c.world().stats().steps,
            Model::Fluid(f) => f.steps,
        }
    }

    /// (mobile, fixed) bodies; (0, 0) for a fluid-only model.
    pub fn grain_counts(&self) -> (usize, usize) {
        self.world().map_or((0, 0), |w| {
            let kinds = &w.bodies().kind;
            let fixed = kinds.iter().filter(|&&k| k == BodyKind::Fixed).count();
            (kinds.len() - fixed, fixed)
        })
    }

    pub fn world(&self) -> Option<&World> {
        match self {
            Model::Grains(w) => Some(w),
            Model::Coupled(c) => Some(c.world()),
            Model::Fluid(_) => None,
        }
    }

    /// The grains, to change between steps (a settle phase's speed cap).
    pub fn world_mut(&mut self) -> Option<&mut World> {
        match self {
            Model::Grains(w) => Some(w),
            Model::Coupled(c) => Some(c.world_mut()),
            Model::Fluid(_) => None,
        }
    }

    pub fn column(&self) -> Option<&SlabColumn> {
        match self {
            Model::Grains(_) => None,
            Model::Coupled(c) => Some(c.column()),
            Model::Fluid(f) => Some(&f.column),
        }
    }

    /// z0, the mixing-length origin (m); None without grains in a fluid.
    pub fn bed_level(&self) -> Option<f64> {
        match self {
            Model::Coupled(c) => Some(c.mixing_origin()),
            _ => None,
        }
    }
}
