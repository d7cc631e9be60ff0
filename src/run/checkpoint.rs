//! Checkpoints: everything needed to continue a run bit for bit, in `DIR/checkpoint.bin`,
//! written to a temporary file, then renamed. The file (spec/run.md, "Checkpoints"):
//! [`MAGIC`], the format version (u32), the writing surfdem's version (a length byte and
//! the text), the body's length and FNV-1a 64 checksum (u64 each), then the body: the
//! [`Checkpoint`] in postcard (f64 as raw bits). All integers little-endian.

use super::state::RunState;
use super::RunError;
use crate::scene::{load, Scene};
use crate::sim::Model;
use serde::{Deserialize, Serialize};
use std::path::{Path, PathBuf};

/// The checkpoint file of a run folder.
pub const FILE: &str = "checkpoint.bin";

/// A run's resumable state: the scene as read, the model, the run's own state and the
/// length of every partial output, at one step.
#[derive(Serialize, Deserialize)]
pub struct Checkpoint {
    /// The scene file as it was read, and where (relative paths in it resolve there).
    pub scene_path: PathBuf,
    pub scene_text: String,
    pub step: u64,
    pub model: Model,
    pub run: RunState,
    /// Length in bytes of each partial output at the checkpoint.
    pub lengths: Vec<(String, u64)>,
}

impl Checkpoint {
    /// The scene, re-read from the stored text.
    pub fn scene(&self) -> Result<Scene, RunError> {
        let loaded = load::parse(&self.scene_path, self.scene_text.clone())?;
        Ok(Scene::new(loaded)?)
    }

    /// Writes the checkpoint of `model` at its step (outputs up to this step already
    /// written), with `run` (its wall time including this session's).
    pub fn save(
        out: &Path,
        scene: &Scene,
        model: &Model,
        run: &RunState,
        lengths: Vec<(String, u64)>,
    ) -> Result<(), RunError> {
        // The fields of a `Checkpoint`, in its order, by reference: the same bytes without
        // copying the model.
        #[derive(Serialize)]
        struct Snapshot<'a> {
            scene_path: &'a Path,
            scene_text: &'a str,
            step: u64,
            model: &'a Model,
            run: &'a RunState,
            lengths: Vec<(String, u64)>,
        }
        let snapshot = Snapshot {
            scene_path: &scene.loaded.path,
            scene_text: &scene.loaded.text,
            step: model.steps(),
            model,
            run,
            lengths,
        };
        let body = postcard::to_stdvec(&snapshot).map_err(|e| RunError::io(&out.join(FILE), e))?;
        let bytes = encode(&body);
        let path = out.join(FILE);
        crate::io::write_atomic(&path, bytes).map_err(|e| RunError::io(&path, e))
    }

    /// Reads `out/checkpoint.bin`.
    pub fn read(out: &Path) -> Result<Checkpoint, RunError> {
        let path = out.join(FILE);
        let bytes =
            std::fs::read(&path).map_err(|e| RunError::io(&path, format!("cannot resume: {e}")))?;
        let refuse = |why: String| RunError::io(&path, format!("cannot resume: {why}"));
        let body = decode(&bytes).map_err(refuse)?;
        postcard::from_bytes(body).map_err(|e| {
            refuse(format!(
                "the checkpoint's body does not decode ({e}): corrupted, or written by a build with other state types"
            ))
        })
    }
}

/// The first bytes of every checkpoint file.
pub const MAGIC: &[u8] = b"surfdem checkpoint\n";
/// The layout this build writes and reads (1 was the unversioned bincode file of
/// surfdem before 2026-12-18; 2 had no `fluid.top` in the slab column; 3 kept the
/// forcing in the scene and the run's samples beside the model, not in a `RunState`;
/// 4's flux samples had no transverse flux q_y; 5's coupled world had no composite drag
/// area choice; 6's world had no external torque, nor its coupled world the drag torque
/// choice).
pub const FORMAT_VERSION: u32 = 7;

fn fnv1a(bytes: &[u8]) -> u64 {
    bytes.iter().fold(0xcbf2_9ce4_8422_2325, |h, &b| {
        (h ^ b as u64).wrapping_mul(0x0100_0000_01b3)
    })
}

/// The file for a postcard `body`.
fn encode(body: &[u8]) -> Vec<u8> {
    let version = env!("CARGO_PKG_VERSION").as_bytes();
    let mut out = Vec::with_capacity(MAGIC.len() + 29 + version.len() + body.len());
    out.extend_from_slice(MAGIC);
    out.extend_from_slice(&FORMAT_VERSION.to_le_bytes());
    out.push(version.len() as u8);
    out.extend_from_slice(version);
    out.extend_from_slice(&(body.len() as u64).to_le_bytes());
    out.extend_from_slice(&fnv1a(body).to_le_bytes());
    out.extend_from_slice(body);
    out
}

/// The body of checkpoint file `bytes`, or why it cannot be read.
pub fn decode(bytes: &[u8]) -> Result<&[u8], String> {
    let mut rest = bytes.strip_prefix(MAGIC).ok_or(
        "not a surfdem checkpoint of format 2 or later (no header: a file of another program, or of surfdem before 2026-12-18)",
    )?;
    let mut take = |n: usize| -> Result<&[u8], String> {
        let (head, tail) = rest
            .split_at_checked(n)
            .ok_or("the checkpoint is truncated (its header is incomplete)")?;
        rest = tail;
        Ok(head)
    };
    let format = u32::from_le_bytes(take(4)?.try_into().expect("4 bytes"));
    let writer_len = take(1)?[0] as usize;
    let writer = String::from_utf8_lossy(take(writer_len)?).into_owned();
    if format != FORMAT_VERSION {
        return Err(format!(
            "checkpoint format {format} (written by surfdem {writer}); this surfdem ({}) reads format {FORMAT_VERSION}: resume it with the surfdem that wrote it",
            env!("CARGO_PKG_VERSION")
        ));
    }
    let len = u64::from_le_bytes(take(8)?.try_into().expect("8 bytes"));
    let sum = u64::from_le_bytes(take(8)?.try_into().expect("8 bytes"));
    let body = rest;
    if body.len() as u64 != len {
        return Err(format!(
            "the checkpoint is truncated or padded: its body has {} bytes, its header says {len}",
            body.len()
        ));
    }
    if fnv1a(body) != sum {
        return Err("the checkpoint is corrupted: its checksum does not match its body".into());
    }
    Ok(body)
}

/// Removes the checkpoint of a finished run.
pub fn remove(out: &Path) {
    let _ = std::fs::remove_file(out.join(FILE));
}
