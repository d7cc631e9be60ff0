//! A claims table: a row per seed claim, the seed's value as the seed writes it, ours
//! quoted from other committed tables (which `surfdem figure` makes from the runs and
//! `tests/figure_tables.rs` checks), and a verdict by a stated rule on every quoted value.
//! So the report's one-screen summary repeats no number by hand (spec/figures.md).

use super::spec::{ClaimsSpec, Quote, Verdict};
use super::{spec_error, FigureError};
use crate::io::table_text::{markdown_table, significant};
use std::path::Path;

/// The table as Markdown; a quote that finds no table, column or row names figure.toml,
/// the claim and the file.
pub fn render(dir: &Path, spec: &ClaimsSpec) -> Result<String, FigureError> {
    if spec.header.len() != 5 {
        return Err(spec_error(
            dir,
            format!(
                "{}: header has {} heads; a claims table has 5 (claim, seed, ours, verdict, section)",
                spec.file,
                spec.header.len()
            ),
        ));
    }
    let mut rows = Vec::new();
    for claim in &spec.rows {
        let err = |m: String| spec_error(dir, format!("claim {:?}: {m}", claim.claim));
        let mut cells = Vec::new();
        for q in &claim.ours {
            let text = std::fs::read_to_string(dir.join(&q.file))
                .map_err(|e| err(format!("{}: {e}", q.file)))?;
            let found = quote(&text, q).map_err(|m| err(format!("{}: {m}", q.file)))?;
            cells.push(found);
        }
        let values: Vec<&str> = cells
            .iter()
            .flat_map(|(_, v)| v.iter().map(|s| s.as_str()))
            .collect();
        let judged = verdict(claim.verdict, &values).map_err(err)?;
        let ours: Vec<String> = cells.into_iter().map(|(text, _)| text).collect();
        rows.push(vec![
            claim.claim.clone(),
            claim.seed.clone(),
            ours.join(" / "),
            judged,
            claim.section.clone(),
        ]);
    }
    Ok(markdown_table(&spec.header, &rows))
}

/// The quoted text (label and cells) and the bare cells, from the first table of `text`
/// with a column headed `q.column` and a row whose leading cells are `q.row`.
fn quote(text: &str, q: &Quote) -> Result<(String, Vec<String>), String> {
    for table in tables(text) {
        let Some(col) = table[0].iter().position(|h| *h == q.column) else {
            continue;
        };
        if let Some(other) = &q.table_with {
            if !table[0].contains(other) {
                continue;
            }
        }
        let body = &table[2.min(table.len())..];
        let cells: Vec<String> = match &q.row {
            Some(lead) => body
                .iter()
                .find(|r| r.len() >= lead.0.len() && r.iter().zip(&lead.0).all(|(c, l)| c == l))
                .map(|r| vec![r.get(col).cloned().unwrap_or_default()])
                .unwrap_or_default(),
            None => body
                .iter()
                .map(|r| r.get(col).cloned().unwrap_or_default())
                .collect(),
        };
        if cells.is_empty() {
            continue;
        }
        return Ok((format!("{}{}", q.label, cells.join(", ")), cells));
    }
    Err(format!(
        "no table with a column {:?}{}",
        q.column,
        q.row
            .as_ref()
            .map_or(String::new(), |r| format!(" and a row {:?}", r.0))
    ))
}

/// The Markdown tables of `text`: each a list of rows of trimmed cells, its head first.
fn tables(text: &str) -> Vec<Vec<Vec<String>>> {
    let mut out: Vec<Vec<Vec<String>>> = Vec::new();
    let mut current: Vec<Vec<String>> = Vec::new();
    for line in text.lines().chain(std::iter::once("")) {
        if let Some(inner) = line
            .trim()
            .strip_prefix('|')
            .and_then(|l| l.strip_suffix('|'))
        {
            current.push(split_cells(inner));
        } else if !current.is_empty() {
            out.push(std::mem::take(&mut current));
        }
    }
    out
}

