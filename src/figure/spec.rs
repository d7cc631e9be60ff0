//! `figure.toml`, as parsed: what a figure folder's tables are made of (spec/figures.md).
//! Every key is checked (`deny_unknown_fields`), and paths are relative to the file.

use serde::Deserialize;

/// A figure folder's `figure.toml`.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FigureFile {
    /// The comparison tables ([`super::comparison`]).
    #[serde(default)]
    pub comparison: Vec<ComparisonSpec>,
    /// The sweep tables ([`super::sweep`]).
    #[serde(default)]
    pub sweep: Vec<SweepSpec>,
    /// The other tables, by `kind` ([`TableSpec`]).
    #[serde(default)]
    pub table: Vec<TableSpec>,
    /// The plots (`chart::figure`, drawn only in a build with the feature `charts`).
    #[serde(default)]
    pub plot: Vec<PlotSpec>,
    /// The time-series plots (`chart::series`, the same feature).
    #[serde(default)]
    pub series_plot: Vec<SeriesPlotSpec>,
    /// The snapshots of one run with VTK frames ([`super::snapshot`], `chart::snapshot`).
    #[serde(default)]
    pub snapshot_plot: Vec<SnapshotPlotSpec>,
}

/// A snapshot (seed Fig. 2.1): the grains of the one run of `campaign` at the frame nearest
/// `time_s`, with the slab velocities, and that run's profiles, drawn from its run folder
/// `run` (relative to figure.toml). The run folder holds VTK frames, so it is not
/// committed: `surfdem figure DIR --run-snapshots` makes it where it is missing.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SnapshotPlotSpec {
    pub campaign: String,
    pub run: String,
    pub time_s: f64,
}

/// A time-series plot (seed Fig. 4.6): one wave period of u∞ and q_x, a line per value of
/// the swept `key`, for the runs of one campaign folder that match every `select`.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SeriesPlotSpec {
    /// NAME: the plot is NAME.svg and NAME.png beside figure.toml.
    pub file: String,
    /// The campaign folder, relative to figure.toml.
    pub runs: String,
    pub key: String,
    /// KEY=VALUE, each KEY another swept key.
    #[serde(default)]
    pub select: Vec<String>,
    /// The seed drawn (default: the campaign's first).
    pub seed: Option<u64>,
    /// The period drawn (default 1, the first after the transient one).
    #[serde(default = "second_period")]
    pub period: usize,
    pub title: String,
}

fn second_period() -> usize {
    1
}

/// A plot: every run's `y` against `from.x` and the means over seeds with their 95 %
/// intervals, a colour per group value, and `lines` beside them.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PlotSpec {
    /// NAME: the plot is NAME.svg and NAME.png beside figure.toml.
    pub file: String,
    pub from: Source,
    pub y: String,
    pub title: String,
    pub x_label: String,
    pub y_label: String,
    /// The y range also holds 0 (a rate's size beside its spread).
    #[serde(default)]
    pub y_from_zero: bool,
    /// Every run, mean and half-width divided by the mean at this point (seed Fig. 2.3
    /// divides by the φ = 0 flat-bed flux); lines are drawn as given.
    pub normalise_at: Option<PlotPoint>,
    #[serde(default)]
    pub lines: Vec<PlotLine>,
    /// In place of `from.runs` and `from.group`: one legend entry per series, each from its
    /// own folders, e.g. spheres beside composites (issue 36). `from` then gives x and the
    /// period only (`runs = []`, no `group`).
    #[serde(default)]
    pub series: Vec<PlotSeries>,
}

/// One series of a plot: its legend entry, its folders (pooled) and, for a folder that
/// sweeps several cases, the one it keeps.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PlotSeries {
    pub label: String,
    pub runs: List,
    pub select: Option<Select>,
}

/// A point of a plot: a group value (as results.csv spells it; none without groups) and x.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PlotPoint {
    pub group: Option<String>,
    pub x: f64,
}

