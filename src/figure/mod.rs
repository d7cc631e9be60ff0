//! Figures from committed run folders: a figure folder's `figure.toml` names its campaign
//! folders and how its tables are made, and [`tables`] makes them, so that the numbers
//! VALIDATION.md quotes come from tested code (spec/figures.md). `surfdem figure DIR`
//! writes them; [`report`] pastes them into VALIDATION.md and checks the pasted copies.

pub mod claims;
pub mod comparison;
pub mod crossings;
mod csv_file;
pub mod fits;
pub mod grid;
pub mod points;
pub mod provenance;
pub mod references;
pub mod report;
pub mod snapshot;
pub mod spec;
pub mod steady;
pub mod sweep;

use crate::campaign::summarise::{grouped, Point, Query};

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

/// Every table of the figure in `dir`: its path and its Markdown, each file ending in the
/// stamp of the runs its tables read ([`provenance::stamp`]).
pub fn tables(dir: &Path) -> Result<Vec<(PathBuf, String)>, FigureError> {
    let figure = load(dir)?;
    let comparisons = figure.comparison.iter().map(|c| {
        let folders = c.rows.iter().flat_map(|r| r.runs.0.clone()).collect();
        Ok((dir.join(&c.file), comparison::render(dir, c)?, folders))
    });
    let sweeps = figure
        .sweep
        .iter()
        .map(|t| Ok((dir.join(&t.file), sweep::render(dir, t)?, t.runs.clone())));
    let others = figure.table.iter().map(|t| {
        let text = match t {
            spec::TableSpec::Grid(g) => grid::render(dir, g)?,
            spec::TableSpec::SlopeCrossings(c) => crossings::render(dir, c)?,
            spec::TableSpec::Points(p) => points::render(dir, p)?,
            spec::TableSpec::Fit(f) => fits::render(dir, f)?,
            spec::TableSpec::References(r) => references::render(dir, r)?,
            spec::TableSpec::Claims(c) => claims::render(dir, c)?,
            spec::TableSpec::Steady(t) => steady::render(dir, t)?,
        };
        Ok((dir.join(t.file()), text, t.folders()))
    });
    let made: Vec<(PathBuf, String, Vec<String>)> = comparisons
        .chain(sweeps)
        .chain(others)
        .collect::<Result<_, FigureError>>()?;
    joined(made)
        .into_iter()
        .map(|(path, text, folders)| {
            let stamp = provenance::stamp(dir, &folders)?;
            Ok(if stamp.is_empty() {
                (path, text)
            } else {
                (path, format!("{text}\n{stamp}\n"))
            })
        })
        .collect()
}

/// The tables with those that name one file joined into it by a blank line, in order, with
/// the folders they read; an empty table (a fit with too few runs yet) is left out of its
/// file.
fn joined(made: Vec<(PathBuf, String, Vec<String>)>) -> Vec<(PathBuf, String, Vec<String>)> {
    let mut out: Vec<(PathBuf, String, Vec<String>)> = Vec::new();
    for (path, text, folders) in made {
        match out.iter_mut().find(|(p, _, _)| *p == path) {
            Some((_, _, f)) if text.is_empty() => f.extend(folders),
            Some((_, t, f)) if t.is_empty() => {
                *t = text;
                f.extend(folders);
            }
            Some((_, t, f)) => {
                t.push('\n');
                t.push_str(&text);
                f.extend(folders);
            }
            None => out.push((path, text, folders)),
        }
    }
    out
}

/// The points of `y` against `x` (per `group`) from the pooled campaign folders `runs`
/// under `dir` (`campaign::summarise::grouped`), a folder's error naming its file.
pub fn summarise(
    dir: &Path,
    runs: &[String],
    x: &str,
    y: &str,
    group: Option<&str>,
    period: Option<usize>,
) -> Result<Vec<(String, Vec<Point>)>, FigureError> {
    with_query(
        dir,
        runs,
        Query {
            dirs: &[],
            x,
            y,
            group,
            period,
        },
        grouped,
    )
}

/// `f` of the query `q` over the pooled campaign folders `runs` under `dir` (`q.dirs` is
/// replaced by them), its error naming the folder's file. A folder with no results.csv yet
/// (a campaign not started, or not in this clone) is left out, as a table leaves out what
/// has no runs.
pub fn with_query<T>(
    dir: &Path,
    runs: &[String],
    q: Query,
    f: impl FnOnce(&Query) -> Result<T, crate::campaign::expand::CampaignError>,
) -> Result<T, FigureError> {
    let folders: Vec<PathBuf> = runs
        .iter()
        .map(|r| dir.join(r))
        .filter(|d| d.join("results.csv").is_file())
        .collect();
    let dirs: Vec<&Path> = folders.iter().map(|p| p.as_path()).collect();
    f(&Query { dirs: &dirs, ..q }).map_err(|e| FigureError::Runs {
        file: e.file,
        message: e.message,
    })
}

/// An error in `dir`'s figure.toml.
pub fn spec_error(dir: &Path, message: String) -> FigureError {
    FigureError::Spec {
        file: dir.join(FIGURE_FILE).display().to_string(),
        message,
    }
}

/// Writes every table of the figure in `dir`, and returns their paths.
pub fn write(dir: &Path) -> Result<Vec<PathBuf>, FigureError> {
    let made = tables(dir)?;
    for (path, text) in &made {
        let err = |e: std::io::Error| FigureError::Write {
            file: path.display().to_string(),
            message: e.to_string(),
        };
        // A table in a folder of its own (e.g. kappa-1/table.md) may be its first.
        if let Some(parent) = path.parent() {
            std::fs::create_dir_all(parent).map_err(err)?;
        }
        crate::io::write_atomic(path, text).map_err(err)?;
    }
    Ok(made.into_iter().map(|(p, _)| p).collect())
}

/// Points for the unit tests.
#[cfg(test)]
pub(crate) mod testing {
    use crate::campaign::summarise::Point;
    use crate::observe::stats::mean_ci;

    /// A point at `x` of named runs `(name, value)`, with their mean and 95 % half-width.
    pub fn point(x: &str, runs: &[(&str, f64)]) -> Point {
        let values: Vec<f64> = runs.iter().map(|r| r.1).collect();
        let (mean, ci95) = mean_ci(&values);
        Point {
            x: x.into(),
            runs: runs.iter().map(|r| r.0.to_string()).collect(),
            values,
            mean,
            ci95,
        }
    }

    /// A point at `x` of unnamed runs.
    pub fn unnamed(x: &str, values: &[f64]) -> Point {
        let runs: Vec<(&str, f64)> = values.iter().map(|&v| ("", v)).collect();
        point(x, &runs)
    }
}
