//! A fit table: one fit over every run of the folders (no groups), a row per parameter with
//! its value and 95 % half-width t(0.975, dof) · se, beside the seed's value: eq 3.18's k,
//! K_a and a_crit (seed Fig. 3.8, `observe::fit::eq_3_18`), or a line's zero crossing and
//! slope (Fig. 3.7's minimum impulse, `observe::fit::zero_crossing`). These are the fits
//! `surfdem campaign --summarise --fit` writes as JSON; a `from.group` only orders the runs
//! (every group's are fitted together). With too few runs for the fit the
//! table is left out (its file keeps the other tables).

use super::points::{seed_constant, seed_file};
use super::spec::{FitLaw, FitSource, FitSpec};
use super::FigureError;
use crate::campaign::summarise::{
    eq_3_18_fit, eq_4_2_fit, group_crossing, grouped, ribberink_means_fit, within, Eq42Error,
    Point, Query, RibberinkError, RIBBERINK_M,
};
use crate::io::table_text::{markdown_table, rounded, MISSING};
use crate::observe::fit::FitError;
use crate::observe::stats::t975;
use std::path::Path;

/// A fitted parameter: its value and 95 % half-width, where the fit gives one.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Parameter {
    pub value: f64,
    pub ci95: Option<f64>,
}

/// The fit's parameters by name and the runs fitted; `None` when the runs fix no fit yet.
type Fitted = Option<(Vec<(String, Parameter)>, usize)>;

/// The table as Markdown from the campaign folders under `dir`; empty with too few runs.
pub fn render(dir: &Path, spec: &FitSpec) -> Result<String, FigureError> {
    let f = &spec.from;
    let spec_err = |m: String| super::spec_error(dir, m);
    let q = Query {
        dirs: &[],
        x: &f.x,
        y: &spec.y,
        group: f.group.as_deref(),
        period: f.period,
    };
    let law = spec.fit;
    let range = spec.x_range.map(|[lo, hi]| (lo, hi));
    let fitted: Fitted = super::with_query(dir, &f.runs, q, |q| {
        let mut groups = grouped(q)?;
        if let Some(r) = range {
            groups = within(&groups, q.x, r).map_err(|m| runs_error(q, m))?;
        }
        fit(law, q, &groups)
    })?;
    let Some((parameters, n)) = fitted else {
        return Ok(String::new());
    };
    let seed = seed_file(dir, spec.seed.as_ref())?;
    let header: Vec<String> = spec
        .header
        .iter()
        .map(|h| h.replace("{n}", &n.to_string()))
        .collect();
    let mut rows = Vec::new();
    for row in &spec.rows {
        let found = parameters
            .iter()
            .find(|(name, _)| *name == row.parameter)
            .map(|(_, p)| *p);
        // A group's k (eq 4.2's `k@G`) is missing, not wrong, while G has too few runs.
        let per_group = law == FitLaw::Eq42 && row.parameter.starts_with("k@");
        let cell = match found {
            Some(p) => value(p, spec.decimals),
            None if per_group => MISSING.to_string(),
            None => {
                let names: Vec<&str> = parameters.iter().map(|(n, _)| n.as_str()).collect();
                return Err(spec_err(format!(
                    "fit row {:?}: no parameter {:?} (allowed {})",
                    row.label,
                    row.parameter,
                    names.join(", ")
                )));
            }
        };
        let seed_cell = row
            .seed
            .as_deref()
            .and_then(|q| seed_constant(&seed, q))
            .map_or(MISSING.to_string(), |s| s.value.clone());
        rows.push(vec![
            row.label.replace("{n}", &n.to_string()),
            cell,
            seed_cell,
        ]);
    }
    Ok(markdown_table(&header, &rows))
}

/// Eq 3.18's k, K_a and a_crit fitted over the runs of `src` (folders under `dir`), as a
/// `fit` table fits them; `None` while the runs fix no fit.
pub fn eq_3_18_constants(dir: &Path, src: &FitSource) -> Result<Option<[f64; 3]>, FigureError> {
    let q = Query {
        dirs: &[],
        x: &src.x,
        y: &src.y,
        group: src.group.as_deref(),
        period: None,
    };
    super::with_query(dir, &src.runs, q, |q| {
        let groups = grouped(q)?;
        Ok(match eq_3_18_fit(q, &groups)?.0 {
            Ok(f) => Some([f.k, f.k_a, f.a_crit]),
            Err(_) => None,
        })
    })
}

/// `v ± c`, each rounded to `decimals` as jq did; `v` without a half-width.
pub fn value(p: Parameter, decimals: i32) -> String {
    match p.ci95 {
        Some(c) => format!("{} ± {}", rounded(p.value, decimals), rounded(c, decimals)),
        None => rounded(p.value, decimals),
    }
}

/// An error in the first pooled folder's results.csv.
fn runs_error(q: &Query, message: String) -> crate::campaign::expand::CampaignError {
    crate::campaign::expand::CampaignError {
        file: q.dirs[0].join("results.csv").display().to_string(),
        message,
    }
}