/// A line beside a plot's points, in black, with its source as legend entry; tagged by
/// `line`.
#[derive(Debug, Clone, Deserialize)]
#[serde(tag = "line", rename_all = "snake_case", deny_unknown_fields)]
pub enum PlotLine {
    /// Horizontal, at the mean over seeds at x (of the first group): a case the others are
    /// read against (N_z = 0.4, e = 0.6). None before that point has a finished run.
    MeanAt { x: f64, label: String },
    /// Horizontal, at a stated y.
    Horizontal { y: f64, label: String },
    /// Vertical, at a stated x (the seed's equilibrium slope).
    Vertical { x: f64, label: String },
    /// The closed-form stand-in at each listed x, as open triangles (Fig. 4.2's Ribberink
    /// with θc moved by eq 4.13).
    StandIn {
        reference: Reference,
        x: Vec<f64>,
        label: String,
    },
    /// A law of the catalogue (`surfdem formula --list`): its output `field` across the
    /// plotted x range, the parameter `x` taking each x and the others `given` (numbers, or
    /// words for a choice); solid, dashed, dotted in the order of the plot's laws.
    Law {
        formula: String,
        x: String,
        #[serde(default)]
        given: std::collections::BTreeMap<String, Given>,
        field: String,
        label: String,
    },
}

/// A law's parameter value: a number, or a word (a choice such as `law = "wilson"`).
#[derive(Debug, Clone, Deserialize)]
#[serde(untagged)]
pub enum Given {
    Number(f64),
    Word(String),
}

/// A table of one of the kinds below, tagged by `kind`. Tables that name one file are
/// joined by a blank line, in the order they are listed.
#[derive(Debug, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case", deny_unknown_fields)]
pub enum TableSpec {
    /// A row per group value, a column per x value: mean ± 95 % half-width (n) of `y`
    /// ([`super::grid`]).
    Grid(GridSpec),
    /// A row per group value: where the line of `y` against tan x (x a slope in degrees)
    /// crosses zero, over every run or over an x range, and between the slopes whose
    /// means change sign ([`super::crossings`]).
    SlopeCrossings(CrossingsSpec),
    /// A row per point (group and x value) of `y`, its columns typed cells that may read
    /// other columns at the same point ([`super::points`]).
    Points(PointsSpec),
    /// A fit over every run (eq 3.18, or a line's zero crossing), a row per parameter
    /// with its value ± 95 % half-width and the seed's ([`super::fits`]).
    Fit(FitSpec),
    /// No runs: a row per x, a column per closed-form stand-in at that x, every constant
    /// stated ([`super::references`]; the stand-in's band of issue 34).
    References(ReferencesSpec),
    /// No runs: a row per seed claim, ours quoted from other committed tables with a
    /// verdict by a stated rule ([`super::claims`]; the report's claims at a glance).
    Claims(ClaimsSpec),
    /// A row per line naming its run folders (surfdem's or another code's, each with a
    /// flux.csv): means of q_x over the last half of each run with block standard errors,
    /// Φ, ratios of one run to another, and closed-form laws at the row's θ
    /// ([`super::steady`]; the YADE comparison).
    Steady(SteadySpec),
}

impl TableSpec {
    /// The campaign folders it reads, relative to figure.toml (none for references and
    /// claims, which read no runs; a steady table's are run folders).
    pub fn folders(&self) -> Vec<String> {
        match self {
            TableSpec::Grid(t) => t.from.runs.clone(),
            TableSpec::SlopeCrossings(t) => t.from.runs.clone(),
            TableSpec::Points(t) => {
                let mut runs = t.from.runs.clone();
                for c in &t.columns {
                    if let PointCell::Eq318Fitted { fit, .. } = c {
                        runs.extend(fit.runs.iter().cloned());
                    }
                }
                runs
            }
            TableSpec::Fit(t) => t.from.runs.clone(),
            TableSpec::Steady(t) => t
                .rows
                .iter()
                .flat_map(|r| r.runs.values().cloned())
                .collect(),
            TableSpec::References(_) | TableSpec::Claims(_) => Vec::new(),
        }
    }

