//! `surfdem figure DIR… [--check] [--report FILE]`: a figure folder's tables from its
//! committed run folders (`figure::tables`, spec/figures.md). Without `--check` it writes
//! them and, in a build with the feature `charts`, its plots (`chart::figure`), then pastes
//! every quoted table into the report; with it, it writes nothing and fails if a table or
//! a quoted copy differs from what the runs give.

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
        } else {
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
