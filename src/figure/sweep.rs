//! A sweep table: one row per value of a campaign's swept key, the mean over seeds beside a
//! closed-form stand-in at the same x, and ratios to the flat case (x = `flat`) of the
//! means and per seed (seed Fig. 4.2 bottom: King's pulse over a sloping bed).
//!
//! The per-seed ratio pairs each run with the run at x = `flat` of the same seed, which
//! shares its bed: the mean and 95 % half-width over seeds of those ratios take out the
//! bed-to-bed scatter that a ratio of two means carries (spec/figures.md).

use super::spec::{Reference, SweepCell, SweepColumn, SweepSpec};
use super::FigureError;
use crate::campaign::summarise::Point;
use crate::io::table_text::{fixed, markdown_table, mean_ci_n, MISSING};
use crate::observe::stats::mean_ci;
use crate::theory::bed_frame::Slope;
use crate::theory::input::SubmergedGrain;
use crate::theory::quasi_steady::HalfSinePulse;
use crate::theory::shields::critical_shields_ratio;
use crate::theory::transport_laws::BedloadLaw;
use std::path::Path;

/// The stand-in at x: its θc and its transport.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Stand {
    pub theta_c: f64,
    pub value: f64,
}

/// The stand-in at `x`: degrees of along-flow slope for the King pulse on a slope, U_max
/// (m/s) for the King pulse on a flat bed.
pub fn stand_in(reference: &Reference, x: f64) -> Result<Stand, String> {
    match *reference {
        Reference::KingPulseOnSlope {
            u_max_m_s,
            period_s,
            roughness_ratio,
            diameter_m,
            grain_density_kg_m3,
            fluid_density_kg_m3,
            gravity_m_s2,
            repose_deg,
            theta_c0,
        } => {
            // Eq 4.13 is written for offshore flow (β > 0 lowers θc); an onshore pulse over
            // β takes θc at −β, so an uphill pulse raises it.
            let slope = Slope::from_degrees(0.0, -x).map_err(|e| e.to_string())?;
            let ratio = critical_shields_ratio(&slope, repose_deg.to_radians())
                .map_err(|e| e.to_string())?;
            let theta_c = ratio * theta_c0;
            let grain = [
                diameter_m,
                grain_density_kg_m3,
                fluid_density_kg_m3,
                gravity_m_s2,
            ];
            let pulse = [u_max_m_s, period_s, roughness_ratio];
            ribberink_pulse(pulse, grain, theta_c)
        }
        Reference::KingPulse {
            period_s,
            roughness_ratio,
            diameter_m,
            grain_density_kg_m3,
            fluid_density_kg_m3,
            gravity_m_s2,
            theta_c,
        } => {
            let grain = [
                diameter_m,
                grain_density_kg_m3,
                fluid_density_kg_m3,
                gravity_m_s2,
            ];
            ribberink_pulse([x, period_s, roughness_ratio], grain, theta_c)
        }
    }
}

/// Ribberink's transport of the pulse `[u_max, period, k_s / D]` over the grain
/// `[D, ρs, ρ, g]` with threshold `theta_c`.
fn ribberink_pulse(pulse: [f64; 3], grain: [f64; 4], theta_c: f64) -> Result<Stand, String> {
    let [u_max, period, roughness_ratio] = pulse;
    let [d, rho_s, rho, g] = grain;
    let grain = SubmergedGrain::new(d, rho_s, rho, g).map_err(|e| e.to_string())?;
    let pulse =
        HalfSinePulse::new(u_max, period, roughness_ratio * d).map_err(|e| e.to_string())?;
    let value = pulse
        .transport(BedloadLaw::Ribberink1998 { theta_c }, grain)
        .map_err(|e| e.to_string())?
        .transport_kg_m;
    Ok(Stand { theta_c, value })
}

