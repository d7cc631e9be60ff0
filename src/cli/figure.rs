//! `surfdem figure DIR… [--check] [--report FILE]`: a figure folder's tables from its
//! committed run folders (`figure::tables`, spec/figures.md). Without `--check` it writes
//! them and, in a build with the feature `charts`, its plots (`chart::figure`), then pastes
//! every quoted table into the report; with it, it writes nothing and fails if a table, a
//! quoted copy or a plot differs from what the runs give.

use super::CliError;
use crate::figure::{self, report};
use serde_json::{json, Value};
use std::path::PathBuf;

#[derive(clap::Args)]
pub struct Args {
    /// Figure folders, each with a figure.toml.
    #[arg(required = true)]
    pub dirs: Vec<PathBuf>,
    /// Write nothing: fail if a committed table, or its copy in the report, is not what the
    /// runs give.
    #[arg(long)]
    pub check: bool,
    /// First make the run folder of every `[[snapshot_plot]]` that has none (one run with
    /// VTK frames, which are not committed; Fig. 2.1's is about 10 core-minutes).
    #[arg(long, conflicts_with = "check")]
    pub run_snapshots: bool,
    /// The report that quotes the tables (`<!-- begin PATH -->` … `<!-- end PATH -->`).
    #[arg(long, default_value = "VALIDATION.md")]
    pub report: PathBuf,
}

pub fn run(args: &Args) -> Result<Value, CliError> {
    let fail = |e: figure::FigureError| CliError(e.to_string());
    if !args.report.is_file() {
        return Err(CliError(format!(
            "{}: no such report file (--report)",
            args.report.display()
        )));
    }
    let mut written = Vec::new();
    let mut differ = Vec::new();
    for dir in &args.dirs {
        if args.check {
            for (path, text) in figure::tables(dir).map_err(fail)? {
                if std::fs::read_to_string(&path).ok().as_deref() != Some(text.as_str()) {
                    differ.push(path.display().to_string());
                }
            }
            #[cfg(feature = "charts")]
            differ.extend(stale_plots(dir)?);
        } else {
            if args.run_snapshots {
                figure::snapshot::run_missing(dir).map_err(fail)?;
            }
            written.extend(
                figure::write(dir)
                    .map_err(fail)?
                    .iter()
                    .map(|p| p.display().to_string()),
            );
            #[cfg(feature = "charts")]
            written.extend(
                crate::chart::figure::draw_all(dir, dir)?
                    .iter()
                    .map(|p| p.display().to_string()),
            );
        }
    }
    if args.check {
        differ.extend(
            report::stale_in_file(&args.report)
                .map_err(fail)?
                .into_iter()
                .map(|p| format!("{} (quoted in {})", p, args.report.display())),
        );
        if !differ.is_empty() {
            return Err(CliError(format!(
                "not what the runs give: {} (make them with `surfdem figure DIR`)",
                differ.join(", ")
            )));
        }
        return Ok(json!({ "checked": args.dirs, "report": args.report }));
    }
    report::paste_file(&args.report).map_err(fail)?;
    Ok(json!({ "written": written, "report": args.report }))
}

/// The plots of the figure in `dir` whose committed SVG or PNG is not what its runs give:
/// each is redrawn into a scratch folder (removed after) and compared byte for byte.
#[cfg(feature = "charts")]
fn stale_plots(dir: &std::path::Path) -> Result<Vec<String>, CliError> {
    let scratch = std::env::temp_dir().join(format!("surfdem-figure-check-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&scratch);
    let drawn = crate::chart::figure::draw_all(dir, &scratch);
    let mut stale = Vec::new();
    for file in drawn.as_deref().unwrap_or_default() {
        let relative = file.strip_prefix(&scratch).unwrap_or(file);
        let committed = dir.join(relative);
        if std::fs::read(&committed).ok() != std::fs::read(file).ok() {
            stale.push(committed.display().to_string());
        }
    }
    let _ = std::fs::remove_dir_all(&scratch);
    drawn?;
    Ok(stale)
}