    /// The Markdown file it writes, relative to figure.toml.
    pub fn file(&self) -> &str {
        match self {
            TableSpec::Grid(t) => &t.file,
            TableSpec::SlopeCrossings(t) => &t.file,
            TableSpec::Points(t) => &t.file,
            TableSpec::Fit(t) => &t.file,
            TableSpec::References(t) => &t.file,
            TableSpec::Claims(t) => &t.file,
            TableSpec::Steady(t) => &t.file,
        }
    }
}

/// Which runs a table reads: pooled campaign folders (relative to figure.toml), the swept
/// key `x`, optionally a second key `group`, and one period (else the non-transient ones).
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Source {
    pub runs: Vec<String>,
    pub x: String,
    pub group: Option<String>,
    pub period: Option<usize>,
}

/// A grid table: the corner's head, then a column head per x value (`column` with `{x}`
/// replaced by the value as results.csv spells it).
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct GridSpec {
    pub file: String,
    pub from: Source,
    /// The results.csv column summarised over seeds.
    pub y: String,
    /// Fixed decimals of the mean and the half-width.
    pub decimals: usize,
    /// The head of the group column.
    pub corner: String,
    /// What a group cell appends to the value (e.g. "°").
    #[serde(default)]
    pub group_suffix: String,
    /// The head of an x column, `{x}` replaced by the value.
    pub column: String,
}

/// A slope-crossings table.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CrossingsSpec {
    pub file: String,
    /// `from.x` must be an angle in degrees (its last dotted segment ends in `_deg`).
    pub from: Source,
    pub y: String,
    #[serde(default)]
    pub group_suffix: String,
    pub header: Vec<String>,
    pub columns: Vec<CrossingCell>,
}

/// A fit table. `{n}` in a head or a label is the number of runs fitted.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FitSpec {
    pub file: String,
    /// Every run is fitted, over all groups.
    pub from: Source,
    pub y: String,
    pub fit: FitLaw,
    /// Only the runs with LO ≤ x ≤ HI (x in its own units).
    pub x_range: Option<[f64; 2]>,
    /// Decimals of the values, rounded and written as jq did (`io::table_text::rounded`).
    pub decimals: i32,
    /// The seed CSV the rows' `seed` quantities are read from (as in [`PointsSpec`]).
    pub seed: Option<String>,
    pub header: Vec<String>,
    pub rows: Vec<FitRow>,
}

/// What a fit table fits.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum FitLaw {
    /// Eq 3.18 (`observe::fit::eq_3_18`): parameters `k`, `k_a`, `a_crit`.
    #[serde(rename = "eq_3_18")]
    Eq318,
    /// The line y = intercept + slope x and its zero crossing (`observe::fit::zero_crossing`):
    /// parameters `x0` (with its interval), `slope`, `intercept`.
    ZeroCrossing,
    /// Eq 4.2, y = k α through the origin (α = x in radians, `campaign::summarise::eq_4_2_fit`):
    /// `k` over every run, and `k@G` over the runs of group G alone.
    #[serde(rename = "eq_4_2")]
    Eq42,
    /// Ribberink's form Φ = m (θ′ − θc)^1.65 through the point means at each U_max (x a
    /// U_max key; `campaign::summarise::ribberink_means_fit`): `theta_c`, `m` and
    /// `relative_rms` with both free, `theta_c@m_11` and `relative_rms@m_11` with m = 11.
    /// `{n}` is the number of U_max fitted.
    Ribberink,
}

/// A fit table's row: the parameter, its label, and the seed's quantity.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FitRow {
    pub parameter: String,
    pub label: String,
    /// A quantity of the seed CSV with no group and no x; `—` without.
    pub seed: Option<String>,
}

/// A references table: `x` as written (numbers in text, so that `1.0` stays `1.0`).
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ReferencesSpec {
    pub file: String,
    /// The head of the x column.
    pub x_head: String,
    pub x: Vec<String>,
    /// Fixed decimals of every cell.
    pub decimals: usize,
    pub columns: Vec<ReferenceColumn>,
}

/// A claims table: its heads (claim, seed, ours, verdict, section) and its rows.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ClaimsSpec {
    pub file: String,
    pub header: Vec<String>,
    pub rows: Vec<ClaimRow>,
}