/// Per seed, each run's value over the value of the run at the flat x with the same seed
/// (runs named `…seed=N`, as campaigns name them); runs whose seed has no flat run drop out.
pub fn paired_over_flat(point: &Point, flat: &Point) -> Vec<f64> {
    let seed = |name: &str| name.rsplit_once("seed=").map(|(_, s)| s.to_string());
    point
        .runs
        .iter()
        .zip(&point.values)
        .filter_map(|(name, v)| {
            let s = seed(name)?;
            let k = flat
                .runs
                .iter()
                .position(|f| seed(f).as_deref() == Some(s.as_str()))?;
            Some(v / flat.values[k])
        })
        .collect()
}

/// `m ± c` (`decimals` fixed) over seeds of [`paired_over_flat`]'s ratios of `point` to
/// `flat`, `m` for one seed, `—` without a pair.
pub fn paired_cell(point: Option<&Point>, flat: Option<&Point>, decimals: usize) -> String {
    let ratios = match (point, flat) {
        (Some(p), Some(f)) => paired_over_flat(p, f),
        _ => Vec::new(),
    };
    if ratios.is_empty() {
        return MISSING.into();
    }
    match mean_ci(&ratios) {
        (m, Some(ci)) => format!("{} ± {}", fixed(m, decimals), fixed(ci, decimals)),
        (m, None) => fixed(m, decimals),
    }
}

/// The table as Markdown from the pooled campaign folders under `dir`.
pub fn render(dir: &Path, spec: &SweepSpec) -> Result<String, FigureError> {
    let spec_err = |m: String| super::spec_error(dir, m);
    let points: Vec<Point> =
        super::summarise(dir, &spec.runs, &spec.x, &spec.y, None, spec.period)?
            .into_iter()
            .flat_map(|(_, p)| p)
            .collect();
    let number = |p: &Point| {
        p.x.parse::<f64>()
            .map_err(|_| spec_err(format!("{} = {:?} is not a number", spec.x, p.x)))
    };
    let flat = points
        .iter()
        .find(|p| p.x.parse::<f64>().ok() == Some(spec.flat));
    // The stand-in at the flat x only where a column divides by it (a U_max sweep has no
    // flat case, and the stand-in at x = 0 would be out of range).
    let needs_flat = spec
        .columns
        .iter()
        .any(|c| c.cell == SweepCell::ReferenceOverFlat);
    let stand_flat = match &spec.reference {
        Some(r) if needs_flat => Some(stand_in(r, spec.flat).map_err(spec_err)?),
        _ => None,
    };
    let mut rows = Vec::new();
    for p in &points {
        let x = number(p)?;
        let stand = spec
            .reference
            .as_ref()
            .map(|r| stand_in(r, x).map_err(spec_err))
            .transpose()?;
        let cells: Result<Vec<String>, FigureError> = spec
            .columns
            .iter()
            .map(|c| {
                cell(c, p, flat, stand, stand_flat, &spec.x_suffix).ok_or_else(|| {
                    spec_err(format!("column {:?} needs a [sweep.reference]", c.cell))
                })
            })
            .collect();
        rows.push(cells?);
    }
    Ok(markdown_table(&spec.header, &rows))
}

