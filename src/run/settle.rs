//! The settle phase of a generated bed (seed §3.3.1): the lattice falls under gravity
//! (with the scene's fluid at rest, if any) until the rms grain speed falls below a
//! threshold, checked at a fixed cadence, or a time limit passes. The settled bodies
//! (spheres, or composites with their orientations) become the run's initial bed, at
//! rest, and can be saved (`surfdem settle`).
//! The loop itself is `engine::rest::until_rest`, shared with the tilt test (`repose`),
//! which settles to its own rest measure (spec/repose.md, "Protocol").

use crate::bed::bed_file::{BedBody, BedComposite};
use crate::engine::rest::{until_rest, CappedStep, RestRule};
use crate::forcing::Forcing;
use crate::particle::BodyKind;
use crate::scene::bodies::{saved_body, BodySpec};
use crate::scene::build::Scene;
use crate::scene::file::SettleSection;
use crate::scene::SceneError;
use crate::sim::Model;
use nalgebra::Vector3;

/// How the settle phase ended.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct SettleReport {
    pub time_s: f64,
    pub rms_speed_m_s: f64,
    pub converged: bool,
}

/// A model with its fluid settles as its world does, the fluid stepping with it.
impl CappedStep for Model {
    fn step_capped(&mut self, cap: Option<f64>) {
        self.step();
        if let (Some(v), Some(w)) = (cap, self.world_mut()) {
            w.cap_speeds(v);
        }
    }
}

/// rms speed of the mobile bodies (m/s).
fn rms_speed(model: &Model) -> f64 {
    let Some(w) = model.world() else { return 0.0 };
    let b = w.bodies();
    let (sum, n) = (0..w.len())
        .filter(|&i| b.kind[i] != BodyKind::Fixed)
        .fold((0.0, 0usize), |(s, n), i| {
            (s + b.velocity[i].norm_squared(), n + 1)
        });
    if n == 0 {
        0.0
    } else {
        (sum / n as f64).sqrt()
    }
}

/// Settles `scene`'s bodies under `settle` and returns the resting bed (a progress bar
/// on stderr unless `quiet`).
pub fn settle(
    scene: &Scene,
    settle: &SettleSection,
    quiet: bool,
) -> Result<(Vec<BedBody>, SettleReport), SceneError> {
    let s = &scene.loaded;
    for (field, v) in [
        ("bed.settle.rms_speed_m_s", settle.rms_speed_m_s),
        ("bed.settle.max_time_s", settle.max_time_s),
        ("bed.settle.check_interval_s", settle.check_interval_s),
    ]
    .into_iter()
    .chain(
        settle
            .max_speed_m_s
            .map(|v| ("bed.settle.max_speed_m_s", v)),
    ) {
        crate::scene::limits::within(s, field, field, v)?;
    }
    let mut still = scene.clone();
    still.forcing = scene.forcing.as_ref().map(|_| Forcing::PressureGradient {
        acceleration: [0.0; 2],
    });
    // A zero pressure gradient has u∞(0) = 0: the column starts at rest.
    let mut model = Model::new(&still)?;
    let check_every = ((settle.check_interval_s / scene.dt).round() as u64).max(1);
    let max_steps = (settle.max_time_s / scene.dt).ceil() as u64;
    let rule = RestRule {
        check_every,
        max_checks: max_steps.div_ceil(check_every),
        cap: settle.max_speed_m_s,
        threshold: settle.rms_speed_m_s,
    };
    let bar = super::progress_bar(max_steps, quiet, "settling: rms speed {msg} m/s");
    let (converged, rms) = until_rest(&mut model, &rule, rms_speed, |m, rms| {
        bar.set_position(m.steps());
        bar.set_message(format!("{rms:.2e}"));
    });
    bar.finish_and_clear();
    let report = SettleReport {
        time_s: model.time(),
        rms_speed_m_s: rms,
        converged,
    };
    let w = model.world().expect("a settle phase has grains");
    let (b, e) = (w.bodies(), w.elements());
    // The world's bodies are the scene's, in order (`particle_set`); a composite's shape
    // comes from its spec, its place and orientation from the world.
    let bed = scene
        .bodies
        .iter()
        .enumerate()
        .map(|(i, spec)| BedBody {
            fixed: b.kind[i] == BodyKind::Fixed,
            diameter: 2.0 * e.radius[b.first_element[i] as usize],
            centre: w.position(i),
            composite: match spec {
                BodySpec::Composite(c) => Some(BedComposite {
                    ratio: c.ratio,
                    shape: c.shape,
                    orientation: w.orientation(i),
                }),
                BodySpec::Sphere { .. } => None,
            },
        })
        .collect();
    Ok((bed, report))
}

/// `scene` with its bodies replaced by the settled bed (at rest).
pub fn with_bed(scene: &Scene, bed: &[BedBody]) -> Scene {
    let mut out = scene.clone();
    out.bodies = bed
        .iter()
        .map(|b| saved_body(b, Vector3::zeros()))
        .collect();
    out.settle = None;
    out
}