/// A row's cells, split at `|` but not at an escaped `\|` (|u∞| in a head).
fn split_cells(inner: &str) -> Vec<String> {
    let mut cells = vec![String::new()];
    let mut chars = inner.chars().peekable();
    while let Some(c) = chars.next() {
        match c {
            '\\' if chars.peek() == Some(&'|') => {
                cells.last_mut().unwrap().push_str("\\|");
                chars.next();
            }
            '|' => cells.push(String::new()),
            _ => cells.last_mut().unwrap().push(c),
        }
    }
    cells.into_iter().map(|c| c.trim().to_string()).collect()
}

/// A quoted value: its number and its 95 % interval where the cell gives one.
#[derive(Debug, PartialEq)]
struct Value {
    value: f64,
    interval: Option<(f64, f64)>,
}

/// Reads `m ± c …`, `×r ± h`, `x° (lo° to hi°) …` or a bare number (`−` as minus).
fn parse(cell: &str) -> Option<Value> {
    let text = cell.replace('−', "-").replace(['×', '°'], "");
    let number = |s: &str| -> Option<f64> {
        let end = s
            .find(|c: char| !(c.is_ascii_digit() || matches!(c, '.' | '-' | '+' | 'e' | 'E')))
            .unwrap_or(s.len());
        s[..end].parse().ok()
    };
    let value = number(text.trim_start())?;
    let interval = if let Some((_, rest)) = text.split_once(" ± ") {
        number(rest).map(|c| (value - c, value + c))
    } else if let Some((_, rest)) = text.split_once('(') {
        rest.split_once(" to ")
            .and_then(|(lo, hi)| Some((number(lo.trim())?, number(hi.trim())?)))
    } else {
        None
    };
    Some(Value { value, interval })
}

/// Whether one value meets the rule, with what was compared.
fn judge(rule: Verdict, v: &Value) -> Result<(bool, String), String> {
    Ok(match rule {
        Verdict::Inside { seed } => {
            let (lo, hi) = v
                .interval
                .ok_or("the rule `inside` needs an interval (m ± c or lo to hi)")?;
            let met = (lo..=hi).contains(&seed);
            let seen = format!(
                "{} {} {} to {}",
                significant(seed, 3),
                if met { "in" } else { "outside" },
                significant(lo, 3),
                significant(hi, 3)
            );
            (met, seen)
        }
        Verdict::Within { seed, tolerance } => {
            let r = v.value / seed;
            (
                (r - 1.0).abs() <= tolerance,
                format!("×{}", significant(r, 2)),
            )
        }
        Verdict::Factor { seed, factor } => {
            let r = v.value / seed;
            (
                (1.0 / factor..=factor).contains(&r),
                format!("×{}", significant(r, 2)),
            )
        }
        Verdict::Below { limit } => (
            v.value.abs() < limit,
            format!(
                "{} < {}",
                significant(v.value.abs(), 2),
                significant(limit, 2)
            ),
        ),
        Verdict::AboveZero => {
            let low = v.interval.map_or(v.value, |(lo, _)| lo);
            (low > 0.0, format!("{} > 0", significant(low, 2)))
        }
    })
}