/// The law's parameters over every run of `groups`.
fn fit(
    law: FitLaw,
    q: &Query,
    groups: &[(String, Vec<Point>)],
) -> Result<Fitted, crate::campaign::expand::CampaignError> {
    // No runs yet (no folder has results.csv): no fit, and no folder to name.
    if groups.iter().all(|(_, points)| points.is_empty()) {
        return Ok(None);
    }
    let with_ci = |value: f64, se: f64, dof: usize| Parameter {
        value,
        ci95: t975(dof).map(|t| t * se),
    };
    Ok(match law {
        FitLaw::Eq318 => match eq_3_18_fit(q, groups)? {
            (Ok(f), n) => Some((
                vec![
                    ("k".to_string(), with_ci(f.k, f.standard_errors[0], f.dof)),
                    (
                        "k_a".to_string(),
                        with_ci(f.k_a, f.standard_errors[1], f.dof),
                    ),
                    (
                        "a_crit".to_string(),
                        with_ci(f.a_crit, f.standard_errors[2], f.dof),
                    ),
                ],
                n,
            )),
            (Err(_), _) => None,
        },
        FitLaw::Eq42 => {
            let fit = |points: Vec<&Point>| match eq_4_2_fit(&points, q.x) {
                Ok(f) => Ok(Some(f)),
                Err(Eq42Error::Fit(_)) => Ok(None),
                Err(Eq42Error::X(m)) => Err(runs_error(q, m)),
            };
            let all = groups.iter().flat_map(|(_, ps)| ps).collect();
            match fit(all)? {
                None => None,
                Some(f) => {
                    let mut parameters =
                        vec![("k".to_string(), with_ci(f.k, f.standard_error, f.dof))];
                    for (g, ps) in groups {
                        if let Some(fg) = fit(ps.iter().collect())? {
                            let p = with_ci(fg.k, fg.standard_error, fg.dof);
                            parameters.push((format!("k@{g}"), p));
                        }
                    }
                    Some((parameters, f.n))
                }
            }
        }
        FitLaw::Ribberink => {
            let points: Vec<Point> = groups.iter().flat_map(|(_, ps)| ps.clone()).collect();
            match ribberink_means_fit(&points, q.x) {
                Ok(f) => {
                    let bare = |value| Parameter { value, ci95: None };
                    Some((
                        vec![
                            ("theta_c".to_string(), bare(f.best.threshold)),
                            ("m".to_string(), bare(RIBBERINK_M * f.best.scale)),
                            ("relative_rms".to_string(), bare(f.best.relative_rms)),
                            ("theta_c@m_11".to_string(), bare(f.m_11.threshold)),
                            ("relative_rms@m_11".to_string(), bare(f.m_11.relative_rms)),
                        ],
                        points.len(),
                    ))
                }
                // Fewer than two U_max yet: no fit, as for the other laws.
                Err(RibberinkError::Fit(FitError::TooFewPoints { .. })) => None,
                Err(RibberinkError::X(m)) => return Err(runs_error(q, m)),
                Err(RibberinkError::Fit(e)) => return Err(runs_error(q, e.to_string())),
            }
        }
        FitLaw::ZeroCrossing => {
            let points: Vec<_> = groups.iter().flat_map(|(_, ps)| ps.clone()).collect();
            let c = group_crossing(&points, q.x).map_err(|m| runs_error(q, m))?;
            match c.line {
                Ok(l) => {
                    let bare = |value| Parameter { value, ci95: None };
                    Some((
                        vec![
                            ("x0".to_string(), with_ci(l.x0, l.standard_error, l.dof)),
                            ("slope".to_string(), bare(l.line.slope)),
                            ("intercept".to_string(), bare(l.line.intercept)),
                        ],
                        c.n,
                    ))
                }
                Err(_) => None,
            }
        }
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// As jq wrote Fig. 3.8's cells: 0.75284 ± 0.06163 to 4 decimals, a bare slope to 3.
    #[test]
    fn values_round_as_jq_did() {
        let p = Parameter {
            value: 0.752_84,
            ci95: Some(0.061_63),
        };
        assert_eq!(value(p, 4), "0.7528 ± 0.0616");
        let slope = Parameter {
            value: 1.963_7,
            ci95: None,
        };
        assert_eq!(value(slope, 3), "1.964");
    }

    /// By hand: y = 2 (x − 1.5) ± 0.1 at x = 1 and x = 3 (two runs each): the line is
    /// intercept a = −3, slope b = 2, x0 = 1.5; s² = 4 × 0.01 / (4 − 2) = 0.02. With x̄ = 2,
    /// Sxx = 4: var a = s² (1/4 + x̄²/Sxx) = 0.025, var b = s²/Sxx = 0.005, cov = −s² x̄/Sxx
    /// = −0.01. The delta method with g = (−1/b, a/b²) = (−0.5, −0.75): var x0 = 0.25 ·
    /// 0.025 + 2 · 0.375 · (−0.01) + 0.5625 · 0.005 = 0.0015625, and the half-width is
    /// t(0.975, 2) √var x0 = 4.303 × 0.0395. The tolerance is rounding (1e-12).
    #[test]
    fn the_zero_crossing_fit_gives_x0_with_its_interval_and_the_bare_slope() {
        use crate::figure::testing::unnamed as point;
        let groups = vec![(
            String::new(),
            vec![point("1", &[-0.9, -1.1]), point("3", &[3.1, 2.9])],
        )];
        let q = Query {
            dirs: &[],
            x: "u",
            y: "q",
            group: None,
            period: None,
        };
        let (params, n) = fit(FitLaw::ZeroCrossing, &q, &groups).unwrap().unwrap();
        assert_eq!(n, 4);
        let get = |k: &str| params.iter().find(|p| p.0 == k).unwrap().1;
        assert!((get("x0").value - 1.5).abs() < 1e-12);
        assert!((get("slope").value - 2.0).abs() < 1e-12 && get("slope").ci95.is_none());
        assert!((get("intercept").value + 3.0).abs() < 1e-12);
        let se = 0.001_562_5_f64.sqrt();
        let h = get("x0").ci95.unwrap();
        assert!((h - 4.303 * se).abs() < 1e-12, "{h}");
        // Too few runs: no table.
        let one = vec![(String::new(), vec![point("1", &[1.0, 2.0])])];
        assert!(fit(FitLaw::ZeroCrossing, &q, &one).unwrap().is_none());
    }

    /// By hand: group 90 has y = 0.4 α exactly and group 0 y = 0.6 α exactly, at α = 5°
    /// and 10° (two runs each), so k@90 = 0.4 and k@0 = 0.6 with zero scatter; over every
    /// run the least-squares k through the origin is Σαy / Σα² = 0.5 (equal α in both
    /// groups), n = 8. A group of one run fits no line of its own: no k@ for it.
    #[test]
    fn the_eq_4_2_fit_gives_k_over_every_run_and_per_group() {
        use crate::figure::testing::unnamed as point;
        let at = |k: f64, deg: f64| k * deg.to_radians();
        let group = |k: f64| {
            vec![
                point("5", &[at(k, 5.0), at(k, 5.0)]),
                point("10", &[at(k, 10.0), at(k, 10.0)]),
            ]
        };
        let mut groups = vec![
            ("0".to_string(), group(0.6)),
            ("90".to_string(), group(0.4)),
        ];
        let q = Query {
            dirs: &[],
            x: "domain.alpha_deg",
            y: "transverse_fraction",
            group: Some("forcing.eq_2_1.phi_deg"),
            period: None,
        };
        let (params, n) = fit(FitLaw::Eq42, &q, &groups).unwrap().unwrap();
        let get = |k: &str| params.iter().find(|p| p.0 == k).map(|p| p.1);
        assert_eq!(n, 8);
        assert!((get("k").unwrap().value - 0.5).abs() < 1e-12);
        assert!((get("k@0").unwrap().value - 0.6).abs() < 1e-12);
        assert!((get("k@90").unwrap().value - 0.4).abs() < 1e-12);
        groups.push(("45".to_string(), vec![point("5", &[at(0.5, 5.0)])]));
        let (params, _) = fit(FitLaw::Eq42, &q, &groups).unwrap().unwrap();
        assert!(params.iter().all(|p| p.0 != "k@45"), "one run, no line");
    }

    /// Means made by the law itself, twice Ribberink's m at θc = 0.08: the fit gives back
    /// θc = 0.08 and m = 22 with no misfit (to the golden-section search's 1e-9 of the θc
    /// range, 1e-6 here), and with m held at 11 a worse fit. One U_max fixes no fit.
    #[test]
    fn the_ribberink_fit_recovers_the_threshold_and_coefficient_it_was_made_with() {
        use crate::figure::testing::unnamed as point;
        use crate::theory::quasi_steady::king_ribberink_transport;
        let made = |u: f64| 2.0 * king_ribberink_transport(u, 0.08).unwrap();
        let points: Vec<Point> = [0.7, 0.9, 1.1, 1.3]
            .iter()
            .map(|&u| point(&u.to_string(), &[made(u), made(u)]))
            .collect();
        let q = Query {
            dirs: &[],
            x: "forcing.sine.u_max_m_s",
            y: "half_period_transport_kg_m",
            group: None,
            period: None,
        };
        let groups = vec![(String::new(), points.clone())];
        let (params, n) = fit(FitLaw::Ribberink, &q, &groups).unwrap().unwrap();
        let get = |k: &str| params.iter().find(|p| p.0 == k).unwrap().1.value;
        assert_eq!(n, 4, "four U_max");
        assert!((get("theta_c") - 0.08).abs() < 1e-6, "{}", get("theta_c"));
        assert!((get("m") - 22.0).abs() < 1e-3, "{}", get("m"));
        assert!(get("relative_rms") < 1e-6);
        assert!(
            get("relative_rms@m_11") > 0.01,
            "m = 11 cannot fit m = 22's data"
        );
        let one = vec![(String::new(), points[..1].to_vec())];
        assert!(fit(FitLaw::Ribberink, &q, &one).unwrap().is_none());
    }
}