/// One seed claim: the seed's value as the seed writes it, ours as cells quoted from
/// committed tables (joined by " / "), the verdict's rule, and a link to its section.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ClaimRow {
    pub claim: String,
    pub seed: String,
    pub ours: Vec<Quote>,
    pub verdict: Verdict,
    pub section: String,
}

/// A cell of a Markdown table in `file` (relative to figure.toml): the row whose leading
/// cells are `row`, in the column headed `column`; without `row`, every row's cell of that
/// column, joined by ", ". `label` goes before the cell (e.g. "+10°: "). Where two tables
/// of the file share the column's head, `table_with` names another head of the one meant.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Quote {
    pub file: String,
    pub row: Option<List>,
    pub column: String,
    pub table_with: Option<String>,
    #[serde(default)]
    pub label: String,
}

/// How a quoted value meets the seed's: every quoted value is judged.
#[derive(Debug, Clone, Copy, Deserialize)]
#[serde(tag = "rule", rename_all = "snake_case", deny_unknown_fields)]
pub enum Verdict {
    /// The seed's value lies in the cell's 95 % interval (`m ± c`, or `(lo to hi)`).
    Inside { seed: f64 },
    /// The cell's value is within `tolerance` (a fraction) of the seed's.
    Within { seed: f64, tolerance: f64 },
    /// The cell's value is within a factor `factor` of the seed's.
    Factor { seed: f64, factor: f64 },
    /// The cell's magnitude is below `limit`.
    Below { limit: f64 },
    /// The cell's value is above 0, and so is its interval's lower end where it gives one
    /// (a flux that runs one way: Fig. 4.4's transverse flux down the slope).
    AboveZero,
}

/// A steady table: a row per line, each naming its run folders; every cell reads the mean
/// of q_x over the last half of a run (the steady window) with its standard error from
/// block means of `block_s` seconds.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SteadySpec {
    pub file: String,
    /// The length of the blocks whose means give the standard error, s.
    pub block_s: f64,
    /// The grain and fluid that scale Φ = q / (ρs √((s − 1) g D³)), every constant stated:
    /// the case's, shared by every row; a surfdem run whose scene has another grain or
    /// fluid density is refused.
    pub grain: Grain,
    pub header: Vec<String>,
    pub columns: Vec<SteadyCell>,
    pub rows: Vec<SteadyRow>,
}

/// D, ρs, ρ and g.
#[derive(Debug, Clone, Copy, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Grain {
    pub diameter_m: f64,
    pub grain_density_kg_m3: f64,
    pub fluid_density_kg_m3: f64,
    pub gravity_m_s2: f64,
}

/// A steady table's line: its label, its Shields number (the laws' θ; a run whose
/// summary.json records another `theta` is refused), an optional note, and its run folders
/// by the names its cells use (relative to figure.toml).
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SteadyRow {
    pub label: String,
    pub theta: f64,
    #[serde(default)]
    pub note: String,
    pub runs: std::collections::BTreeMap<String, String>,
}

/// A steady table's column, tagged by `cell`; `run` and `over` name a row's runs, and
/// `decimals` are fixed decimals.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(tag = "cell", rename_all = "snake_case", deny_unknown_fields)]
pub enum SteadyCell {
    Label,
    Note,
    /// The row's θ.
    Theta {
        decimals: usize,
    },
    /// The window mean of q_x ± its standard error, kg m⁻¹ s⁻¹.
    Q {
        run: String,
        decimals: usize,
    },
    /// Φ of the window mean ± its standard error.
    Phi {
        run: String,
        decimals: usize,
    },
    /// `run`'s mean over `over`'s, ± the first-order standard error (`1` for a run over
    /// itself).
    Ratio {
        run: String,
        over: String,
        decimals: usize,
    },
    /// A closed-form law's Φ at the row's θ.
    Law {
        law: SteadyLaw,
        decimals: usize,
    },
}

