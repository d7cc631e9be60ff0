//! Command-line interface. `main` parses arguments with clap and dispatches to one
//! module per sub-command; a result is printed as JSON (Markdown for `repose-table`),
//! every failure becomes a one-line message and a non-zero exit code, never a panic.

mod bench;
mod campaign;
mod composite;
mod figure;
mod formula;
#[cfg(feature = "charts")]
mod plot;
mod repose;
mod repose_table;
mod scene_commands;

use clap::{Parser, Subcommand};
use serde_json::Value;
use std::process::ExitCode;

#[derive(Parser)]
#[command(
    name = "surfdem",
    version,
    about = "Discrete particle model of sheet-flow bedload transport"
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

// One value a process, parsed once: the variants' sizes do not matter (and `Plot`, the
// largest, is there only with the feature `charts`).
#[allow(clippy::large_enum_variant)]
#[derive(Subcommand)]
enum Command {
    /// Mass properties of a composite particle of two overlapping spheres (seed ch. 5), as JSON.
    Composite(composite::Args),
    /// Evaluate one closed-form law of the seed or of the reference literature, as JSON.
    Formula(formula::Args),
    /// Run a scene: flux.csv, profiles.csv, summary.json (and trace/VTK) in --out DIR.
    Run(scene_commands::RunArgs),
    /// Validate a scene; print the resolved scene and the time-step check.
    Check(scene_commands::CheckArgs),
    /// Settle a generated bed and save it as a bed file.
    Settle(scene_commands::SettleArgs),
    /// Draw a folder's figures as SVG and PNG: a run's flux, profiles and snapshot, a repose
    /// folder's angles, a campaign's summaries (--x, --y).
    #[cfg(feature = "charts")]
    Plot(plot::Args),
    /// Angle of repose of a bed tilted by rotating gravity (seed §5.5); writes CSV + JSON to --out.
    Repose(repose::Args),
    /// The angle-of-repose tables of VALIDATION.md from repose folders, as Markdown.
    ReposeTable(repose_table::Args),
    /// Particle-steps per second and heap bytes per grain of a benchmark bed or a scene, as JSON.
    Bench(bench::Args),
    /// Run a sweep of scenes N at a time, resumably: runs/, manifest.csv, results.csv in --out.
    Campaign(campaign::Args),
    /// A figure folder's tables from its committed runs (figure.toml), pasted into VALIDATION.md.
    Figure(figure::Args),
}

/// A user-facing failure: printed as `surfdem: <message>` and exit code 2.
#[derive(Debug, thiserror::Error)]
#[error("{0}")]
pub struct CliError(pub String);

impl CliError {
    /// A command-line flag out of range: `--flag value is out of range: allowed …`.
    pub fn flag_out_of_range(flag: &str, value: impl std::fmt::Display, allowed: &str) -> CliError {
        CliError(format!(
            "--{flag} {value} is out of range: allowed {allowed}"
        ))
    }
}

/// What a sub-command prints when it succeeds.
enum Output {
    /// Pretty-printed, then a line break.
    Json(Value),
    /// Printed as it is.
    Text(String),
}

/// Entry point used by `src/main.rs`.
pub fn main() -> ExitCode {
    let cli = Cli::parse();
    let result = match cli.command {
        Command::Composite(args) => composite::run(&args).map(Output::Json),
        Command::Formula(args) => formula::run(&args).map(Output::Json),
        Command::Run(args) => scene_commands::run(&args).map(Output::Json),
        Command::Check(args) => scene_commands::check(&args).map(Output::Json),
        Command::Settle(args) => scene_commands::settle(&args).map(Output::Json),
        #[cfg(feature = "charts")]
        Command::Plot(args) => plot::run(&args).map(Output::Json),
        Command::Repose(args) => repose::run(&args).map(Output::Json),
        Command::ReposeTable(args) => repose_table::run(&args).map(Output::Text),
        Command::Bench(args) => bench::run(&args).map(Output::Json),
        Command::Campaign(args) => campaign::run(&args).map(Output::Json),
        Command::Figure(args) => figure::run(&args).map(Output::Json),
    };
    match result {
        Ok(output) => {
            let text = match output {
                Output::Json(json) => {
                    serde_json::to_string_pretty(&json).expect("JSON values always serialise")
                        + "\n"
                }
                Output::Text(text) => text,
            };
            // A closed pipe (`surfdem check s.toml | head`) is the reader's choice, not
            // an error of ours: the work is done, so exit quietly.
            use std::io::Write;
            match std::io::stdout().write_all(text.as_bytes()) {
                Err(e) if e.kind() != std::io::ErrorKind::BrokenPipe => {
                    eprintln!("surfdem: cannot write the result: {e}");
                    ExitCode::from(2)
                }
                _ => ExitCode::SUCCESS,
            }
        }
        Err(e) => {
            eprintln!("surfdem: {e}");
            ExitCode::from(2)
        }
    }
}