/// `met` or `missed` with what was compared for one value; for several, how many meet.
fn verdict(rule: Verdict, cells: &[&str]) -> Result<String, String> {
    let judged: Vec<(bool, String)> = cells
        .iter()
        .map(|c| {
            let v = parse(c).ok_or_else(|| format!("{c:?} holds no number"))?;
            judge(rule, &v)
        })
        .collect::<Result<_, _>>()?;
    let met = judged.iter().filter(|j| j.0).count();
    Ok(match (judged.as_slice(), met) {
        ([(true, seen)], _) => format!("met ({seen})"),
        ([(false, seen)], _) => format!("missed ({seen})"),
        (all, m) if m == all.len() => format!("met at all {m}"),
        (_, 0) => "missed at every one".to_string(),
        (all, m) => format!("met at {m} of {}", all.len()),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn cells_read_as_values_with_their_intervals() {
        let v = |value, lo, hi| Value {
            value,
            interval: Some((lo, hi)),
        };
        assert_eq!(parse("0.75 ± 0.25 (n = 3)"), Some(v(0.75, 0.5, 1.0)));
        assert_eq!(parse("7.09° (6° to 8.2°), n = 9"), Some(v(7.09, 6.0, 8.2)));
        assert_eq!(parse("−0.5 ± 0.25 (3)"), Some(v(-0.5, -0.75, -0.25)));
        assert_eq!(parse("×1.5 ± 0.5"), Some(v(1.5, 1.0, 2.0)));
        assert_eq!(
            parse("0.23"),
            Some(Value {
                value: 0.23,
                interval: None
            })
        );
        assert_eq!(parse("—"), None);
    }

    /// By hand: 0.8 lies in 0.75 ± 0.062 (0.688 to 0.812), 0.072 does not lie in
    /// 0.0476 ± 0.004; ×0.82 is within 25 % of 1 and ×0.66 is not; a factor of 2 takes
    /// ×0.5 to ×2.
    #[test]
    fn each_rule_meets_or_misses_by_hand() {
        let inside = |seed| Verdict::Inside { seed };
        assert_eq!(
            verdict(inside(0.8), &["0.75 ± 0.062"]).unwrap(),
            "met (0.8 in 0.688 to 0.812)"
        );
        assert_eq!(
            verdict(inside(0.072), &["0.0476 ± 0.004 (n = 3)"]).unwrap(),
            "missed (0.072 outside 0.0436 to 0.0516)"
        );
        assert!(
            verdict(inside(1.0), &["0.23"]).is_err(),
            "no interval to judge"
        );
        let within = Verdict::Within {
            seed: 1.0,
            tolerance: 0.25,
        };
        assert_eq!(verdict(within, &["0.82"]).unwrap(), "met (×0.82)");
        assert_eq!(
            verdict(within, &["0.66", "0.82", "0.9"]).unwrap(),
            "met at 2 of 3"
        );
        assert_eq!(
            verdict(within, &["0.5", "0.6"]).unwrap(),
            "missed at every one"
        );
        let factor = Verdict::Factor {
            seed: 1.0,
            factor: 2.0,
        };
        assert_eq!(
            verdict(factor, &["0.5", "2", "1.3"]).unwrap(),
            "met at all 3"
        );
        assert!(verdict(factor, &["0.49"]).unwrap().starts_with("missed"));
        let below = Verdict::Below { limit: 0.03 };
        assert_eq!(verdict(below, &["0.027"]).unwrap(), "met (0.027 < 0.03)");
        // Above zero: the value, or the interval's lower end where the cell gives one.
        let up = Verdict::AboveZero;
        assert_eq!(verdict(up, &["0.1825 (1)"]).unwrap(), "met (0.18 > 0)");
        assert_eq!(
            verdict(up, &["0.18 ± 0.02 (3)", "0.05 ± 0.07 (3)", "−0.01 (1)"]).unwrap(),
            "met at 1 of 3"
        );
    }

    /// A quote finds the first table with the column and the row's leading cells, or every
    /// row of the column; an escaped `\|` stays in its cell.
    #[test]
    fn quotes_find_the_row_and_the_column() {
        let text = "text\n\n| φ | β | \\|u\\| |\n|---|---|---|\n| 0° | 5° | 1 |\n| 90° | 5° | 2 |\n\n| a | v |\n|---|---|\n| x | 3 |\n";
        let q = |row: Option<Vec<&str>>, column: &str| Quote {
            file: String::new(),
            row: row.map(|r| super::super::spec::List(r.into_iter().map(String::from).collect())),
            column: column.into(),
            table_with: None,
            label: String::new(),
        };
        assert_eq!(
            quote(text, &q(Some(vec!["90°", "5°"]), "\\|u\\|"))
                .unwrap()
                .0,
            "2"
        );
        assert_eq!(quote(text, &q(None, "\\|u\\|")).unwrap().0, "1, 2");
        assert_eq!(quote(text, &q(Some(vec!["x"]), "v")).unwrap().0, "3");
        assert!(quote(text, &q(Some(vec!["y"]), "v"))
            .unwrap_err()
            .contains("\"v\""));
        // Two tables share the head `v`: `table_with` picks the one that also has `a`.
        let other = "| b | v |\n|---|---|\n| x | 4 |\n\n".to_string() + text;
        let second = Quote {
            table_with: Some("a".into()),
            ..q(Some(vec!["x"]), "v")
        };
        assert_eq!(quote(&other, &q(Some(vec!["x"]), "v")).unwrap().0, "4");
        assert_eq!(quote(&other, &second).unwrap().0, "3");
    }
}
