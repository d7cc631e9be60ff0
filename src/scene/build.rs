//! A parsed scene → a validated [`Scene`]: every range checked with the field named,
//! the bodies listed (`bodies.rs`: explicit `[[grains]]`, a generated lattice bed or a
//! saved bed), the forcing built (`forcing.rs`), the time step fixed. `Model::new` (`crate::sim`) then builds only what the effects
//! ask for.

use super::bodies::{bodies, check_explicit_overlaps, particle_set, BodySpec};
use super::file::*;
use super::forcing::forcing;
use super::limits::within;
use super::load::{LoadedScene, SceneError};
use crate::coupling::grain_force::ForceTerms;
use crate::engine::{timestep, Config, ContactModel, DtCheck, Effects, Engine, Stepper};
use crate::fluid::column::FluidProperties;
use crate::fluid::eddy_viscosity::MixingLength;
use crate::forcing::Forcing;
use crate::particle::ParticleSet;
use crate::theory::bed_frame::Slope;
use crate::validate::{require, OutOfRange};
use nalgebra::Vector3;

/// The slab column to build.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ColumnSpec {
    pub slabs: usize,
    pub thickness: f64,
    pub properties: FluidProperties,
    pub mixing: Option<MixingLength>,
    pub theta: f64,
    pub mixing_threshold: f64,
    pub drag_area: crate::coupling::grain_force::CompositeDragArea,
    pub area_weight: f64,
    /// A composite's drag at its silhouette's centroid, with its torque (spec/coupling.md).
    pub drag_torque: bool,
    pub closures: crate::coupling::closures::Closures,
    pub mixing_origin: crate::coupling::coupled::MixingOrigin,
    pub fluid_acceleration: crate::coupling::coupled::FluidAcceleration,
    pub start: FluidStart,
    pub top: FluidTop,
}

/// Output and checkpoint cadences (s).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Cadence {
    pub output: f64,
    pub profile: f64,
    pub checkpoint: Option<f64>,
    pub trace: f64,
}

/// A validated scene.
#[derive(Debug, Clone)]
pub struct Scene {
    pub loaded: LoadedScene,
    pub effects: EffectsSection,
    /// Grain density (kg/m³) and contact laws; None without grains.
    pub material: Option<(f64, ContactModel)>,
    pub bodies: Vec<BodySpec>,
    pub box_lengths: [f64; 2],
    pub gravity: Vector3<f64>,
    pub column: Option<ColumnSpec>,
    pub terms: ForceTerms,
    pub forcing: Option<Forcing>,
    pub dt: f64,
    /// The stability limit t_c / steps_per_collision (s); None without contacts.
    pub dt_limit: Option<f64>,
    pub stepper: Stepper,
    pub engine: Engine,
    /// Worker threads of the step (`run.threads`).
    pub threads: usize,
    pub dt_check: DtCheck,
    pub duration: f64,
    /// Largest contact overlap a run tolerates, fraction of the smaller diameter.
    pub overlap_limit: f64,
    pub cadence: Cadence,
    /// Settle phase of a generated bed, before the run.
    pub settle: Option<SettleSection>,
}

/// [`crate::validate::require`] for a scene key: `Err` names the key (and its line).
fn check(
    scene: &LoadedScene,
    field: &str,
    value: f64,
    ok: bool,
    allowed: &str,
) -> Result<f64, SceneError> {
    require(field.to_string(), value, ok, allowed.to_string()).map_err(|e| scene.range_error(e))
}

