//! Runs a campaign takes from other campaign folders instead of making them again
//! (`reuse = ["DIR", …]` in the campaign file; spec/campaign.md, "Shared runs").
//!
//! A finished run of a listed folder stands in for a run of this campaign when the two
//! scene files parse to the same scene, their file paths (`bed.file`,
//! `forcing.time_series.path`) compared as the files they name. The steps are
//! deterministic, so the same scene gives the same run to the last bit; its `flux.csv` and
//! `summary.json` (and `profiles.csv`, when kept) are copied in beside this campaign's own
//! `scene.toml`.

use super::expand::CampaignError;
use super::io_error;
use crate::io::paths::lexical;
use crate::scene::file::{ForcingSection, SceneFile};
use std::path::{Path, PathBuf};

/// The files of a finished run that are copied, `summary.json` last (a run is finished
/// once it exists).
const FILES: [&str; 3] = ["flux.csv", "profiles.csv", "summary.json"];

/// `path`'s scene with its file paths made canonical (the files they name, however spelled).
fn canonical_scene(path: &Path) -> Result<SceneFile, CampaignError> {
    let loaded = crate::scene::load(path).map_err(|e| io_error(path, e))?;
    let canonical = |p: &mut String| {
        let full = loaded.resolve(p);
        *p = std::fs::canonicalize(&full)
            .unwrap_or(full)
            .display()
            .to_string();
    };
    let mut file = loaded.file.clone();
    if let Some(f) = file.bed.as_mut().and_then(|b| b.file.as_mut()) {
        canonical(f);
    }
    if let Some(ForcingSection::TimeSeries(s)) = file.forcing.as_mut() {
        canonical(&mut s.path);
    }
    Ok(file)
}

/// Whether the run folder `dir` holds a finished run (its summary.json says completed).
fn finished(dir: &Path) -> bool {
    std::fs::read_to_string(dir.join("summary.json"))
        .ok()
        .and_then(|t| serde_json::from_str::<serde_json::Value>(&t).ok())
        .is_some_and(|s| s["status"] == "completed")
}

/// The first finished run, in name order, of the campaign folders `sources` whose scene is
/// that of `scene`.
pub fn find(sources: &[PathBuf], scene: &Path) -> Result<Option<PathBuf>, CampaignError> {
    if sources.is_empty() {
        return Ok(None);
    }
    let wanted = canonical_scene(scene)?;
    for folder in sources {
        let runs = folder.join("runs");
        let entries = match std::fs::read_dir(&runs) {
            Ok(entries) => entries,
            // A later campaign's folder of the same queue, not made yet (`--plan`).
            Err(e) if e.kind() == std::io::ErrorKind::NotFound => continue,
            Err(e) => return Err(io_error(&runs, e)),
        };
        let mut dirs: Vec<PathBuf> = entries.filter_map(|e| e.ok().map(|e| e.path())).collect();
        dirs.sort();
        for dir in dirs {
            if finished(&dir) && canonical_scene(&dir.join("scene.toml"))? == wanted {
                return Ok(Some(dir));
            }
        }
    }
    Ok(None)
}

/// Copies the finished run `src` into the run folder `dst`.
pub fn copy(src: &Path, dst: &Path) -> Result<(), CampaignError> {
    for name in FILES {
        let from = src.join(name);
        match std::fs::read(&from) {
            Ok(bytes) => crate::io::write_atomic(&dst.join(name), &bytes)
                .map_err(|e| io_error(&dst.join(name), e))?,
            Err(_) if name == "profiles.csv" => {}
            Err(e) => return Err(io_error(&from, e)),
        }
    }
    Ok(())
}

/// Every folder of `sources` must be a campaign folder (hold campaign.json), or one of
/// `queued`, the out folders of the queue it runs in (made before any run starts): a
/// misspelt one would never give a run.
pub fn check(
    campaign: &Path,
    sources: &[PathBuf],
    queued: &[PathBuf],
) -> Result<(), CampaignError> {
    let queued: Vec<PathBuf> = queued.iter().map(|q| lexical(q)).collect();
    let missing = |s: &&PathBuf| !s.join("campaign.json").exists() && !queued.contains(&lexical(s));
    match sources.iter().find(missing) {
        Some(s) => Err(io_error(
            campaign,
            format!(
                "reuse: {} is not a campaign folder (no campaign.json): run its campaign first, or in the same queue",
                s.display()
            ),
        )),
        None => Ok(()),
    }
}