/// The bedload laws of the catalogue a steady table sets beside the runs
/// (`theory::transport_laws::BedloadLaw`, what `surfdem formula NAME --theta` evaluates).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum SteadyLaw {
    /// Wong & Parker (2006): Φ = 3.97 (θ − 0.0495)^1.5.
    WongParker,
    /// Meyer-Peter & Müller (1948): Φ = 8 (θ − 0.047)^1.5.
    Mpm,
    /// Wilson (1987): Φ = 12 θ^1.5.
    Wilson,
}

/// A references column: its head and its stand-in.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ReferenceColumn {
    pub head: String,
    pub reference: Reference,
}

/// A points table.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PointsSpec {
    pub file: String,
    pub from: Source,
    /// The results.csv column whose points (group, x) are the rows, in group then x order.
    pub y: String,
    /// The x of the flat case the ratios divide by (within the row's group).
    #[serde(default)]
    pub flat: f64,
    /// The seed's values, a CSV relative to figure.toml with the columns `section` (where
    /// the seed gives it), `quantity`, `group` (empty: every group), `x` and `value`.
    pub seed: Option<String>,
    pub header: Vec<String>,
    pub columns: Vec<PointCell>,
}

/// A points column, tagged by `cell`. `decimals` are fixed decimals; `magnitude` writes
/// |v| (an offshore velocity as a speed).
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(tag = "cell", rename_all = "snake_case", deny_unknown_fields)]
pub enum PointCell {
    /// The group value, with `suffix`.
    Group {
        #[serde(default)]
        suffix: String,
    },
    /// The x value, with `suffix`.
    X {
        #[serde(default)]
        suffix: String,
    },
    /// The mean over seeds of `y` at the point.
    Mean {
        y: String,
        decimals: usize,
        #[serde(default)]
        magnitude: bool,
    },
    /// `m ± c (n)` of `y` at the point.
    MeanCiN {
        y: String,
        decimals: usize,
        #[serde(default)]
        magnitude: bool,
    },
    /// The mean of `y` over the mean at the flat x of the same group.
    OverFlat { y: String, decimals: usize },
    /// Per seed, each run's `y` over the flat run of its group and seed: mean ± 95 %
    /// half-width over seeds.
    PairedOverFlat { y: String, decimals: usize },
    /// The mean of `y` less the flat x's mean in the same group, `±` the half-width of a
    /// difference of two independent means, √(c² + c_flat²), and whether it lies beyond
    /// that (`—` at the flat x itself).
    DifferenceFromFlat { y: String, decimals: usize },
    /// Eq 4.13's onset: the flat bed's mean `y` (a velocity) times u_c/u_c0 = √(θc/θc0) at
    /// the along-flow slope x degrees (α = 0), angle of repose `repose_deg`.
    #[serde(rename = "eq_4_13_onset")]
    Eq413Onset {
        y: String,
        decimals: usize,
        #[serde(default)]
        magnitude: bool,
        repose_deg: f64,
    },
    /// Eq 3.18, k ⟨u³⟩ + K_a (a_spike − a_crit)⁺, at the point's mean `u3` and `a_spike`
    /// columns, with the constants given; with `over`, that column's mean over it instead
    /// (`—` where eq 3.18 gives 0).
    #[serde(rename = "eq_3_18")]
    Eq318 {
        u3: String,
        a_spike: String,
        k: f64,
        k_a: f64,
        a_crit: f64,
        #[serde(default)]
        over: Option<String>,
        decimals: usize,
    },
    /// The same with the constants fitted by least squares over other runs (`fit`, as a
    /// `fit` table's `eq_3_18` fits them: Fig. 3.8's waveform suite); `—` while those runs
    /// fix no fit.
    #[serde(rename = "eq_3_18_fitted")]
    Eq318Fitted {
        u3: String,
        a_spike: String,
        fit: FitSource,
        #[serde(default)]
        over: Option<String>,
        decimals: usize,
    },
    /// The seed's `quantity` at the point (the seed CSV), as written there unless
    /// `decimals` is given.
    Seed {
        quantity: String,
        decimals: Option<usize>,
        #[serde(default)]
        magnitude: bool,
    },
}