impl Scene {
    /// Validates a loaded scene.
    pub fn new(loaded: LoadedScene) -> Result<Scene, SceneError> {
        let f = loaded.file.clone();
        let s = &loaded;
        let effects = f.effects;
        let lx = within(s, "domain.lx_m", "domain.lx_m", f.domain.lx_m)?;
        let ly = within(s, "domain.ly_m", "domain.ly_m", f.domain.ly_m)?;
        let slope = Slope::from_degrees(f.domain.alpha_deg, f.domain.beta_deg)
            .map_err(|e| s.error("domain.beta_deg", format!("domain: {e}")))?;
        let g = slope.gravity_sim_frame(crate::constants::GRAVITY);
        let gravity = Vector3::new(g[0], g[1], g[2]);
        let (column, forcing) = fluid(s, &f)?;
        let duration = within(s, "run.duration_s", "run.duration_s", f.run.duration_s)?;
        within(s, "run.threads", "run.threads", f.run.threads as f64)?;
        let overlap_limit = within(
            s,
            "run.overlap_limit",
            "run.overlap_limit",
            f.run.overlap_limit,
        )?;
        if let Some(Forcing::Series(ts)) = &forcing {
            let (t0, t1) = ts.span();
            if t0 > 0.0 || t1 < duration {
                return Err(s.error("forcing.time_series.path", format!(
                    "the forcing time series spans [{t0}, {t1}] s: it must cover the run [0, {duration}] s")));
            }
        }
        let (bodies, settle) = bodies(s, &f, [lx, ly])?;
        let material = match (&f.material, bodies.is_empty()) {
            (_, true) => None,
            (None, false) => return Err(s.error("material", "grains need a [material] table")),
            (Some(m), false) => Some(material(s, m)?),
        };
        let set = material
            .map(|(density, _)| particle_set(s, &bodies, density))
            .transpose()?;
        if let (Some(set), false) = (&set, f.grains.is_empty()) {
            check_explicit_overlaps(s, set)?;
        }
        let (dt, dt_limit, dt_check) = time_step(s, &f, &material, &set)?;
        let interval = |field: &str, v: Option<f64>, default: f64| -> Result<f64, SceneError> {
            let v = within(s, field, field, v.unwrap_or(default))?;
            check(s, field, v, v >= dt, &format!(">= dt = {dt:e} s"))
        };
        let output = interval("run.output_interval_s", Some(f.run.output_interval_s), 0.0)?;
        let cadence = Cadence {
            output,
            profile: interval("run.profile_interval_s", f.run.profile_interval_s, output)?,
            checkpoint: f
                .run
                .checkpoint_interval_s
                .map(|c| interval("run.checkpoint_interval_s", Some(c), c))
                .transpose()?,
            trace: interval("run.trace_interval_s", f.run.trace_interval_s, output)?,
        };
        Ok(Scene {
            effects,
            material,
            bodies,
            box_lengths: [lx, ly],
            gravity,
            column,
            terms: ForceTerms {
                buoyancy: effects.buoyancy,
                fluid_acceleration: effects.fluid_acceleration,
                added_mass: effects.added_mass,
                drag: effects.drag,
            },
            forcing,
            dt,
            dt_limit,
            stepper: f.run.stepper,
            engine: f.run.engine,
            threads: f.run.threads,
            dt_check,
            duration,
            overlap_limit,
            cadence,
            settle,
            loaded,
        })
    }

    /// The engine configuration (None without grains).
    pub fn config(&self) -> Option<Config> {
        let (_, contact) = self.material?;
        let effects = self.effects;
        Some(Config {
            dt: self.dt,
            stepper: self.stepper,
            effects: Effects {
                gravity: effects.gravity.then_some(self.gravity),
                contacts: effects.contacts,
                plane: effects.plane,
                rotation: effects.rotation,
            },
            contact,
            box_lengths: self.box_lengths,
            skin: None,
            // The scene's own check: `Scene::new` decided dt with the engine's formula
            // (`timestep::smallest_collision_time` / steps_per_collision on the same
            // bodies), so the engine's check agrees with it and refuses nothing new.
            dt_check: self.dt_check,
        })
    }

    /// The bodies as an engine particle set.
    pub fn particle_set(&self) -> Result<ParticleSet, SceneError> {
        let density = self
            .material
            .map_or(crate::constants::QUARTZ_DENSITY, |m| m.0);
        particle_set(&self.loaded, &self.bodies, density)
    }
}

