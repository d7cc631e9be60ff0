//! `surfdem campaign`: run a sweep of scenes (spec/campaign.md).

use super::CliError;
use crate::campaign::{self, summarise};
use serde_json::Value;
use std::path::PathBuf;

#[derive(clap::Args)]
pub struct Args {
    /// Campaign file (TOML): `base`, `seeds` and a `[sweep]` table.
    pub campaign: Option<PathBuf>,
    /// Output folder: runs/NAME/, campaign.json, manifest.csv, results.csv.
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// Write a Slurm job array (`slurm`) into --out instead of running.
    #[arg(long, value_parser = ["slurm"])]
    pub emit: Option<String>,
    /// Run the campaigns of this list (lines `CAMPAIGN.toml OUT_DIR`, relative to it) in
    /// its order, --jobs runs at a time over all of them.
    #[arg(long, value_name = "LIST", conflicts_with_all = ["campaign", "out", "emit", "collect", "summarise"])]
    pub queue: Option<PathBuf>,
    /// Print when each pending run of the campaign (or --queue) would start and end,
    /// --jobs at a time at --rate (default: each folder's slowest finished run), and which
    /// --deadline would defer, without running or writing anything.
    #[arg(long, conflicts_with_all = ["emit", "collect", "summarise"])]
    pub plan: bool,
    /// Rebuild manifest.csv and results.csv of this campaign folder from its runs.
    #[arg(long, conflicts_with_all = ["campaign", "out", "emit", "summarise"])]
    pub collect: Option<PathBuf>,
    /// Mean and 95 % CI over seeds of results.csv column --y at each value of --x (several
    /// folders pool their runs).
    #[arg(long, num_args = 1.., conflicts_with_all = ["campaign", "out", "emit"], requires_all = ["x", "y"])]
    pub summarise: Vec<PathBuf>,
    /// --summarise one period of each run (0 = the first, transient or not) instead of
    /// the mean of its non-transient periods.
    #[arg(long, requires = "summarise")]
    pub period: Option<usize>,
    /// Swept key (a results.csv column) for --summarise.
    #[arg(long)]
    pub x: Option<String>,
    /// --summarise per value of this swept key too (e.g. the waveform of a slope sweep).
    #[arg(long, requires = "summarise")]
    pub group: Option<String>,
    /// --summarise also writes this CSV table (a figure's summary.csv), atomically.
    #[arg(long, requires = "summarise")]
    pub table: Option<PathBuf>,
    /// --summarise also fits: `zero-crossing` (per group, where the runs' line crosses
    /// y = 0; against tan x for an angle key), `eq-3.18` (k, K_a, a_crit of eq 3.18),
    /// `eq-4.2` (k of y = k α through the origin, α an angle key in radians) or `ribberink`
    /// (θc and m of Ribberink's form through the means against U_max, Fig. 3.3).
    #[arg(long, requires = "summarise")]
    pub fit: Option<String>,
    /// --fit only the points with LO <= x <= HI (x in its own units, degrees for an angle).
    #[arg(
        long,
        requires = "fit",
        value_name = "LO,HI",
        allow_hyphen_values = true
    )]
    pub fit_x_range: Option<String>,
    /// The --table's column names, comma-separated, replacing the default ones.
    #[arg(long, requires = "table", value_delimiter = ',')]
    pub columns: Option<Vec<String>>,
    /// results.csv column for --summarise.
    #[arg(long)]
    pub y: Option<String>,
    /// Scenes run at once (default: the number of cores).
    #[arg(long)]
    pub jobs: Option<usize>,
    /// Start a run only if it can end by this UTC time (RFC 3339, e.g.
    /// 2026-12-22T13:00:00Z), from its particle-steps at --rate; the others are left for a later campaign.
    #[arg(long, value_name = "TIME", conflicts_with_all = ["emit", "collect", "summarise"])]
    pub deadline: Option<String>,
    /// Particle-steps per second a run makes, for --deadline, until a run of this campaign
    /// has finished and the slowest of those gives it (default: the slowest run of the
    /// folder that has finished).
    #[arg(long, value_name = "PARTICLE_STEPS_PER_S", conflicts_with_all = ["emit", "collect", "summarise"])]
    pub rate: Option<f64>,
    /// No progress lines.
    #[arg(long)]
    pub quiet: bool,
}