/// The runs an `eq_3_18_fitted` cell fits eq 3.18 over: folders (relative to figure.toml),
/// the swept key, optionally the group key, and the net flux column.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FitSource {
    pub runs: Vec<String>,
    pub x: String,
    pub group: Option<String>,
    pub y: String,
}

/// A slope-crossings column: `group`; `line` (the line over every run: its crossing in
/// degrees with the 95 % interval, and n), `line@LO..HI` (the same over the runs with
/// LO ≤ x ≤ HI degrees); `brackets` (each crossing between neighbouring slopes whose means
/// change sign, with the two slopes).
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(try_from = "String")]
pub enum CrossingCell {
    Group,
    Line(Option<(f64, f64)>),
    Brackets,
}

impl TryFrom<String> for CrossingCell {
    type Error = String;

    fn try_from(s: String) -> Result<Self, String> {
        let bad = || format!("column {s:?}: allowed group, line, line@LO..HI (degrees), brackets");
        match s.split_once('@') {
            None if s == "group" => Ok(CrossingCell::Group),
            None if s == "line" => Ok(CrossingCell::Line(None)),
            None if s == "brackets" => Ok(CrossingCell::Brackets),
            Some(("line", range)) => {
                let (lo, hi) = range.split_once("..").ok_or_else(bad)?;
                let (lo, hi) = (
                    lo.parse::<f64>().map_err(|_| bad())?,
                    hi.parse::<f64>().map_err(|_| bad())?,
                );
                if lo <= hi {
                    Ok(CrossingCell::Line(Some((lo, hi))))
                } else {
                    Err(format!("column {s:?}: LO must not exceed HI"))
                }
            }
            _ => Err(bad()),
        }
    }
}

/// One sweep table: a row per value of `x` in the pooled folders `runs`.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SweepSpec {
    /// The Markdown file it writes, relative to figure.toml.
    pub file: String,
    /// Campaign `--out` folders, pooled (a run name in two of them is refused).
    pub runs: Vec<String>,
    /// The swept key; its values must be numbers.
    pub x: String,
    /// What the x cell appends to the value (e.g. "°").
    #[serde(default)]
    pub x_suffix: String,
    /// The results.csv column summarised over seeds.
    pub y: String,
    /// One period, else the non-transient ones.
    pub period: Option<usize>,
    /// The x of the flat case the ratios divide by.
    #[serde(default)]
    pub flat: f64,
    /// The closed-form stand-in at each x, for the columns that use it.
    pub reference: Option<Reference>,
    pub header: Vec<String>,
    pub columns: Vec<SweepColumn>,
}

/// A closed-form stand-in, every constant stated.
#[derive(Debug, Clone, Deserialize)]
#[serde(tag = "law", rename_all = "snake_case", deny_unknown_fields)]
pub enum Reference {
    /// Ribberink (1998) with Swart's f_w over a half-sine pulse (spec/transport-laws.md),
    /// θc moved by eq 4.13 at the along-flow slope −x degrees (onshore pulse).
    KingPulseOnSlope {
        u_max_m_s: f64,
        period_s: f64,
        /// k_s / D.
        roughness_ratio: f64,
        diameter_m: f64,
        grain_density_kg_m3: f64,
        fluid_density_kg_m3: f64,
        gravity_m_s2: f64,
        repose_deg: f64,
        theta_c0: f64,
    },
    /// The same pulse on a flat bed with θc fixed, at U_max = x m/s (seed Fig. 3.3).
    KingPulse {
        period_s: f64,
        /// k_s / D.
        roughness_ratio: f64,
        diameter_m: f64,
        grain_density_kg_m3: f64,
        fluid_density_kg_m3: f64,
        gravity_m_s2: f64,
        theta_c: f64,
    },
}

/// A sweep column: `CELL:DECIMALS` (the x cell takes no decimals).
#[derive(Debug, Clone, PartialEq, Eq, Deserialize)]
#[serde(try_from = "String")]
pub struct SweepColumn {
    pub cell: SweepCell,
    pub decimals: usize,
}

