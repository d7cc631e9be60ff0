//! Figures from committed run folders: a figure folder's `figure.toml` names its campaign
//! folders and how its tables are made, and [`tables`] makes them, so that the numbers
//! VALIDATION.md quotes come from tested code (spec/figures.md). `surfdem figure DIR`
//! writes them; [`report`] pastes them into VALIDATION.md and checks the pasted copies.

pub mod comparison;
pub mod format;
pub mod report;
pub mod spec;
pub mod sweep;

use std::path::{Path, PathBuf};

/// What can go wrong making a figure, with the file it concerns.
#[derive(Debug, thiserror::Error)]
pub enum FigureError {
    /// figure.toml itself: unreadable, a bad key or value.
    #[error("{file}: {message}")]
    Spec { file: String, message: String },
    /// A campaign folder's results.csv or manifest.csv.
    #[error("{file}: {message}")]
    Runs { file: String, message: String },
    /// A table could not be written.
    #[error("{file}: {message}")]
    Write { file: String, message: String },
}

/// The file a figure folder is described by.
pub const FIGURE_FILE: &str = "figure.toml";

/// `dir/figure.toml`, parsed.
pub fn load(dir: &Path) -> Result<spec::FigureFile, FigureError> {
    let path = dir.join(FIGURE_FILE);
    let err = |m: String| FigureError::Spec {
        file: path.display().to_string(),
        message: m,
    };
    let text = std::fs::read_to_string(&path).map_err(|e| err(e.to_string()))?;
    toml::from_str(&text).map_err(|e| err(e.message().to_string()))
}

/// Every table of the figure in `dir`: its path and its Markdown.
pub fn tables(dir: &Path) -> Result<Vec<(PathBuf, String)>, FigureError> {
    let figure = load(dir)?;
    let comparisons = figure
        .comparison
        .iter()
        .map(|c| Ok((dir.join(&c.file), comparison::render(dir, c)?)));
    let sweeps = figure
        .sweep
        .iter()
        .map(|t| Ok((dir.join(&t.file), sweep::render(dir, t)?)));
    comparisons.chain(sweeps).collect()
}

/// Writes every table of the figure in `dir`, and returns their paths.
pub fn write(dir: &Path) -> Result<Vec<PathBuf>, FigureError> {
    let made = tables(dir)?;
    for (path, text) in &made {
        crate::io::write_atomic(path, text).map_err(|e| FigureError::Write {
            file: path.display().to_string(),
            message: e.to_string(),
        })?;
    }
    Ok(made.into_iter().map(|(p, _)| p).collect())
}
