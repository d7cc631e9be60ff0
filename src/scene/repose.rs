//! Angle-of-repose scenes (seed §5.5; spec/repose.md): their TOML schema, parsed and
//! validated into [`ReposeSetup`]s, one per shape, for `surfdem repose`.

use super::file::{
    BedCompositeShape, BedSection, DistributionSection, DomainSection, DtPolicy, EffectsSection,
    FixedSection, MaterialSection, RunSection, SceneFile, Stepper,
};
use super::load::LoadedScene;
use super::Scene;
use crate::engine::World;
use crate::repose::{self, Failure, GrainShape, ReposeError, ReposeSetup, Tilt};
use crate::shape::composite::Composite;
use serde::Deserialize;
use std::path::Path;

#[derive(Deserialize)]
#[serde(untagged)]
enum OneOrMany {
    One(f64),
    Many(Vec<f64>),
}

#[derive(Deserialize)]
#[serde(tag = "kind", rename_all = "lowercase", deny_unknown_fields)]
enum ShapeSpec {
    Sphere,
    Composite { ratio: f64, gamma2_rad: OneOrMany },
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct Material {
    k1_n_m: f64,
    restitution: f64,
    friction: f64,
    #[serde(default = "quartz")]
    density_kg_m3: f64,
}

fn quartz() -> f64 {
    crate::constants::QUARTZ_DENSITY
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct TiltSpec {
    start_deg: f64,
    step_deg: f64,
    hold_s: f64,
    max_deg: f64,
    #[serde(default)]
    ramp_s: f64,
    #[serde(default = "yes")]
    rotate_back: bool,
}

fn yes() -> bool {
    true
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct SettleSpec {
    ke: f64,
    max_s: f64,
    /// Gentle deposition (spec/bed.md): speeds capped while settling, m/s.
    max_speed_m_s: Option<f64>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct FailureSpec {
    speeds_sqrt_gd: Vec<f64>,
    end_window: f64,
    sustain_s: f64,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct ReposeFile {
    grains: usize,
    radius_m: f64,
    seed: u64,
    #[serde(default = "one")]
    repeats: usize,
    steps_per_collision: f64,
    box_d: [f64; 2],
    stopper_d: f64,
    lattice_gap: f64,
    lattice_jitter: f64,
    shape: ShapeSpec,
    material: Material,
    settle: SettleSpec,
    tilt: TiltSpec,
    failure: FailureSpec,
}

fn one() -> usize {
    1
}

/// 1-based line of a byte offset.
fn line_of(text: &str, offset: usize) -> usize {
    text[..offset.min(text.len())].matches('\n').count() + 1
}

/// A repose scene: one setup per shape (seed = the first seed) and the repeats a shape.
pub struct ReposeScene {
    pub setups: Vec<ReposeSetup>,
    pub repeats: usize,
}

/// Whether the file at `path` is a repose scene: TOML with a `[tilt]` table, which no
/// transport scene has. `surfdem check` validates such a file by [`load`].
pub fn is_repose_file(path: &Path) -> bool {
    std::fs::read_to_string(path)
        .ok()
        .and_then(|text| text.parse::<toml::Table>().ok())
        .is_some_and(|t| t.get("tilt").is_some_and(toml::Value::is_table))
}

/// Parses and validates a repose scene; an error is one line naming the file (and the
/// line of a TOML error) and the key with its allowed range.
pub fn load(path: &Path) -> Result<ReposeScene, String> {
    let text = std::fs::read_to_string(path)
        .map_err(|e| format!("{}: cannot read: {e}", path.display()))?;
    parse(&path.display().to_string(), &text)
}

/// [`load`] of scene `text`, its errors naming `name`.
pub fn parse(name: &str, text: &str) -> Result<ReposeScene, String> {
    let scene: ReposeFile = toml::from_str(text).map_err(|e| {
        let at = e
            .span()
            .map(|s| format!(" (line {})", line_of(text, s.start)))
            .unwrap_or_default();
        format!("{name}{at}: {}", e.message().replace('\n', " "))
    })?;
    let shapes: Vec<GrainShape> = match scene.shape {
        ShapeSpec::Sphere => vec![GrainShape::Sphere],
        ShapeSpec::Composite { ratio, gamma2_rad } => {
            let list = match gamma2_rad {
                OneOrMany::One(g) => vec![g],
                OneOrMany::Many(v) => v,
            };
            if list.is_empty() {
                return Err(format!(
                    "{name}: shape.gamma2_rad is empty: allowed a number or a non-empty list in [0, π] rad"
                ));
            }
            list.into_iter()
                .map(|gamma2| GrainShape::Composite { ratio, gamma2 })
                .collect()
        }
    };
    if !(1..=10_000).contains(&scene.repeats) {
        let e = crate::validate::OutOfRange::new("repeats", scene.repeats, "[1, 10000]");
        return Err(format!("{name}: {e}"));
    }
    let setups: Vec<ReposeSetup> = shapes
        .into_iter()
        .map(|shape| ReposeSetup {
            grains: scene.grains,
            radius: scene.radius_m,
            density: scene.material.density_kg_m3,
            shape,
            k1: scene.material.k1_n_m,
            restitution: scene.material.restitution,
            friction: scene.material.friction,
            box_d: scene.box_d,
            stopper_d: scene.stopper_d,
            lattice_gap: scene.lattice_gap,
            lattice_jitter: scene.lattice_jitter,
            steps_per_collision: scene.steps_per_collision,
            settle_ke: scene.settle.ke,
            settle_max_s: scene.settle.max_s,
            settle_max_speed: scene.settle.max_speed_m_s,
            tilt: Tilt {
                start_deg: scene.tilt.start_deg,
                step_deg: scene.tilt.step_deg,
                hold_s: scene.tilt.hold_s,
                max_deg: scene.tilt.max_deg,
                ramp_s: scene.tilt.ramp_s,
                rotate_back: scene.tilt.rotate_back,
            },
            failure: Failure {
                speeds: scene.failure.speeds_sqrt_gd.clone(),
                end_window: scene.failure.end_window,
                sustain_s: scene.failure.sustain_s,
            },
            seed: scene.seed,
        })
        .collect();
    for s in &setups {
        // Validates the setup and builds its bed once, so that range, lattice and box
        // problems are reported before any run.
        world(s).map_err(|e| format!("{name}: {}", field_names(e)))?;
    }
    Ok(ReposeScene {
        setups,
        repeats: scene.repeats,
    })
}

/// The transport-scene form of one repose setup (spec/repose.md, "Through the scene
/// builder"): the periodic box and the stoppers in metres, the grains a generated bed of
/// identical grains on the stoppers (a composite's equal-volume diameter holding R1 =
/// `radius`), gravity, contacts, the plane and rotation on, no fluid. The bed is not
/// settled here: the tilt test settles it by its own rest rule. `[run]`'s duration and
/// output cadence are one hold (the tilt test decides how many holds it runs).
pub fn scene_file(s: &ReposeSetup) -> SceneFile {
    let d = 2.0 * s.radius;
    let [lx, ly] = [s.box_d[0] * d, s.box_d[1] * d];
    let stopper = s.stopper_d * d;
    let (diameter, composite) = match s.shape {
        GrainShape::Sphere => (d, None),
        GrainShape::Composite { ratio, gamma2 } => {
            let unit = Composite::new(1.0, ratio, gamma2).ok();
            let nominal = unit.map_or(f64::NAN, |c| c.equal_volume_diameter());
            let shape = BedCompositeShape {
                ratio,
                gamma2_rad: gamma2,
            };
            (s.radius * nominal, Some(shape))
        }
    };
    SceneFile {
        run: RunSection {
            duration_s: s.tilt.hold_s,
            dt_s: None,
            stepper: Stepper::VelocityVerlet,
            steps_per_collision: s.steps_per_collision,
            // The scene default; the tilt test records the largest overlap instead.
            overlap_limit: 0.05,
            dt_policy: DtPolicy::Refuse,
            output_interval_s: s.tilt.hold_s,
            profile_interval_s: None,
            checkpoint_interval_s: None,
            trace_interval_s: None,
            seed: s.seed,
            engine: Default::default(),
            threads: 1,
        },
        domain: DomainSection {
            lx_m: lx,
            ly_m: ly,
            alpha_deg: 0.0,
            beta_deg: 0.0,
        },
        effects: EffectsSection {
            gravity: true,
            contacts: true,
            plane: true,
            rotation: true,
            ..Default::default()
        },
        material: Some(MaterialSection {
            density_kg_m3: s.density,
            k1_n_m: s.k1,
            restitution: s.restitution,
            k3_n_m: None,
            kt_n_m: None,
            friction: s.friction,
        }),
        fluid: None,
        forcing: None,
        bed: Some(BedSection {
            file: None,
            grains: Some(s.grains),
            distribution: Some(DistributionSection::Identical {
                diameter_m: diameter,
            }),
            composite,
            // One row along y at x = lx/2: a spacing of lx gives a single column in x.
            fixed: Some(FixedSection {
                diameter_m: stopper,
                spacing_x_m: lx,
                spacing_y_m: stopper,
            }),
            lattice_gap: s.lattice_gap,
            lattice_jitter: s.lattice_jitter,
            settle: None,
            seeded_shift: false,
        }),
        grains: Vec::new(),
    }
}

/// The world of one repose setup, validated and built by the scene builder from
/// [`scene_file`]; an error is the builder's message (the caller names the file).
pub fn world(s: &ReposeSetup) -> Result<World, ReposeError> {
    repose::validate(s)?;
    let loaded = LoadedScene {
        path: Default::default(),
        text: String::new(),
        file: scene_file(s),
    };
    let scene = Scene::new(loaded).map_err(|e| ReposeError::Bed(e.message))?;
    let set = scene
        .particle_set()
        .map_err(|e| ReposeError::Bed(e.message))?;
    let config = scene
        .config()
        .expect("a repose scene has grains and a material");
    Ok(World::new(config, set)?)
}

/// Library messages use the library's names; map the composite's to the scene's keys.
fn field_names(e: repose::ReposeError) -> String {
    e.to_string()
        .replace("gamma2 =", "shape.gamma2_rad =")
        .replace("ratio =", "shape.ratio =")
        .replace("r1 =", "radius_m =")
}
