//! The physically meaningful range of every numeric scene key (spec/scene.md, "Ranges"):
//! one table, checked by `Scene::new` and listed in the spec (a test keeps the two equal).
//! The bounds keep a scene within what the model means (grains of sand in a surf-zone
//! boundary layer) and within what fits in memory and time; values outside them are
//! refused with the key, the value, the range and its unit.

use super::load::{LoadedScene, SceneError};
use crate::forcing::MAX_SPEED_M_S;
use crate::validate::OutOfRange;

/// An interval of allowed values, with its unit and the reason for its bounds.
#[derive(Debug, Clone, Copy)]
pub struct Limit {
    pub key: &'static str,
    pub lo: f64,
    /// The lower bound itself is excluded (e.g. "> 0").
    pub lo_open: bool,
    pub hi: f64,
    pub unit: &'static str,
    pub why: &'static str,
}

const fn open(key: &'static str, lo: f64, hi: f64, unit: &'static str, why: &'static str) -> Limit {
    Limit {
        key,
        lo,
        lo_open: true,
        hi,
        unit,
        why,
    }
}

const fn closed(
    key: &'static str,
    lo: f64,
    hi: f64,
    unit: &'static str,
    why: &'static str,
) -> Limit {
    Limit {
        key,
        lo,
        lo_open: false,
        hi,
        unit,
        why,
    }
}

const DAY: &str =
    "a day of simulated time is beyond any campaign (`surfdem check` prints the cost)";
const SAND: &str = "grains of sand: 1 µm to 10 cm";
const ANGLE: &str = "one turn either way";

/// Every numeric key's range. Keys of array entries are written without the index
/// (`grains.diameter_m` for `grains[k].diameter_m`).
pub const LIMITS: &[Limit] = &[
    open("run.duration_s", 0.0, 86_400.0, "s", DAY),
    open("run.dt_s", 0.0, 0.01, "s", "contact steps are microseconds; a fluid alone needs no more than 10 ms"),
    closed("run.steps_per_collision", 5.0, 10_000.0, "", "fewer than 5 steps do not resolve a collision"),
    open("run.overlap_limit", 0.0, 1.0, "of the smaller diameter", "a fraction"),
    open("run.output_interval_s", 0.0, 86_400.0, "s", DAY),
    open("run.profile_interval_s", 0.0, 86_400.0, "s", DAY),
    open("run.checkpoint_interval_s", 0.0, 86_400.0, "s", DAY),
    open("run.trace_interval_s", 0.0, 86_400.0, "s", DAY),
    closed("run.threads", 1.0, 64.0, "", "worker threads of one scene's step, the same bits for every count; more than the cores only slows it"),
    open("domain.lx_m", 0.0, 1.0, "m", "1 m of 1 mm grains is 10⁶ grains a layer: beyond memory at any useful depth"),
    open("domain.ly_m", 0.0, 1.0, "m", "as lx_m"),
    open("material.density_kg_m3", 0.0, 25_000.0, "kg/m³", "denser than any mineral"),
    closed("material.k1_n_m", 10.0, 1e9, "N/m", "below 10 N/m a 1 mm grain under ten grain layers sinks about 1 % into its neighbour; above 1e9 N/m dt falls below 3 ns"),
    open("material.restitution", 0.0, 1.0, "", "e of eq 3.9"),
    open("material.k3_n_m", 0.0, 1e10, "N/m", "as k1"),
    open("material.kt_n_m", 0.0, 1e10, "N/m", "as k1"),
    closed("material.friction", 0.0, 10.0, "", "μ of eq 3.10; 10 is far beyond any measured grain friction"),
    open("fluid.density_kg_m3", 0.0, 25_000.0, "kg/m³", "as material.density_kg_m3"),
    open("fluid.kinematic_viscosity_m2_s", 0.0, 0.01, "m²/s", "honey is 10⁻² m²/s"),
    closed("fluid.slabs", 2.0, 100_000.0, "", "a column needs two slabs; 10⁵ slabs of 1 µm is already 10 cm"),
    closed("fluid.slab_thickness_m", 1e-6, 0.1, "m", "a slab is thinner than the boundary layer"),
    open("fluid.mixing_threshold", 0.0, 0.9, "", "N_z, a solid fraction (§3.3.3.3); random close packing is 0.64"),
    open("fluid.mixing_length_constant", 0.0, 2.0, "", "κ_l: 0.41 (von Kármán) or 1 (the seed read literally)"),
    closed("fluid.theta", 0.5, 1.0, "", "Crank–Nicolson to backward Euler"),
    closed("fluid.area_weight", 0.0, 1.0, "", "w of §5.6.1"),
    open("fluid.drag_multiplier", 0.0, 10.0, "", "a factor on eq 3.13's C_d: Schmeeckle (1998) finds 1.5 or more"),
    closed("forcing.period_s", 1e-3, 10_000.0, "s", "waves: seconds; 1 ms for tests"),
    closed("forcing.phi_deg", -360.0, 360.0, "degrees", ANGLE),
    open("forcing.u_max_m_s", 0.0, MAX_SPEED_M_S, "m/s", "surf-zone flows reach a few m/s; also each time-series sample"),
    closed("forcing.direction_deg", -360.0, 360.0, "degrees", ANGLE),
    closed("forcing.a_m_s2", -100.0, 100.0, "m/s²", "ten times gravity"),
    closed("bed.grains", 1.0, 5e6, "", "about 1.4 kB a grain: 5·10⁶ grains is 7 GB"),
    closed("bed.lattice_gap", 0.0, 10.0, "of the largest diameter", "a lattice 11 diameters apart is no bed"),
    closed("bed.lattice_jitter", 0.0, 1.0, "of the gap", "a fraction"),
    open("bed.fixed.diameter_m", 0.0, 0.1, "m", SAND),
    open("bed.fixed.spacing_m", 0.0, 1.0, "m", "within the domain"),
    open("bed.settle.rms_speed_m_s", 0.0, 10.0, "m/s", "settled means slow"),
    open("bed.settle.max_time_s", 0.0, 1000.0, "s", "beds settle in seconds"),
    open("bed.settle.check_interval_s", 0.0, 1000.0, "s", "as max_time_s"),
    open("bed.settle.max_speed_m_s", 0.0, 10.0, "m/s", "a cap on grain speeds while settling (gentle deposition)"),
    closed("grains.diameter_m", 1e-6, 0.1, "m", SAND),
    closed("grains.position_m", -10.0, 10.0, "m", "each component, within 10 m of the origin"),
    closed("grains.velocity_m_s", -100.0, 100.0, "m/s", "each component; sand in the surf zone moves at m/s"),
    closed("grains.omega_rad_s", -1e6, 1e6, "rad/s", "each component"),
    closed("grains.composite.r1_m", 1e-6, 0.1, "m", SAND),
];

