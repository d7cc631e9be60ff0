//! The run behind a snapshot plot ([`SnapshotPlotSpec`]): the one run of its campaign file,
//! with VTK frames, into the plot's run folder. Frames are never committed, so a clone
//! makes the run again where it wants the picture (`surfdem figure DIR --run-snapshots`);
//! the run's bytes are the campaign's, as any run of that scene and seed.

use super::spec::SnapshotPlotSpec;
use super::{spec_error, FigureError};
use crate::campaign::expand::expand;
use crate::run::{self, RunOptions};
use std::path::{Path, PathBuf};

/// Makes the run folder of every snapshot plot of the figure in `dir` that has no finished
/// run yet (resuming from its checkpoint where it has one); returns the folders made.
pub fn run_missing(dir: &Path) -> Result<Vec<PathBuf>, FigureError> {
    let figure = super::load(dir)?;
    let mut made = Vec::new();
    for plot in &figure.snapshot_plot {
        let folder = dir.join(&plot.run);
        if !folder.join("summary.json").is_file() {
            make(dir, plot, &folder)?;
            made.push(folder);
        }
    }
    Ok(made)
}

/// The campaign's one run, with VTK frames, into `folder`.
fn make(dir: &Path, plot: &SnapshotPlotSpec, folder: &Path) -> Result<(), FigureError> {
    let fail = |file: &Path, m: String| FigureError::Runs {
        file: file.display().to_string(),
        message: m,
    };
    let options = RunOptions {
        quiet: true,
        vtk: true,
        ..RunOptions::default()
    };
    if folder.join(run::checkpoint::FILE).is_file() {
        run::resume(folder, options).map_err(|e| fail(folder, e.to_string()))?;
        return Ok(());
    }
    let campaign =
        expand(&dir.join(&plot.campaign)).map_err(|e| fail(Path::new(&e.file), e.message))?;
    let [one] = campaign.runs.as_slice() else {
        return Err(spec_error(
            dir,
            format!(
                "snapshot_plot {:?}: the campaign has {} runs; a snapshot needs one",
                plot.campaign,
                campaign.runs.len()
            ),
        ));
    };
    std::fs::create_dir_all(folder).map_err(|e| fail(folder, e.to_string()))?;
    let path = folder.join("scene.toml");
    let text = one.scene_in(folder).map_err(|e| fail(&path, e.message))?;
    crate::io::write_atomic(&path, text.as_bytes()).map_err(|e| fail(&path, e.to_string()))?;
    let loaded = crate::scene::load::parse(&path, text).map_err(|e| fail(&path, e.to_string()))?;
    let scene = crate::scene::Scene::new(loaded).map_err(|e| fail(&path, e.to_string()))?;
    run::run(&scene, folder, options).map_err(|e| fail(folder, e.to_string()))?;
    Ok(())
}
