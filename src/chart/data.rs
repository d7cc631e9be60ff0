//! Reading what the figures draw: CSV columns, the scene copy of a run folder (wave
//! period, box length) and fluid profiles; the VTK grain frames are read beside their
//! writer (`io::vtk`). Every failure names the file and the field.

use super::ChartError;
use std::path::Path;

/// Columns of a CSV file, by header name ([`crate::io::columns::read`]).
pub fn read_columns(path: &Path, names: &[&str]) -> Result<Vec<Vec<f64>>, ChartError> {
    crate::io::columns::read(path, names).map_err(ChartError)
}

/// The scene copy `surfdem run` leaves in its folder (`scene.toml`), read by the scene
/// loader as every reader of scene files does; `None` if missing or unreadable.
fn scene(dir: &Path) -> Option<crate::scene::file::SceneFile> {
    crate::scene::load(&dir.join("scene.toml"))
        .ok()
        .map(|s| s.file)
}

/// The folder's name for titles (`.` resolved).
pub fn folder_name(dir: &Path) -> String {
    std::fs::canonicalize(dir)
        .ok()
        .and_then(|p| p.file_name().map(|n| n.to_string_lossy().into_owned()))
        .unwrap_or_else(|| dir.display().to_string())
}

/// The wave period (s) of the run's forcing; `None` for forcing without one (steady, time
/// series) or without a scene copy.
pub fn wave_period(dir: &Path) -> Option<f64> {
    scene(dir)?.forcing?.period_s()
}

/// `domain.lx_m` of the run's scene copy.
pub fn box_length(dir: &Path) -> Option<f64> {
    Some(scene(dir)?.domain.lx_m)
}

/// The fluid column at one output time.
pub struct Profile {
    pub t: f64,
    /// Slab centres (m).
    pub z: Vec<f64>,
    pub u: Vec<f64>,
    pub concentration: Vec<f64>,
}

/// Every profile of profiles.csv, in time order.
pub fn profiles(path: &Path) -> Result<Vec<Profile>, ChartError> {
    let c = read_columns(path, &["t_s", "z_m", "u_fluid_m_s", "concentration"])?;
    let mut out: Vec<Profile> = Vec::new();
    for (((&t, &z), &u), &n) in c[0].iter().zip(&c[1]).zip(&c[2]).zip(&c[3]) {
        if out.last().is_none_or(|p| p.t != t) {
            out.push(Profile {
                t,
                z: Vec::new(),
                u: Vec::new(),
                concentration: Vec::new(),
            });
        }
        let p = out.last_mut().expect("pushed above");
        p.z.push(z);
        p.u.push(u);
        p.concentration.push(n);
    }
    Ok(out)
}
