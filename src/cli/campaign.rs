//! `surfdem campaign`: run a sweep of scenes (spec/campaign.md).

use super::CliError;
use crate::campaign;
use serde_json::Value;
use std::path::PathBuf;

#[derive(clap::Args)]
pub struct Args {
    /// Campaign file (TOML): `base`, `seeds` and a `[sweep]` table.
    pub campaign: PathBuf,
    /// Output folder: runs/NAME/, manifest.csv, results.csv.
    #[arg(long)]
    pub out: PathBuf,
    /// Scenes run at once (default: the number of cores).
    #[arg(long)]
    pub jobs: Option<usize>,
    /// No progress lines.
    #[arg(long)]
    pub quiet: bool,
}

pub fn run(args: &Args) -> Result<Value, CliError> {
    let jobs = args
        .jobs
        .unwrap_or_else(|| std::thread::available_parallelism().map_or(1, |n| n.get()));
    if jobs == 0 {
        return Err(CliError(
            "--jobs 0 is out of range: allowed an integer >= 1".into(),
        ));
    }
    campaign::run_campaign(&args.campaign, &args.out, jobs, args.quiet)
        .map_err(|e| CliError(e.to_string()))
}
