//! `surfdem plot DIR` (spec/plots.md): the figures of `crate::chart` for a run or repose
//! folder, and for a `surfdem campaign` folder with `--x KEY --y COLUMN [--group KEY2]`
//! (COLUMN-vs-KEY[-by-KEY2][-period-N].svg: every run and the mean over seeds with its 95 %
//! interval, with an optional reference law or stated value) or `--series KEY` (one wave
//! period of u∞ and q_x per value of KEY, seed Fig. 4.6).

mod campaign;
mod reference;
mod series;

use super::CliError;
use crate::chart::{flux, profiles, repose, snapshot, ChartError};
use serde_json::{json, Value};
use std::path::PathBuf;

#[derive(clap::Args)]
pub struct Args {
    /// A folder written by `surfdem run`, `surfdem repose` or `surfdem campaign`.
    pub dir: PathBuf,
    /// Campaign folder: the swept key to plot against (with --y).
    #[arg(long, requires = "y")]
    pub x: Option<String>,
    /// Campaign folder: the results.csv column to plot (with --x).
    #[arg(long, requires = "x")]
    pub y: Option<String>,
    /// Campaign folder: one series (colour, legend entry) per value of this swept key.
    #[arg(long)]
    pub group: Option<String>,
    /// Campaign folder: u∞ and q_x against time over one wave period, one line per value
    /// of this swept key (seed Fig. 4.6), instead of --x/--y.
    #[arg(long, conflicts_with_all = ["x", "y", "group"])]
    pub series: Option<String>,
    /// With --series: only the runs whose swept KEY has VALUE (KEY=VALUE, repeatable).
    #[arg(long, num_args = 1.., requires = "series")]
    pub select: Vec<String>,
    /// With --series: the runs of this seed (default: the campaign's first).
    #[arg(long, requires = "series")]
    pub seed: Option<u64>,
    /// Campaign folder: more campaign folders whose runs are pooled with DIR's (repeats
    /// of one setting run as separate campaigns), as `campaign --summarise DIR…` does.
    /// Repose folders: their runs drawn in DIR's Fig. 5.4 (DIR/repose.svg) after DIR's own.
    #[arg(long, num_args = 1..)]
    pub pool: Vec<PathBuf>,
    /// Campaign folder: each run's period N alone (0 = the first, transient or not, e.g.
    /// King's pulse from rest) instead of the mean of its non-transient periods; with
    /// --series, the period drawn (default 1).
    #[arg(long)]
    pub period: Option<usize>,
    /// Campaign folder: divide every run, mean and interval by this value (e.g. the φ = 0
    /// flat-bed flux, as seed Fig. 2.3 does); references are drawn as given, in the
    /// divided units.
    #[arg(long, allow_negative_numbers = true)]
    pub normalise_by: Option<f64>,
    /// Campaign folder: a law of `surfdem formula` drawn over the x range, written as its
    /// command line with {x} for the plotted x, e.g. "ribberink --theta {x}" (with
    /// --reference-field; the legend names the law's source); up to three, each given
    /// with its own --reference-field, drawn solid, dashed and dotted in that order.
    #[arg(long)]
    pub reference: Vec<String>,
    /// The output of the --reference formula to draw, e.g. mass_flux (once per
    /// --reference, in the same order).
    #[arg(long)]
    pub reference_field: Vec<String>,
    /// Campaign folder: reference points from a CSV file with columns x,y (with
    /// --reference-label).
    #[arg(long)]
    pub reference_csv: Option<PathBuf>,
    /// Campaign folder: a stated value of the plotted column, drawn as a horizontal line.
    #[arg(long, allow_negative_numbers = true)]
    pub reference_hline: Option<f64>,
    /// Campaign folder: a stated value of the swept key, drawn as a vertical line.
    #[arg(long, allow_negative_numbers = true)]
    pub reference_vline: Option<f64>,
    /// The legend entry of the reference: its source, e.g. "seed Fig. 2.3" (once per
    /// --reference, in the same order, or not at all for them).
    #[arg(long)]
    pub reference_label: Vec<String>,
    /// Campaign folder: the figure's title (default: "COLUMN against KEY").
    #[arg(long)]
    pub title: Option<String>,
    /// Campaign folder: the x axis label (default: from the key's name and unit suffix).
    #[arg(long)]
    pub x_label: Option<String>,
    /// Campaign folder: the y axis label (default: from the column's name and unit suffix).
    #[arg(long)]
    pub y_label: Option<String>,
    /// Campaign folder: the y axis reaches y = 0 (so that a spread is seen beside the
    /// values' size, e.g. seed Fig. 3.4's "insensitive").
    #[arg(long)]
    pub y_from_zero: bool,
    /// Run folder: draw snapshot.svg from the VTK frames (`surfdem run --vtk`); drawn
    /// without asking when the folder has grains.pvd.
    #[arg(long)]
    pub snapshot: bool,
    /// Run folder: the snapshot's frame is the one nearest this time (s); default the last.
    #[arg(long)]
    pub time: Option<f64>,
    /// Run folder: the top of the profile plots (mm); default just above the moving layer.
    #[arg(long)]
    pub z_max_mm: Option<f64>,
}

