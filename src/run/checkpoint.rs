//! Checkpoints: everything needed to continue a run bit for bit, in `DIR/checkpoint.bin`
//! (bincode; f64 stored as raw bits). Written to a temporary file, then renamed.

use super::outputs::Outputs;
use super::settle::SettleReport;
use super::{RunError, RunOptions};
use crate::observe::periods::Sample;
use crate::scene::model::{Model, ModelState};
use crate::scene::{load, Scene};
use serde::{Deserialize, Serialize};
use std::path::{Path, PathBuf};

/// The checkpoint file of a run folder.
pub const FILE: &str = "checkpoint.bin";

/// A run's resumable state.
#[derive(Clone, Serialize, Deserialize)]
pub struct Checkpoint {
    /// The scene file as it was read, and where (relative paths in it resolve there).
    pub scene_path: PathBuf,
    pub scene_text: String,
    pub step: u64,
    pub model: Option<ModelState>,
    /// flux.csv samples for the per-period statistics.
    pub samples: Vec<Sample>,
    /// Length in bytes of each partial output at the checkpoint.
    pub lengths: Vec<(String, u64)>,
    pub wall_time_s: f64,
    pub settle: Option<SettleReport>,
    pub trace: bool,
    pub vtk: bool,
    pub vtk_frames: Vec<(f64, String)>,
}

impl Checkpoint {
    /// The state of a run about to start.
    pub fn start(scene: &Scene, settle: Option<SettleReport>, options: RunOptions) -> Checkpoint {
        Checkpoint {
            scene_path: scene.loaded.path.clone(),
            scene_text: scene.loaded.text.clone(),
            step: 0,
            model: None,
            samples: Vec::new(),
            lengths: Vec::new(),
            wall_time_s: 0.0,
            settle,
            trace: options.trace,
            vtk: options.vtk,
            vtk_frames: Vec::new(),
        }
    }

    /// The scene, re-read from the stored text.
    pub fn scene(&self) -> Result<Scene, RunError> {
        let loaded = load::parse(&self.scene_path, self.scene_text.clone())?;
        Ok(Scene::new(loaded)?)
    }

    /// Writes the checkpoint for `step` (outputs up to this step already written).
    pub fn save(
        &self,
        out: &Path,
        step: u64,
        model: &Model,
        outputs: &mut Outputs,
        wall_s: f64,
    ) -> Result<(), RunError> {
        let snapshot = Checkpoint {
            step,
            model: Some(model.state()),
            lengths: outputs.lengths()?,
            vtk_frames: outputs.vtk_frames(),
            wall_time_s: self.wall_time_s + wall_s,
            ..self.clone()
        };
        let bytes = bincode::serialize(&snapshot).map_err(|e| RunError::io(&out.join(FILE), e))?;
        let tmp = out.join(format!("{FILE}.tmp"));
        std::fs::write(&tmp, bytes).map_err(|e| RunError::io(&tmp, e))?;
        std::fs::rename(&tmp, out.join(FILE)).map_err(|e| RunError::io(&out.join(FILE), e))
    }

    /// Reads `out/checkpoint.bin`.
    pub fn read(out: &Path) -> Result<Checkpoint, RunError> {
        let path = out.join(FILE);
        let bytes =
            std::fs::read(&path).map_err(|e| RunError::io(&path, format!("cannot resume: {e}")))?;
        bincode::deserialize(&bytes).map_err(|e| {
            RunError::io(
                &path,
                format!("not a surfdem checkpoint of this version: {e}"),
            )
        })
    }
}

/// Removes the checkpoint of a finished run.
pub fn remove(out: &Path) {
    let _ = std::fs::remove_file(out.join(FILE));
}