/// The slab column and the forcing the effects ask for: none without the fluid (and then
/// no fluid term, `[fluid]` or `[forcing]` may be given); a rest start moved to the
/// forcing's zero up-crossing; a steady pressure gradient's column stress-free on top.
fn fluid(
    s: &LoadedScene,
    f: &SceneFile,
) -> Result<(Option<ColumnSpec>, Option<Forcing>), SceneError> {
    let effects = f.effects;
    let fluid_terms = [
        ("eddy_viscosity", effects.eddy_viscosity),
        ("buoyancy", effects.buoyancy),
        ("fluid_acceleration", effects.fluid_acceleration),
        ("added_mass", effects.added_mass),
        ("drag", effects.drag),
    ];
    if !effects.fluid {
        if let Some((name, _)) = fluid_terms.iter().find(|t| t.1) {
            return Err(s.error(
                &format!("effects.{name}"),
                format!("effects.{name} = true needs effects.fluid = true"),
            ));
        }
        for (table, present) in [
            ("fluid", f.fluid.is_some()),
            ("forcing", f.forcing.is_some()),
        ] {
            if present {
                return Err(s.error(&format!("{table}.x"), format!("[{table}] is given but effects.fluid = false: remove it or enable the fluid")));
            }
        }
    }
    let column = match (effects.fluid, &f.fluid) {
        (true, None) => {
            return Err(s.error(
                "effects.fluid",
                "effects.fluid = true needs a [fluid] table",
            ))
        }
        (true, Some(fl)) => Some(column_spec(s, fl, effects.eddy_viscosity)?),
        _ => None,
    };
    // A drag torque needs a drag to act and rotation to turn; otherwise it would silently
    // change nothing.
    if let Some((name, _)) = [("drag", effects.drag), ("rotation", effects.rotation)]
        .iter()
        .find(|t| column.is_some_and(|c| c.drag_torque) && !t.1)
    {
        return Err(s.error(
            "fluid.composite_drag_torque",
            format!("fluid.composite_drag_torque = true needs effects.{name} = true"),
        ));
    }
    let forcing = match (effects.fluid, &f.forcing) {
        (true, None) => {
            return Err(s.error(
                "effects.fluid",
                "effects.fluid = true needs a [forcing.<kind>] table",
            ))
        }
        (true, Some(fs)) => Some(forcing(s, fs)?),
        _ => None,
    };
    // A rest start begins the run at a zero up-crossing of u∞ (spec/forcing.md).
    let forcing = match (&column, forcing) {
        (Some(c), Some(fo)) if c.start == FluidStart::Rest => {
            let t0 = fo.rest_origin().map_err(|why| {
                s.error("fluid.start", format!(
                    "fluid.start = \"rest\" needs a free stream that passes through u = 0 rising: {why} (set fluid.start = \"plug\")"))
            })?;
            Some(fo.starting_at(t0))
        }
        (_, fo) => fo,
    };
    // A steady pressure gradient's free stream u∞ = a t is unbounded: its column is the
    // open channel, with a stress-free top (spec/fluid.md, "The top").
    let column = match (column, &forcing) {
        (Some(c), Some(Forcing::PressureGradient { .. })) if c.top == FluidTop::FreeStream => {
            if f.fluid.as_ref().is_some_and(|fl| fl.top.is_some()) {
                return Err(s.error("fluid.top", "fluid.top = \"free_stream\" needs a bounded free stream: a steady pressure gradient's u∞ = a t grows without bound (use top = \"stress_free\", the open channel)"));
            }
            Some(ColumnSpec {
                top: FluidTop::StressFree,
                ..c
            })
        }
        (c, _) => c,
    };
    Ok((column, forcing))
}

/// The time-step check and dt: the requested `run.dt_s` (refused above t_c /
/// steps_per_collision under `dt_policy = "refuse"`), else that limit; with the
/// limit of the lightest pair when contacts are on (seed §3.3.3.1).
fn time_step(
    s: &LoadedScene,
    f: &SceneFile,
    material: &Option<(f64, ContactModel)>,
    set: &Option<ParticleSet>,
) -> Result<(f64, Option<f64>, DtCheck), SceneError> {
    let effects = f.effects;
    let dt_check = DtCheck {
        steps_per_collision: within(
            s,
            "run.steps_per_collision",
            "run.steps_per_collision",
            f.run.steps_per_collision,
        )?,
        policy: f.run.dt_policy,
    };
    let collision_time = match (material, set, effects.contacts || effects.plane) {
        (Some((_, model)), Some(set), true) => {
            timestep::smallest_collision_time(&set.bodies, model.normal.k1)
        }
        _ => None,
    };
    let requested = f
        .run
        .dt_s
        .map(|dt| within(s, "run.dt_s", "run.dt_s", dt))
        .transpose()?;
    let (dt, report) = timestep::choose_dt(requested, collision_time, dt_check).map_err(|why| match why {
        timestep::DtRefusal::TooLarge(r) => {
            let allowed = format!(
                "<= {:e} s = collision time {:e} s / steps_per_collision {} (or set run.dt_policy = \"warn\")",
                r.limit, r.collision_time, dt_check.steps_per_collision);
            s.range_error(OutOfRange::new("run.dt_s", format!("{:e}", r.dt), allowed))
        }
        timestep::DtRefusal::Required => s.error(
            "run.dt_s",
            "run.dt_s is required when there are no contacts to set it",
        ),
    })?;
    Ok((dt, report.map(|r| r.limit), dt_check))
}

