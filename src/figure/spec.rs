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