/// One cell; `None` when the column needs a stand-in and the table has none.
fn cell(
    c: &SweepColumn,
    p: &Point,
    flat: Option<&Point>,
    stand: Option<Stand>,
    stand_flat: Option<Stand>,
    suffix: &str,
) -> Option<String> {
    let d = c.decimals;
    Some(match c.cell {
        SweepCell::X => format!("{}{suffix}", p.x),
        SweepCell::MeanCiN => mean_ci_n(p.mean, p.ci95, p.values.len(), d),
        SweepCell::ThetaC => fixed(stand?.theta_c, d),
        SweepCell::Reference => fixed(stand?.value, d),
        SweepCell::OverReference => fixed(p.mean / stand?.value, d),
        SweepCell::OverFlat => flat.map_or(MISSING.into(), |f| fixed(p.mean / f.mean, d)),
        SweepCell::PairedOverFlat => paired_cell(Some(p), flat, d),
        SweepCell::ReferenceOverFlat => fixed(stand?.value / stand_flat?.value, d),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    use crate::figure::testing::point;

    /// By hand: seeds 1 and 3 have flat runs (2.0 and 4.0), seed 2 has none; the ratios
    /// are 3/2 and 2/4, in the point's run order.
    #[test]
    fn pairs_each_run_with_the_flat_run_of_its_seed() {
        let p = point(
            "5",
            &[
                ("beta_deg=5,seed=1", 3.0),
                ("beta_deg=5,seed=2", 9.0),
                ("beta_deg=5,seed=3", 2.0),
            ],
        );
        let flat = point(
            "0",
            &[("beta_deg=0,seed=3", 4.0), ("beta_deg=0,seed=1", 2.0)],
        );
        assert_eq!(paired_over_flat(&p, &flat), vec![1.5, 0.5]);
    }

    /// Fig. 4.2's stand-in: King's 1.1 m/s pulse, θc0 = 0.05, Φ = 26°.
    fn king_on_slope() -> Reference {
        Reference::KingPulseOnSlope {
            u_max_m_s: 1.1,
            period_s: 5.0,
            roughness_ratio: 2.5,
            diameter_m: 0.0011,
            grain_density_kg_m3: 2650.0,
            fluid_density_kg_m3: 1024.76,
            gravity_m_s2: 9.81,
            repose_deg: 26.0,
            theta_c0: 0.05,
        }
    }

    /// The flat bed's stand-in is the pulse with θc0 itself; a slope the pulse runs down
    /// (x < 0, θc of eq 4.13 at +10°) lowers θc and raises the transport, uphill the reverse.
    #[test]
    fn the_king_stand_in_moves_theta_c_as_eq_4_13_at_minus_beta() {
        let r = king_on_slope();
        let flat = stand_in(&r, 0.0).unwrap();
        assert_eq!(flat.theta_c, 0.05);
        let (down, up) = (stand_in(&r, -10.0).unwrap(), stand_in(&r, 10.0).unwrap());
        // Eq 4.13 at α = 0: θc/θc0 = cos β (1 − tan β / tan Φ) for flow down a slope β > 0
        // (written here at −x).
        let b = 10f64.to_radians();
        let want = b.cos() * (1.0 - b.tan() / 26f64.to_radians().tan());
        assert!(
            (down.theta_c / 0.05 - want).abs() < 1e-12,
            "{}",
            down.theta_c
        );
        assert!(down.value > flat.value && flat.value > up.value);
        assert!(up.theta_c > 0.05);
    }

    /// The flat-bed pulse against U_max: at 1.1 m/s the on-slope stand-in at β = 0 to the
    /// bit (the same law and constants), and `king_ribberink_transport` (the `--fit
    /// ribberink` reference, written separately) at every Fig. 3.3 U_max; 1.038 kg/m at
    /// 1.1 m/s (spec/transport-laws.md).
    #[test]
    fn the_flat_king_stand_in_is_the_slope_one_at_zero_and_the_fit_reference() {
        let r = Reference::KingPulse {
            period_s: 5.0,
            roughness_ratio: 2.5,
            diameter_m: 0.0011,
            grain_density_kg_m3: 2650.0,
            fluid_density_kg_m3: 1024.76,
            gravity_m_s2: 9.81,
            theta_c: 0.05,
        };
        let slope = king_on_slope();
        assert_eq!(stand_in(&r, 1.1).unwrap(), stand_in(&slope, 0.0).unwrap());
        for u in [0.6, 0.7, 0.8, 0.9, 1.0, 1.1, 1.2] {
            let want = crate::theory::quasi_steady::king_ribberink_transport(u, 0.05).unwrap();
            assert_eq!(stand_in(&r, u).unwrap().value, want, "U_max {u}");
        }
        assert!((stand_in(&r, 1.1).unwrap().value - 1.038).abs() < 5e-4);
    }
}
