//! flux.svg from a run folder: u∞, a∞ and the bedload flux q_x against time, stacked
//! (as seed Fig. 3.6).

use super::xy::{self, Chart, Mark, Series};
use super::ChartError;
use super::{data, output, style};
use std::path::{Path, PathBuf};

pub fn figure(dir: &Path, name: &str) -> Result<Vec<PathBuf>, ChartError> {
    let path = dir.join("flux.csv");
    let c = data::read_columns(&path, &["t_s", "u_inf_m_s", "a_inf_x_m_s2", "q_x_kg_m_s"])?;
    let panels = [
        ("u∞ (m s⁻¹)", "u∞: free stream (forcing)", &c[1]),
        ("a∞ (m s⁻²)", "a∞ = du∞/dt (forcing)", &c[2]),
        ("q_x (kg m⁻¹ s⁻¹)", "q_x: bedload flux (simulated)", &c[3]),
    ];
    let svg = dir.join("flux.svg");
    output::save(&svg, (1000, 960), |root| {
        let title = format!("Free stream and bedload flux against time ({name})");
        let area = root
            .titled(&title, style::title())
            .map_err(|e| e.to_string())?;
        for (k, (a, (y_label, label, y))) in
            area.split_evenly((3, 1)).iter().zip(panels).enumerate()
        {
            let mut chart = Chart::new("t (s)", y_label);
            chart.series.push(Series {
                label: label.into(),
                colour: style::colour(k),
                mark: Mark::Line,
                points: c[0].iter().copied().zip(y.iter().copied()).collect(),
            });
            xy::draw(a, &chart)?;
        }
        Ok(())
    })
}