/// The limit of `key`.
pub fn limit(key: &str) -> &'static Limit {
    LIMITS
        .iter()
        .find(|l| l.key == key)
        .unwrap_or_else(|| panic!("no limit for {key}: add it to LIMITS"))
}

impl Limit {
    pub fn contains(&self, v: f64) -> bool {
        let above = if self.lo_open {
            v > self.lo
        } else {
            v >= self.lo
        };
        v.is_finite() && above && v <= self.hi
    }

    /// The range as the spec and the messages write it, e.g. `(0, 1] m`.
    pub fn range(&self) -> String {
        let open = if self.lo_open { "(" } else { "[" };
        let unit = if self.unit.is_empty() {
            String::new()
        } else {
            format!(" {}", self.unit)
        };
        format!("{open}{}, {}]{unit}", number(self.lo), number(self.hi))
    }

    /// The spec's table row: key, range, reason.
    pub fn spec_row(&self) -> String {
        format!("| `{}` | {} | {} |", self.key, self.range(), self.why)
    }
}

/// A bound as people write it: 1e9 rather than 1000000000.
fn number(x: f64) -> String {
    if x != 0.0 && !(1e-3..1e5).contains(&x.abs()) {
        format!("{x:e}")
    } else {
        format!("{x}")
    }
}

/// `value` of `field` (an instance of `key`) if it lies within `key`'s limit; otherwise the
/// error names the field, the value and the range.
pub fn within(s: &LoadedScene, key: &str, field: &str, value: f64) -> Result<f64, SceneError> {
    let l = limit(key);
    if l.contains(value) {
        Ok(value)
    } else {
        Err(s.error(
            field,
            OutOfRange::new(
                field.to_string(),
                value,
                format!("{} ({})", l.range(), l.why),
            )
            .to_string(),
        ))
    }
}