pub fn run(args: &Args) -> Result<Value, CliError> {
    let jobs = args
        .jobs
        .unwrap_or_else(|| std::thread::available_parallelism().map_or(1, |n| n.get()));
    if jobs == 0 {
        return Err(CliError::flag_out_of_range("jobs", 0, "an integer >= 1"));
    }
    let err = |e: campaign::expand::CampaignError| CliError(e.to_string());
    if let Some(dir) = &args.collect {
        return campaign::collect(dir).map_err(err);
    }
    if let (false, Some(x), Some(y)) = (args.summarise.is_empty(), &args.x, &args.y) {
        let dirs: Vec<&std::path::Path> = args.summarise.iter().map(|d| d.as_path()).collect();
        let q = summarise::Query {
            dirs: &dirs,
            x,
            y,
            group: args.group.as_deref(),
            period: args.period,
        };
        let points = summarise::grouped(&q).map_err(err)?;
        if let Some(table) = &args.table {
            summarise::write_table(table, &q, &points, args.columns.as_deref()).map_err(err)?;
        }
        let mut out = summarise::to_json(&q, &points);
        if let Some(name) = &args.fit {
            let kind: summarise::FitKind =
                name.parse().map_err(|m| CliError(format!("--fit: {m}")))?;
            let range = args.fit_x_range.as_deref().map(x_range).transpose()?;
            let ranged;
            let fitted = match range {
                Some(r) => {
                    ranged = summarise::within(&points, x, r)
                        .map_err(|m| CliError(format!("--fit-x-range: {m}")))?;
                    &ranged
                }
                None => &points,
            };
            out["fit"] = summarise::fit(kind, &q, fitted).map_err(err)?;
            if let Some(r) = range {
                out["fit"]["x_range"] = serde_json::json!(r);
            }
        }
        return Ok(out);
    }
    if let Some(r) = args.rate.filter(|r| !(r.is_finite() && *r > 0.0)) {
        return Err(CliError::flag_out_of_range(
            "rate",
            r,
            "a finite number > 0",
        ));
    }
    if args.rate.is_some() && args.deadline.is_none() && !args.plan {
        return Err(CliError(
            "--rate is the speed of --deadline or --plan: give one of them".into(),
        ));
    }
    let deadline = args
        .deadline
        .as_deref()
        .map(|t| deadline(t, args.rate))
        .transpose()?;
    if args.plan {
        let campaigns = match (&args.queue, &args.campaign, &args.out) {
            (Some(list), _, _) => campaign::queue::read_list(list).map_err(err)?,
            (None, Some(file), Some(out)) => vec![(file.clone(), out.clone())],
            _ => {
                return Err(CliError(
                    "--plan: give CAMPAIGN.toml --out DIR, or --queue LIST".into(),
                ))
            }
        };
        let at = deadline.map(|d| d.at);
        return campaign::plan::plan(&campaigns, jobs, at, args.rate).map_err(err);
    }
    if let Some(list) = &args.queue {
        return campaign::queue::run_queue(list, jobs, args.quiet, deadline).map_err(err);
    }
    let (Some(file), Some(out)) = (&args.campaign, &args.out) else {
        return Err(CliError(
            "give CAMPAIGN.toml --out DIR, --queue LIST, --collect DIR, or --summarise DIR --x KEY --y COLUMN"
                .into(),
        ));
    };
    match args.emit.as_deref() {
        Some(_) => campaign::emit_slurm(file, out).map_err(err),
        None => campaign::run_campaign(file, out, jobs, args.quiet, deadline).map_err(err),
    }
}

/// `--deadline TIME [--rate R]`: an RFC 3339 UTC time (the rate is checked by the caller).
fn deadline(text: &str, rate: Option<f64>) -> Result<campaign::Deadline, CliError> {
    let at = humantime::parse_rfc3339_weak(text).map_err(|e| {
        CliError(format!(
            "--deadline {text:?}: {e}; give a UTC time such as 2026-12-22T13:00:00Z"
        ))
    })?;
    Ok(campaign::Deadline { at, rate })
}

/// `--fit-x-range LO,HI`: two finite numbers, LO <= HI.
fn x_range(text: &str) -> Result<(f64, f64), CliError> {
    let bad = || {
        CliError(format!(
            "--fit-x-range {text:?}: give LO,HI, two numbers with LO <= HI"
        ))
    };
    let (lo, hi) = text.split_once(',').ok_or_else(bad)?;
    let (lo, hi): (f64, f64) = (
        lo.trim().parse().map_err(|_| bad())?,
        hi.trim().parse().map_err(|_| bad())?,
    );
    if lo.is_finite() && hi.is_finite() && lo <= hi {
        Ok((lo, hi))
    } else {
        Err(bad())
    }
}