/// What a sweep column holds.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum SweepCell {
    /// The swept value as results.csv spells it.
    X,
    /// `m ± c (n)`, fixed decimals.
    MeanCiN,
    /// The stand-in's θc.
    ThetaC,
    /// The stand-in's value.
    Reference,
    /// The mean over the stand-in.
    OverReference,
    /// The mean over the flat case's mean.
    OverFlat,
    /// Per seed over the flat run of the same seed: mean ± 95 % half-width.
    PairedOverFlat,
    /// The stand-in over its flat value.
    ReferenceOverFlat,
}

impl TryFrom<String> for SweepColumn {
    type Error = String;

    fn try_from(s: String) -> Result<Self, String> {
        const CELLS: [(&str, SweepCell); 8] = [
            ("x", SweepCell::X),
            ("mean_ci_n", SweepCell::MeanCiN),
            ("theta_c", SweepCell::ThetaC),
            ("reference", SweepCell::Reference),
            ("over_reference", SweepCell::OverReference),
            ("over_flat", SweepCell::OverFlat),
            ("paired_over_flat", SweepCell::PairedOverFlat),
            ("reference_over_flat", SweepCell::ReferenceOverFlat),
        ];
        let (name, decimals) = match s.split_once(':') {
            Some((n, d)) => (n, Some(d)),
            None => (s.as_str(), None),
        };
        let allowed = || CELLS.map(|c| c.0).join(", ");
        let cell = CELLS
            .iter()
            .find(|c| c.0 == name)
            .map(|c| c.1)
            .ok_or_else(|| {
                format!(
                    "column {s:?}: allowed {} (all but x with :DECIMALS)",
                    allowed()
                )
            })?;
        let decimals = match (cell, decimals) {
            (SweepCell::X, None) => 0,
            (SweepCell::X, Some(_)) => return Err(format!("column {s:?}: x takes no decimals")),
            (_, None) => return Err(format!("column {s:?}: give its decimals, e.g. {name}:3")),
            (_, Some(d)) => d
                .parse::<usize>()
                .ok()
                .filter(|d| *d <= 12)
                .ok_or_else(|| format!("column {s:?}: decimals must be 0 to 12"))?,
        };
        Ok(SweepColumn { cell, decimals })
    }
}

/// One comparison table.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ComparisonSpec {
    /// The Markdown file it writes, beside figure.toml (VALIDATION.md quotes it).
    pub file: String,
    /// The column heads, one per column.
    pub header: Vec<String>,
    /// What each column holds.
    pub columns: Vec<Cell>,
    /// The rows in order; each baseline row is the reference of the rows below it.
    pub rows: Vec<RowSpec>,
}

/// One row: a campaign folder and what to read from it. A row below a baseline takes the
/// baseline's `case`, `x`, `y` and `at` where it sets none (not its `period`: a row without
/// one reads the non-transient periods).
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RowSpec {
    pub label: String,
    /// The case it belongs to (the `case` column).
    pub case: Option<String>,
    /// The campaign's `--out` folder, relative to figure.toml, or a list of them, pooled
    /// (e.g. seed 1 of one campaign with seeds 2-3 of another).
    pub runs: List,
    /// The swept key (a results.csv column, e.g. `forcing.sine.u_max_m_s`).
    pub x: Option<String>,
    /// The results.csv column summarised over seeds.
    pub y: Option<String>,
    /// One period (King's pulse from rest is period 0), else the non-transient ones.
    pub period: Option<usize>,
    /// Only the runs whose results.csv column `key` reads `value` (one waveform of a
    /// folder that sweeps several); not taken from the baseline.
    pub select: Option<Select>,
    /// The x value of the columns that name none.
    pub at: Option<String>,
    /// The reference of the rows below it, up to the next baseline.
    #[serde(default)]
    pub baseline: bool,
}

/// A second swept key and the value a row keeps.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Select {
    pub key: String,
    pub value: String,
}

/// One text or several: `runs = "out"` or `runs = ["a", "b"]` (folders, pooled; a claim's
/// leading cells).
#[derive(Debug, Clone, Deserialize)]
#[serde(from = "OneOrMany")]
pub struct List(pub Vec<String>);

#[derive(Deserialize)]
#[serde(untagged)]
enum OneOrMany {
    One(String),
    Many(Vec<String>),
}

