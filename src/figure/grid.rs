//! A grid table: a row per value of a group key, a column per value of the swept key, each
//! cell the mean over seeds of `y` with its 95 % half-width and n (seed Fig. 2.3: net flux
//! per waveform φ and bed slope β). A group without runs at an x value shows `—` there.

use super::spec::GridSpec;
use super::FigureError;
use crate::campaign::summarise::Point;
use crate::io::table_text::{markdown_table, mean_ci_n, MISSING};
use std::path::Path;

/// The table as Markdown from the campaign folders under `dir`.
pub fn render(dir: &Path, spec: &GridSpec) -> Result<String, FigureError> {
    let f = &spec.from;
    let groups = super::summarise(dir, &f.runs, &f.x, &spec.y, f.group.as_deref(), f.period)?;
    Ok(grid(spec, &groups))
}

/// The x values of every group, each once, in numeric order (as results.csv spells them).
pub fn columns(groups: &[(String, Vec<Point>)]) -> Vec<String> {
    let mut xs: Vec<String> = Vec::new();
    for p in groups.iter().flat_map(|(_, ps)| ps) {
        if !xs.contains(&p.x) {
            xs.push(p.x.clone());
        }
    }
    let numeric = |s: &str| s.parse::<f64>().unwrap_or(f64::NAN);
    xs.sort_by(|a, b| numeric(a).total_cmp(&numeric(b)).then(a.cmp(b)));
    xs
}

fn grid(spec: &GridSpec, groups: &[(String, Vec<Point>)]) -> String {
    let xs = columns(groups);
    let mut header = vec![spec.corner.clone()];
    header.extend(xs.iter().map(|x| spec.column.replace("{x}", x)));
    let rows: Vec<Vec<String>> = groups
        .iter()
        .map(|(g, points)| {
            let mut row = vec![format!("{g}{}", spec.group_suffix)];
            row.extend(xs.iter().map(|x| {
                points
                    .iter()
                    .find(|p| &p.x == x)
                    .map_or(MISSING.into(), |p| {
                        mean_ci_n(p.mean, p.ci95, p.values.len(), spec.decimals)
                    })
            }));
            row
        })
        .collect();
    markdown_table(&header, &rows)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::figure::spec::Source;
    use crate::figure::testing::unnamed as point;

    /// By hand: group 0 has β = -5 (one run, 0.5) and 10 (1 and 3: mean 2, s = √2, half-width
    /// 12.706 × √2 / √2 = 12.706); group 90 has β = 0 only. The columns are the union in
    /// numeric order (-5 before 0 before 10, not as strings), a missing cell `—`.
    #[test]
    fn a_grid_has_a_column_per_x_of_any_group() {
        let groups = vec![
            (
                "0".to_string(),
                vec![point("-5", &[0.5]), point("10", &[1.0, 3.0])],
            ),
            ("90".to_string(), vec![point("0", &[0.25, 0.25])]),
        ];
        let spec = GridSpec {
            file: "t.md".into(),
            from: Source {
                runs: vec![],
                x: "domain.beta_deg".into(),
                group: None,
                period: None,
            },
            y: "q".into(),
            decimals: 2,
            corner: "φ".into(),
            group_suffix: "°".into(),
            column: "β = {x}°".into(),
        };
        assert_eq!(
            grid(&spec, &groups),
            "| φ | β = -5° | β = 0° | β = 10° |\n|---|---|---|---|\n\
             | 0° | 0.50 (1) | — | 2.00 ± 12.71 (2) |\n\
             | 90° | — | 0.25 ± 0.00 (2) | — |\n"
        );
    }
}