fn column_spec(s: &LoadedScene, f: &FluidSection, eddy: bool) -> Result<ColumnSpec, SceneError> {
    let slabs = f.slabs;
    within(s, "fluid.slabs", "fluid.slabs", slabs as f64)?;
    Ok(ColumnSpec {
        slabs,
        thickness: within(
            s,
            "fluid.slab_thickness_m",
            "fluid.slab_thickness_m",
            f.slab_thickness_m,
        )?,
        properties: FluidProperties {
            density: within(
                s,
                "fluid.density_kg_m3",
                "fluid.density_kg_m3",
                f.density_kg_m3,
            )?,
            kinematic_viscosity: within(
                s,
                "fluid.kinematic_viscosity_m2_s",
                "fluid.kinematic_viscosity_m2_s",
                f.kinematic_viscosity_m2_s,
            )?,
        },
        mixing: if eddy {
            let k = f.mixing_length_constant;
            Some(MixingLength {
                kappa: within(
                    s,
                    "fluid.mixing_length_constant",
                    "fluid.mixing_length_constant",
                    k,
                )?,
                z0: 0.0,
            })
        } else {
            None
        },
        theta: within(s, "fluid.theta", "fluid.theta", f.theta)?,
        mixing_threshold: within(
            s,
            "fluid.mixing_threshold",
            "fluid.mixing_threshold",
            f.mixing_threshold,
        )?,
        drag_area: f.composite_drag_area,
        area_weight: area_weight(s, f)?,
        drag_torque: f.composite_drag_torque,
        closures: crate::coupling::closures::Closures {
            drag_multiplier: within(
                s,
                "fluid.drag_multiplier",
                "fluid.drag_multiplier",
                f.drag_multiplier,
            )?,
            hindered_drag: f.hindered_drag,
            added_mass: f.added_mass,
            drag_per_slab: f.drag_per_slab,
        },
        mixing_origin: f.mixing_origin,
        fluid_acceleration: match f.fluid_acceleration_at_grains {
            AccelerationSource::FreeStream => {
                crate::coupling::coupled::FluidAcceleration::FreeStream
            }
            AccelerationSource::Slabs => crate::coupling::coupled::FluidAcceleration::Slabs,
        },
        start: f.start,
        top: f.top.unwrap_or(FluidTop::FreeStream),
    })
}

/// w of the blend (`fluid.area_weight`, default `DEFAULT_AREA_WEIGHT`): the key is refused
/// with another `composite_drag_area`, where it would silently change nothing.
fn area_weight(s: &LoadedScene, f: &FluidSection) -> Result<f64, SceneError> {
    use crate::coupling::grain_force::{CompositeDragArea, DEFAULT_AREA_WEIGHT};
    match (f.area_weight, f.composite_drag_area) {
        (None, _) => Ok(DEFAULT_AREA_WEIGHT),
        (Some(w), CompositeDragArea::Blend) => {
            within(s, "fluid.area_weight", "fluid.area_weight", w)
        }
        (Some(w), other) => Err(s.error(
            "fluid.area_weight",
            format!(
                "fluid.area_weight = {w} applies to composite_drag_area = \"blend\" only, not {}: remove it",
                serde_json::json!(other)
            ),
        )),
    }
}

fn material(s: &LoadedScene, m: &MaterialSection) -> Result<(f64, ContactModel), SceneError> {
    let density = within(
        s,
        "material.density_kg_m3",
        "material.density_kg_m3",
        m.density_kg_m3,
    )?;
    let k1 = within(s, "material.k1_n_m", "material.k1_n_m", m.k1_n_m)?;
    let e = within(
        s,
        "material.restitution",
        "material.restitution",
        m.restitution,
    )?;
    let mu = within(s, "material.friction", "material.friction", m.friction)?;
    let mut model = ContactModel::new(k1, e, mu)
        .map_err(|err| s.error("material.k1_n_m", format!("material: {err}")))?;
    if let Some(k3) = m.k3_n_m {
        let k3 = within(s, "material.k3_n_m", "material.k3_n_m", k3)?;
        model.normal = crate::contact::normal::WaltonBraun::new(k1, model.normal.k2, k3)
            .map_err(|err| s.error("material.k3_n_m", format!("material: {err}")))?;
    }
    if let Some(kt) = m.kt_n_m {
        model.tangential = crate::contact::tangential::TangentialSpring::new(
            within(s, "material.kt_n_m", "material.kt_n_m", kt)?,
            mu,
        )
        .map_err(|err| s.error("material.kt_n_m", format!("material: {err}")))?;
    }
    Ok((density, model))
}
