//! The files a run writes, as `.part` files until the run completes (see `run`).

use super::{RunError, RunOptions, Steps};
use crate::engine::World;
use crate::forcing::Forcing;
use crate::observe::measure::{bedload_flux, grain_velocity_profile, sheet_thickness};
use crate::observe::periods::Sample;
use crate::observe::sorting::{mobile_grains, sheet_median_diameter, sorting_index, Grain};
use crate::sim::Model;
use std::fs::{File, OpenOptions};
use std::io::{BufWriter, Seek, SeekFrom, Write};
use std::path::{Path, PathBuf};

const FLUX_HEADER: &str = "t_s,u_inf_m_s,v_inf_m_s,a_inf_x_m_s2,a_inf_y_m_s2,q_x_kg_m_s,q_y_kg_m_s,bed_level_m,sheet_thickness_m,max_overlap_fraction,active_contacts,sorting_index,sheet_median_diameter_m";
const PROFILE_HEADER: &str =
    "t_s,z_m,u_fluid_m_s,v_fluid_m_s,concentration,grain_u_m_s,grain_v_m_s,eddy_viscosity_m2_s";
const TRACE_HEADER: &str =
    "t_s,id,x_m,y_m,z_m,vx_m_s,vy_m_s,vz_m_s,wx_rad_s,wy_rad_s,wz_rad_s,qw,qx,qy,qz";
/// Final names a run may leave in its folder; a folder holding any of them is not reused.
const RESULTS: [&str; 5] = [
    "flux.csv",
    "profiles.csv",
    "trace.csv",
    "summary.json",
    "grains.pvd",
];

/// A partial output file.
struct Part {
    name: &'static str,
    path: PathBuf,
    writer: BufWriter<File>,
}

impl Part {
    fn create(dir: &Path, name: &'static str, header: &str) -> Result<Part, RunError> {
        let path = dir.join(format!("{name}.part"));
        let file = File::create(&path).map_err(|e| RunError::io(&path, e))?;
        let mut part = Part {
            name,
            path,
            writer: BufWriter::new(file),
        };
        writeln!(part.writer, "{header}").map_err(|e| RunError::io(&part.path, e))?;
        Ok(part)
    }

    /// Reopens a partial output truncated to its checkpointed length.
    fn reopen(dir: &Path, name: &'static str, lengths: &[(String, u64)]) -> Result<Part, RunError> {
        let path = dir.join(format!("{name}.part"));
        let len = lengths
            .iter()
            .find(|(n, _)| n == name)
            .map(|l| l.1)
            .ok_or_else(|| RunError::io(&path, "the checkpoint does not know this output"))?;
        let mut file = OpenOptions::new()
            .write(true)
            .open(&path)
            .map_err(|e| RunError::io(&path, format!("cannot resume: {e}")))?;
        file.set_len(len).map_err(|e| RunError::io(&path, e))?;
        file.seek(SeekFrom::End(0))
            .map_err(|e| RunError::io(&path, e))?;
        Ok(Part {
            name,
            path,
            writer: BufWriter::new(file),
        })
    }

    fn len(&mut self) -> Result<u64, RunError> {
        self.writer
            .flush()
            .map_err(|e| RunError::io(&self.path, e))?;
        self.writer
            .get_mut()
            .stream_position()
            .map_err(|e| RunError::io(&self.path, e))
    }

    fn finish(mut self, dir: &Path) -> Result<(), RunError> {
        self.writer
            .flush()
            .map_err(|e| RunError::io(&self.path, e))?;
        std::fs::rename(&self.path, dir.join(self.name)).map_err(|e| RunError::io(&self.path, e))
    }
}

/// Creates `out` if needed and refuses a folder that already holds results.
pub fn prepare_folder(out: &Path) -> Result<(), RunError> {
    std::fs::create_dir_all(out).map_err(|e| RunError::io(out, e))?;
    if let Some(name) = RESULTS.iter().find(|n| out.join(n).exists()) {
        return Err(RunError::io(out, format!("already holds results ({name}): choose another --out or remove them (nothing was written)")));
    }
    Ok(())
}

/// All outputs of a run.
pub struct Outputs {
    dir: PathBuf,
    flux: Part,
    profiles: Option<Part>,
    trace: Option<Part>,
    vtk: Option<Vec<(f64, String)>>,
    grain_velocity: Vec<[f64; 2]>,
    grain_volume: Vec<f64>,
    /// Scratch of the sorting measures (observe/sorting.rs), filled at each flux row.
    grains: Vec<Grain>,
    diameters: Vec<f64>,
}

