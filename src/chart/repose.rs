//! Seed Fig. 5.4 from `surfdem repose` folders: critical angle against sphericity, every
//! run (hollow circles), the mean ± one standard deviation per shape, and the seed's two
//! quoted values (triangles). Runs that held to `max_deg` (no critical angle) are left out.

use super::xy::{self, Chart, Mark, Reference, Series};
use super::ChartError;
use super::{data, output, style};
use std::path::{Path, PathBuf};

/// The seed's values (§5.5.1, §5.5.1.1): (sphericity, critical angle in degrees).
const SEED_ANGLES: [(f64, f64); 2] = [(1.0, 26.0), (0.798, 32.9)];

pub fn figure(csv_paths: &[PathBuf], svg: &Path) -> Result<Vec<PathBuf>, ChartError> {
    // Every run of every file, in order (several folders pool into one figure).
    let mut runs: Vec<(f64, f64)> = Vec::new();
    for path in csv_paths {
        let c = data::read_columns(path, &["sphericity", "critical_angle_deg"])?;
        runs.extend(
            c[0].iter()
                .zip(&c[1])
                .filter(|(_, a)| a.is_finite())
                .map(|(&s, &a)| (s, a)),
        );
    }
    if runs.is_empty() {
        let names: Vec<String> = csv_paths.iter().map(|p| p.display().to_string()).collect();
        return Err(ChartError(format!(
            "{}: no run has a critical angle (every bed held to max_deg)",
            names.join(", ")
        )));
    }
    let mut shapes: Vec<f64> = runs.iter().map(|r| r.0).collect();
    shapes.sort_by(f64::total_cmp);
    shapes.dedup();
    let (mut means, mut sd) = (Vec::new(), Vec::new());
    for &x in &shapes {
        let a: Vec<f64> = runs.iter().filter(|r| r.0 == x).map(|r| r.1).collect();
        let n = a.len() as f64;
        let mean = a.iter().sum::<f64>() / n;
        let var = a.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / (n - 1.0).max(1.0);
        means.push((x, mean));
        sd.push((a.len() > 1).then(|| var.sqrt()));
    }
    let mut chart = Chart::new("Wadell sphericity S", "critical angle (°)");
    chart.title = Some("Critical angle of repose against sphericity (seed Fig. 5.4)".into());
    chart.series = vec![
        Series {
            label: "single runs".into(),
            colour: style::colour(0),
            mark: Mark::Runs,
            points: runs,
        },
        Series {
            label: "mean ± sd".into(),
            colour: style::colour(1),
            mark: Mark::Means(sd),
            points: means,
        },
    ];
    chart.references.push(Reference::Points {
        label: "seed §5.5 (26° spheres, 32.9° at S = 0.8)".into(),
        points: SEED_ANGLES.to_vec(),
    });
    output::save(svg, (900, 640), |root| xy::draw(root, &chart))
}
