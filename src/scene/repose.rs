//! Angle-of-repose scenes (seed §5.5; spec/repose.md): their TOML schema, parsed and
//! validated into [`ReposeSetup`]s, one per shape, for `surfdem repose`.

use crate::repose::{self, Failure, GrainShape, ReposeSetup, Tilt};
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
struct Scene {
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
    let name = path.display();
    let text = std::fs::read_to_string(path).map_err(|e| format!("{name}: cannot read: {e}"))?;
    let scene: Scene = toml::from_str(&text).map_err(|e| {
        let at = e
            .span()
            .map(|s| format!(" (line {})", line_of(&text, s.start)))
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
        repose::validate(s).map_err(|e| format!("{name}: {}", field_names(e)))?;
        // Builds the bed once so lattice and box problems are reported before any run.
        repose::build(s).map_err(|e| format!("{name}: {}", field_names(e)))?;
    }
    Ok(ReposeScene {
        setups,
        repeats: scene.repeats,
    })
}

/// Library messages use the library's names; map the composite's to the scene's keys.
fn field_names(e: repose::ReposeError) -> String {
    e.to_string()
        .replace("gamma2 =", "shape.gamma2_rad =")
        .replace("ratio =", "shape.ratio =")
        .replace("r1 =", "radius_m =")
}