macro_rules! w {
    ($part:expr, $($arg:tt)*) => {
        writeln!($part.writer, $($arg)*).map_err(|e| RunError::io(&$part.path, e))
    };
}

impl Outputs {
    fn new(
        dir: &Path,
        model: &Model,
        parts: [Option<Part>; 3],
        vtk: Option<Vec<(f64, String)>>,
    ) -> Outputs {
        let n = model.column().map_or(0, |c| c.len());
        let [flux, profiles, trace] = parts;
        Outputs {
            dir: dir.to_path_buf(),
            flux: flux.expect("flux.csv is always written"),
            profiles,
            trace,
            vtk,
            grain_velocity: vec![[0.0; 2]; n],
            grain_volume: vec![0.0; n],
            grains: Vec::new(),
            diameters: Vec::new(),
        }
    }

    /// The CSV parts this model writes (flux always, profiles with a fluid column, the
    /// trace on request with grains), each opened by `open(name, header)`.
    fn parts(
        model: &Model,
        trace: bool,
        open: impl Fn(&'static str, &str) -> Result<Part, RunError>,
    ) -> Result<[Option<Part>; 3], RunError> {
        Ok([
            Some(open("flux.csv", FLUX_HEADER)?),
            model
                .column()
                .map(|_| open("profiles.csv", PROFILE_HEADER))
                .transpose()?,
            (trace && model.world().is_some())
                .then(|| open("trace.csv", TRACE_HEADER))
                .transpose()?,
        ])
    }

    pub fn create(dir: &Path, model: &Model, options: RunOptions) -> Result<Outputs, RunError> {
        let parts = Self::parts(model, options.trace, |name, header| {
            Part::create(dir, name, header)
        })?;
        let vtk = (options.vtk && model.world().is_some()).then(Vec::new);
        if vtk.is_some() {
            std::fs::create_dir_all(dir.join("vtk")).map_err(|e| RunError::io(dir, e))?;
        }
        Ok(Outputs::new(dir, model, parts, vtk))
    }

    /// The outputs of a checkpointed run: each partial file truncated to its length in
    /// `lengths`; `trace` as the run chose; `vtk` the frames written so far, if any.
    pub fn reopen(
        dir: &Path,
        model: &Model,
        lengths: &[(String, u64)],
        trace: bool,
        vtk: Option<Vec<(f64, String)>>,
    ) -> Result<Outputs, RunError> {
        let parts = Self::parts(model, trace, |name, _| Part::reopen(dir, name, lengths))?;
        let vtk = vtk.filter(|_| model.world().is_some());
        Ok(Outputs::new(dir, model, parts, vtk))
    }

    /// Byte lengths of the partial outputs (flushed).
    pub fn lengths(&mut self) -> Result<Vec<(String, u64)>, RunError> {
        let mut out = vec![(self.flux.name.to_string(), self.flux.len()?)];
        for p in [self.profiles.as_mut(), self.trace.as_mut()]
            .into_iter()
            .flatten()
        {
            out.push((p.name.to_string(), p.len()?));
        }
        Ok(out)
    }

    pub fn vtk_frames(&self) -> Vec<(f64, String)> {
        self.vtk.clone().unwrap_or_default()
    }

    /// Writes whatever is due at `step`: the flux row (and its statistics sample), the
    /// profiles, the trace rows and a VTK frame.
    pub fn record(
        &mut self,
        step: u64,
        steps: &Steps,
        model: &Model,
        forcing: Option<&Forcing>,
        samples: &mut Vec<Sample>,
    ) -> Result<(), RunError> {
        if step.is_multiple_of(steps.output) {
            samples.push(self.flux_row(model, forcing)?);
        }
        if step.is_multiple_of(steps.profile) {
            self.profile_rows(model)?;
        }
        if let (Some(world), true) = (model.world(), step.is_multiple_of(steps.trace)) {
            self.trace_rows(model.time(), world)?;
            self.vtk_frame(step, model.time(), world)?;
        }
        Ok(())
    }

    /// One flux.csv row; its sample for the per-period statistics.
    fn flux_row(&mut self, model: &Model, forcing: Option<&Forcing>) -> Result<Sample, RunError> {
        let t = model.time();
        let (u, a) = forcing.map_or(([0.0; 2], [0.0; 2]), |f| (f.velocity(t), f.acceleration(t)));
        let q = model.world().map_or([0.0; 2], bedload_flux);
        let z0 = model.bed_level().unwrap_or(0.0);
        let thickness = match (model.column(), model.world()) {
            (Some(c), Some(_)) => sheet_thickness(c.concentration(), c.thickness(), z0),
            _ => 0.0,
        };
        let (overlap, contacts) = model.world().map_or((0.0, 0), |w| {
            (w.stats().max_overlap_fraction, w.active_contacts())
        });
        let (sorting, sheet_d50) = match model.world() {
            Some(w) => {
                mobile_grains(w, &mut self.grains);
                let top = z0 + thickness;
                let d50 = sheet_median_diameter(&self.grains, z0, top, &mut self.diameters);
                (sorting_index(&self.grains), d50)
            }
            None => (0.0, 0.0),
        };
        w!(
            self.flux,
            "{t},{},{},{},{},{},{},{z0},{thickness},{overlap},{contacts},{sorting},{sheet_d50}",
            u[0],
            u[1],
            a[0],
            a[1],
            q[0],
            q[1]
        )?;
        Ok(Sample {
            t,
            u: u[0],
            a: a[0],
            q: q[0],
            q_y: q[1],
            sorting,
            sheet_d50,
        })
    }

    /// profiles.csv rows, one a slab (with a column).
    fn profile_rows(&mut self, model: &Model) -> Result<(), RunError> {
        let (Some(part), Some(column)) = (self.profiles.as_mut(), model.column()) else {
            return Ok(());
        };
        let t = model.time();
        let (n, h) = (column.len(), column.thickness());
        if let Some(world) = model.world() {
            grain_velocity_profile(
                world,
                h,
                n,
                &mut self.grain_velocity,
                &mut self.grain_volume,
            );
        }
        let (u, v, c, nu) = (
            column.velocity(0),
            column.velocity(1),
            column.concentration(),
            column.effective_viscosity(),
        );
        for i in 0..n {
            let g = self.grain_velocity[i];
            w!(
                part,
                "{t},{},{},{},{},{},{},{}",
                column.z_centre(i),
                u[i],
                v[i],
                c[i],
                g[0],
                g[1],
                nu[i]
            )?;
        }
        Ok(())
    }

    /// trace.csv rows, one a body (when tracing).
    fn trace_rows(&mut self, t: f64, world: &World) -> Result<(), RunError> {
        let Some(part) = self.trace.as_mut() else {
            return Ok(());
        };
        for b in 0..world.len() {
            let (p, v, om, q) = (
                world.position(b),
                world.velocity(b),
                world.omega(b),
                world.orientation(b),
            );
            let q = q.quaternion();
            w!(
                part,
                "{t},{b},{},{},{},{},{},{},{},{},{},{},{},{},{}",
                p.x,
                p.y,
                p.z,
                v.x,
                v.y,
                v.z,
                om.x,
                om.y,
                om.z,
                q.w,
                q.i,
                q.j,
                q.k
            )?;
        }
        Ok(())
    }

    /// A VTK frame of the grains (when asked for).
    fn vtk_frame(&mut self, step: u64, t: f64, world: &World) -> Result<(), RunError> {
        let Some(frames) = self.vtk.as_mut() else {
            return Ok(());
        };
        let name = format!("vtk/grains_{step:010}.vtk");
        crate::io::vtk::write_grains(&self.dir.join(&name), world)
            .map_err(|e| RunError::io(&self.dir.join(&name), e))?;
        frames.push((t, name));
        Ok(())
    }

    /// Renames the partial outputs, writes summary.json and the VTK index.
    pub fn finish(self, summary: &serde_json::Value) -> Result<(), RunError> {
        let dir = self.dir.clone();
        if let Some(frames) = &self.vtk {
            crate::io::vtk::write_index(&dir.join("grains.pvd"), frames)
                .map_err(|e| RunError::io(&dir.join("grains.pvd"), e))?;
        }
        self.flux.finish(&dir)?;
        for p in [self.profiles, self.trace].into_iter().flatten() {
            p.finish(&dir)?;
        }
        write_summary(&dir, summary)
    }
}

/// Writes `dir/summary.json` (through a temporary file and a rename).
pub fn write_summary(dir: &Path, summary: &serde_json::Value) -> Result<(), RunError> {
    let text = serde_json::to_string_pretty(summary).expect("JSON values always serialise");
    let path = dir.join("summary.json");
    crate::io::write_atomic(&path, text + "\n").map_err(|e| RunError::io(&path, e))
}
