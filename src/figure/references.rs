//! A references table: no runs, a row per x and a column per closed-form stand-in at that
//! x (`sweep::stand_in`), every constant stated in figure.toml. Issue 34's band: Ribberink
//! (1998) with Swart's f_w for King's pulse at the Fig. 3.3 U_max, for k_s = D, 2 D and
//! 2.5 D, in seawater and in fresh water (VALIDATION.md, "The stand-in as a band").

use super::spec::ReferencesSpec;
use super::{spec_error, FigureError};
use crate::io::table_text::{fixed, markdown_table};
use std::path::Path;

/// The table as Markdown; `dir` names figure.toml in an error (an x that is not a number,
/// or a stand-in out of its laws' ranges).
pub fn render(dir: &Path, spec: &ReferencesSpec) -> Result<String, FigureError> {
    let mut header = vec![spec.x_head.clone()];
    header.extend(spec.columns.iter().map(|c| c.head.clone()));
    let rows = spec
        .x
        .iter()
        .map(|text| {
            let x: f64 = text.parse().map_err(|_| {
                spec_error(dir, format!("{}: x = {text:?} is not a number", spec.file))
            })?;
            let mut row = vec![text.clone()];
            for c in &spec.columns {
                let stand = super::sweep::stand_in(&c.reference, x).map_err(|m| {
                    spec_error(dir, format!("{}, column {:?}: {m}", spec.file, c.head))
                })?;
                row.push(fixed(stand.value, spec.decimals));
            }
            Ok(row)
        })
        .collect::<Result<Vec<_>, FigureError>>()?;
    Ok(markdown_table(&header, &rows))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn spec(x: &[&str], density: f64) -> ReferencesSpec {
        let text = format!(
            r#"file = "band.md"
x_head = "U_max (m/s)"
x = {x:?}
decimals = 3
[[columns]]
head = "2.5D, sea"
reference = {{ law = "king_pulse", period_s = 5.0, roughness_ratio = 2.5, diameter_m = 0.0011, grain_density_kg_m3 = 2650.0, fluid_density_kg_m3 = {density}, gravity_m_s2 = 9.81, theta_c = 0.05 }}
"#
        );
        toml::from_str(&text).unwrap()
    }

    #[test]
    fn a_row_per_x_as_written_with_the_stand_in_at_it() {
        let table = render(Path::new("."), &spec(&["1.0", "1.1"], 1024.76)).unwrap();
        // Each cell is theory::quasi_steady's King transport (an independent call of the
        // same law at its defaults), to three decimals; 1.038 kg/m at 1.1 m/s is the value
        // the earlier tables quoted (VALIDATION.md, "Fig. 3.3").
        let at = |u: f64| {
            fixed(
                crate::theory::quasi_steady::king_ribberink_transport(u, 0.05).unwrap(),
                3,
            )
        };
        assert_eq!(at(1.1), "1.038");
        let want = format!(
            "| U_max (m/s) | 2.5D, sea |\n|---|---|\n| 1.0 | {} |\n| 1.1 | {} |\n",
            at(1.0),
            at(1.1)
        );
        assert_eq!(table, want);
    }

    #[test]
    fn a_bad_x_or_a_stand_in_out_of_range_names_the_table() {
        let e = render(Path::new("f"), &spec(&["fast"], 1024.76))
            .unwrap_err()
            .to_string();
        assert!(
            e.contains("figure.toml") && e.contains("band.md") && e.contains("\"fast\""),
            "{e}"
        );
        // A fluid denser than quartz has no submerged weight.
        let e = render(Path::new("f"), &spec(&["1.1"], 3000.0))
            .unwrap_err()
            .to_string();
        assert!(e.contains("column \"2.5D, sea\""), "{e}");
    }
}
