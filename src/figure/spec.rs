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
    /// The campaign's `--out` folder, relative to figure.toml.
    pub runs: String,
    /// The swept key (a results.csv column, e.g. `forcing.sine.u_max_m_s`).
    pub x: Option<String>,
    /// The results.csv column summarised over seeds.
    pub y: Option<String>,
    /// One period (King's pulse from rest is period 0), else the non-transient ones.
    pub period: Option<usize>,
    /// The x value of the columns that name none.
    pub at: Option<String>,
    /// The reference of the rows below it, up to the next baseline.
    #[serde(default)]
    pub baseline: bool,
}

/// A column: `label`, `case`, or `value`, `ratio`, `wall`, each optionally at its own x
/// value (`value@0.8`; without one, the row's `at`).
#[derive(Debug, Clone, PartialEq, Eq, Deserialize)]
#[serde(try_from = "String")]
pub enum Cell {
    Label,
    Case,
    /// The mean ± 95 % half-width (n).
    Value(Option<String>),
    /// The ratio to the baseline row, with its half-width.
    Ratio(Option<String>),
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
            ("wall", x) => Ok(Cell::Wall(x)),
            _ => Err(format!(
                "column {s:?}: allowed label, case, value, ratio, wall (the last three optionally @X)"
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
}