impl From<OneOrMany> for List {
    fn from(f: OneOrMany) -> Self {
        match f {
            OneOrMany::One(s) => List(vec![s]),
            OneOrMany::Many(v) => List(v),
        }
    }
}

/// A column: `label`, `case`, or `value`, `ratio`, `paired`, `wall`, each optionally at its
/// own x value (`value@0.8`; without one, the row's `at`).
#[derive(Debug, Clone, PartialEq, Eq, Deserialize)]
#[serde(try_from = "String")]
pub enum Cell {
    Label,
    Case,
    /// The mean ± 95 % half-width (n).
    Value(Option<String>),
    /// The ratio to the baseline row, with its half-width.
    Ratio(Option<String>),
    /// Per seed, each run over the baseline's run of the same seed: the mean ± 95 %
    /// half-width over seeds, and n (`—` for a row that sweeps another key).
    Paired(Option<String>),
    /// The mean wall time of a run, s.
    Wall(Option<String>),
}

impl RowSpec {
    /// The row with what it leaves unset taken from `baseline`.
    pub fn inheriting(&self, baseline: Option<&RowSpec>) -> RowSpec {
        let mut row = self.clone();
        if let Some(b) = baseline {
            row.case = row.case.or_else(|| b.case.clone());
            row.x = row.x.or_else(|| b.x.clone());
            row.y = row.y.or_else(|| b.y.clone());
            row.at = row.at.or_else(|| b.at.clone());
        }
        row
    }
}

impl TryFrom<String> for Cell {
    type Error = String;

    fn try_from(s: String) -> Result<Self, String> {
        let (kind, x) = match s.split_once('@') {
            Some((k, x)) => (k, Some(x.to_string())),
            None => (s.as_str(), None),
        };
        match (kind, x) {
            ("label", None) => Ok(Cell::Label),
            ("case", None) => Ok(Cell::Case),
            ("value", x) => Ok(Cell::Value(x)),
            ("ratio", x) => Ok(Cell::Ratio(x)),
            ("paired", x) => Ok(Cell::Paired(x)),
            ("wall", x) => Ok(Cell::Wall(x)),
            _ => Err(format!(
                "column {s:?}: allowed label, case, value, ratio, paired, wall (the last four optionally @X)"
            )),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_row_inherits_what_it_leaves_unset_but_not_the_period() {
        let rows: toml::Value = toml::from_str(
            r#"rows = [
              { label = "d", runs = "a", x = "k", y = "q", at = "1", case = "c", period = 0, baseline = true },
              { label = "f", runs = "b", y = "r" },
            ]"#,
        )
        .unwrap();
        let rows: Vec<RowSpec> = rows["rows"].clone().try_into().unwrap();
        let f = rows[1].inheriting(Some(&rows[0]));
        assert_eq!(
            (f.x.as_deref(), f.y.as_deref(), f.at.as_deref()),
            (Some("k"), Some("r"), Some("1"))
        );
        assert_eq!((f.case.as_deref(), f.period), (Some("c"), None));
    }

    #[test]
    fn columns_parse_with_and_without_an_x() {
        assert_eq!(
            Cell::try_from("value@0.8".to_string()),
            Ok(Cell::Value(Some("0.8".into())))
        );
        assert_eq!(Cell::try_from("ratio".to_string()), Ok(Cell::Ratio(None)));
        assert!(Cell::try_from("label@1".to_string()).is_err());
        assert!(Cell::try_from("mean".to_string()).is_err());
    }

    #[test]
    fn crossing_columns_parse_their_range() {
        let parse = |s: &str| CrossingCell::try_from(s.to_string());
        assert_eq!(
            parse("line@-7..7"),
            Ok(CrossingCell::Line(Some((-7.0, 7.0))))
        );
        assert_eq!(parse("line"), Ok(CrossingCell::Line(None)));
        assert_eq!(parse("brackets"), Ok(CrossingCell::Brackets));
        assert!(parse("line@7..-7").is_err());
        assert!(parse("line@-7").is_err());
        assert!(parse("group@1").is_err());
    }
}