/// The campaign-figure options: (flag, given, also used by --series).
fn campaign_flags(args: &Args) -> [(&'static str, bool, bool); 14] {
    [
        ("--group", args.group.is_some(), false),
        ("--pool", !args.pool.is_empty(), false),
        ("--period", args.period.is_some(), true),
        ("--normalise-by", args.normalise_by.is_some(), false),
        ("--reference", !args.reference.is_empty(), false),
        ("--reference-field", !args.reference_field.is_empty(), false),
        ("--reference-csv", args.reference_csv.is_some(), false),
        ("--reference-hline", args.reference_hline.is_some(), false),
        ("--reference-vline", args.reference_vline.is_some(), false),
        ("--reference-label", !args.reference_label.is_empty(), false),
        ("--title", args.title.is_some(), true),
        ("--x-label", args.x_label.is_some(), false),
        ("--y-label", args.y_label.is_some(), false),
        ("--y-from-zero", args.y_from_zero, false),
    ]
}

/// The repose.csv of each --pool folder when they are repose folders (`surfdem repose`
/// output), none otherwise; Err names a pool folder that lacks one when another has one.
fn repose_pool(args: &Args) -> Result<Vec<PathBuf>, CliError> {
    let csvs: Vec<PathBuf> = args.pool.iter().map(|d| d.join("repose.csv")).collect();
    match csvs.iter().find(|p| !p.exists()) {
        Some(missing) if csvs.iter().any(|p| p.exists()) => Err(CliError(format!(
            "--pool: {} is missing: pool repose folders with repose folders",
            missing.display()
        ))),
        Some(_) => Ok(Vec::new()),
        None => Ok(csvs),
    }
}

/// Options of an --x/--y figure that a --series figure has no use for.
fn not_for_series(args: &Args) -> Option<&'static str> {
    campaign_flags(args)
        .into_iter()
        .find_map(|(name, set, series)| (set && !series).then_some(name))
}

pub fn run(args: &Args) -> Result<Value, CliError> {
    let mut written: Vec<PathBuf> = Vec::new();
    let listed = |w: Vec<PathBuf>| json!({ "written": w.iter().map(|p| p.display().to_string()).collect::<Vec<_>>() });
    let run_only = args.snapshot || args.time.is_some() || args.z_max_mm.is_some();
    if let Some(key) = &args.series {
        if run_only {
            return Err(CliError(
                "--snapshot, --time and --z-max-mm are for a run folder, not with --series".into(),
            ));
        }
        if let Some(flag) = not_for_series(args) {
            return Err(CliError(format!(
                "{flag} is for --x/--y figures, not with --series"
            )));
        }
        return Ok(listed(series::figure(args, key)?));
    }
    if let (Some(x), Some(y)) = (&args.x, &args.y) {
        if run_only {
            return Err(CliError(
                "--snapshot, --time and --z-max-mm are for a run folder, not with --x/--y".into(),
            ));
        }
        reference::check(args)?;
        return Ok(listed(campaign::figure(args, x, y)?));
    }
    // Repose folders pool into one Fig. 5.4 (DIR's own runs first, if it has any).
    let pooled = repose_pool(args)?;
    let flag = campaign_flags(args).into_iter().find_map(|(name, set, _)| {
        (set && (name != "--pool" || pooled.is_empty())).then_some(name)
    });
    if let Some(flag) = flag {
        return Err(CliError(format!(
            "{flag} is for a campaign folder: give --x KEY --y COLUMN (or --series KEY) too"
        )));
    }
    let name = crate::chart::data::folder_name(&args.dir);
    let own = args.dir.join("repose.csv");
    let repose_csvs: Vec<PathBuf> = own
        .exists()
        .then_some(own)
        .into_iter()
        .chain(pooled)
        .collect();
    if !repose_csvs.is_empty() {
        std::fs::create_dir_all(&args.dir)
            .map_err(|e| CliError(format!("{}: cannot create: {e}", args.dir.display())))?;
        written.extend(repose::figure(&repose_csvs, &args.dir.join("repose.svg"))?);
    }
    if args.dir.join("flux.csv").exists() || written.is_empty() {
        written.extend(flux::figure(&args.dir, &name)?);
    }
    if args.dir.join("profiles.csv").exists() {
        written.extend(profiles::figure(
            &args.dir,
            &name,
            args.z_max_mm,
            &args.dir,
        )?);
    }
    if args.snapshot || args.time.is_some() || args.dir.join("grains.pvd").exists() {
        written.extend(snapshot::figure(&args.dir, &name, args.time, &args.dir)?);
    }
    Ok(listed(written))
}

impl From<ChartError> for CliError {
    fn from(e: ChartError) -> Self {
        CliError(e.0)
    }
}
