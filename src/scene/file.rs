//! The TOML scene format, as parsed (serde, `deny_unknown_fields` everywhere). Every
//! quantity is SI with its unit in the key (`_m`, `_s`, `_kg_m3`, …). Ranges are
//! checked afterwards by `build`, which names the field. spec/scene.md documents each
//! key with an annotated example.

pub use crate::coupling::closures::{AddedMass, HinderedDrag};
pub use crate::coupling::coupled::MixingOrigin;
pub use crate::coupling::grain_force::CompositeDragArea;
pub use crate::engine::{DtPolicy, Stepper};
use serde::{Deserialize, Serialize};

/// A whole scene file.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SceneFile {
    pub run: RunSection,
    pub domain: DomainSection,
    pub effects: EffectsSection,
    pub material: Option<MaterialSection>,
    pub fluid: Option<FluidSection>,
    pub forcing: Option<ForcingSection>,
    pub bed: Option<BedSection>,
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub grains: Vec<GrainEntry>,
}

/// `[run]`: time stepping, duration and output cadences.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RunSection {
    /// Simulated time after the settle phase (s).
    pub duration_s: f64,
    /// Time step (s); default: collision time / steps_per_collision (required without contacts).
    pub dt_s: Option<f64>,
    #[serde(default = "default_stepper")]
    pub stepper: Stepper,
    #[serde(default = "default_steps_per_collision")]
    pub steps_per_collision: f64,
    /// The run stops if a contact overlaps by more than this fraction of the smaller
    /// diameter (spec/run.md, "Guards").
    #[serde(default = "default_overlap_limit")]
    pub overlap_limit: f64,
    #[serde(default = "default_dt_policy")]
    pub dt_policy: DtPolicy,
    /// Cadence of flux.csv rows (s).
    pub output_interval_s: f64,
    /// Cadence of profiles.csv blocks (s); default: output_interval_s.
    pub profile_interval_s: Option<f64>,
    /// Cadence of checkpoints (s); default: none.
    pub checkpoint_interval_s: Option<f64>,
    /// Cadence of trace.csv and VTK frames with --trace / --vtk (s); default: output_interval_s.
    pub trace_interval_s: Option<f64>,
    /// Seeds the bed generator (lattice jitter, grain sizes).
    #[serde(default)]
    pub seed: u64,
    /// Implementation of the grain–grain contact stage: "fast" (`Engine::default()`, as
    /// for `World::new`) or "reference"; both give the same bits (spec/engine.md).
    #[serde(default)]
    pub engine: crate::engine::Engine,
    /// Worker threads of the step (spec/fast-path.md, "Threads"); every count gives the
    /// same bits. Not state: a resumed run takes its scene's (or `--threads`).
    #[serde(default = "default_threads")]
    pub threads: usize,
}

fn default_threads() -> usize {
    1
}

fn default_stepper() -> Stepper {
    Stepper::VelocityVerlet
}
fn default_overlap_limit() -> f64 {
    0.05
}
fn default_steps_per_collision() -> f64 {
    crate::engine::DtCheck::default().steps_per_collision
}
fn default_dt_policy() -> DtPolicy {
    DtPolicy::Refuse
}

/// `[domain]`: the periodic box and the bed angles of eq 4.4.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DomainSection {
    pub lx_m: f64,
    pub ly_m: f64,
    /// Transverse ("alongshore", y) bed angle α of eq 4.4, degrees.
    #[serde(default)]
    pub alpha_deg: f64,
    /// Along-flow ("cross-shore", x) bed angle β of eq 4.4, degrees; > 0: waves run up-slope.
    #[serde(default)]
    pub beta_deg: f64,
}

/// `[effects]`: what is simulated. Everything defaults to off; only what is on is built.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct EffectsSection {
    #[serde(default)]
    pub gravity: bool,
    #[serde(default)]
    pub contacts: bool,
    #[serde(default)]
    pub plane: bool,
    #[serde(default)]
    pub rotation: bool,
    #[serde(default)]
    pub fluid: bool,
    #[serde(default)]
    pub eddy_viscosity: bool,
    #[serde(default)]
    pub buoyancy: bool,
    #[serde(default)]
    pub fluid_acceleration: bool,
    #[serde(default)]
    pub added_mass: bool,
    #[serde(default)]
    pub drag: bool,
}

/// `[material]`: grain density and contact laws (eqs 3.7–3.10). Seed baseline:
/// k1 = 1e5 N/m, e = 0.6, μ = 1 (§3.3.2).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MaterialSection {
    #[serde(default = "default_grain_density")]
    pub density_kg_m3: f64,
    #[serde(default = "default_k1")]
    pub k1_n_m: f64,
    /// e; k2 = k1/e² (eq 3.9).
    #[serde(default = "default_restitution")]
    pub restitution: f64,
    /// k3 of eq 3.8 (N/m); default: none (unloading on the k2 line only).
    pub k3_n_m: Option<f64>,
    /// Tangential stiffness (N/m); default (2/7) k1.
    pub kt_n_m: Option<f64>,
    #[serde(default = "default_friction")]
    pub friction: f64,
}

fn default_grain_density() -> f64 {
    crate::constants::QUARTZ_DENSITY
}
fn default_k1() -> f64 {
    1e5
}
fn default_restitution() -> f64 {
    0.6
}
fn default_friction() -> f64 {
    1.0
}

/// `[fluid]`: the slab column (seed §3.2.2) and eq 3.11's mixing length.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FluidSection {
    #[serde(default = "default_fluid_density")]
    pub density_kg_m3: f64,
    #[serde(default = "default_viscosity")]
    pub kinematic_viscosity_m2_s: f64,
    #[serde(default = "default_slabs")]
    pub slabs: usize,
    #[serde(default = "default_slab_thickness")]
    pub slab_thickness_m: f64,
    /// N_z (§3.3.3.3).
    #[serde(default = "default_mixing_threshold")]
    pub mixing_threshold: f64,
    /// κ_l in l = κ_l (z − z0) (spec/fluid.md).
    #[serde(default = "default_mixing_constant")]
    pub mixing_length_constant: f64,
    /// θ of the implicit slab step (½ Crank–Nicolson … 1 backward Euler).
    #[serde(default = "default_theta")]
    pub theta: f64,
    /// Which drag area a composite takes (seed §5.6.1; spec/coupling.md, "Composite drag
    /// area"): "projected" (default), "blend", "min", "max" or "mean".
    #[serde(default)]
    pub composite_drag_area: CompositeDragArea,
    /// w in the blend's A_min + w (A_max − A_min) (seed §5.6.1); default
    /// `DEFAULT_AREA_WEIGHT`, and only with `composite_drag_area = "blend"`.
    #[serde(default)]
    pub area_weight: Option<f64>,
    /// A composite's drag acting at its silhouette's centroid, with the torque that gives
    /// (spec/coupling.md, "Drag torque"); default false: at the CM, no torque (§3.2.3).
    #[serde(default)]
    pub composite_drag_torque: bool,
    /// Du_f/Dt in eq 3.12's fluid-acceleration and added-mass terms (spec/coupling.md).
    #[serde(default = "default_acceleration_source")]
    pub fluid_acceleration_at_grains: AccelerationSource,
    /// Factor on eq 3.13's C_d (spec/coupling.md, "Closure options").
    #[serde(default = "default_drag_multiplier")]
    pub drag_multiplier: f64,
    /// A concentration-dependent drag correction (§2.2.1; spec/coupling.md).
    #[serde(default)]
    pub hindered_drag: HinderedDrag,
    /// c_m: constant 0.5 or concentration-dependent (§2.2.1; spec/coupling.md).
    #[serde(default)]
    pub added_mass: AddedMass,
    /// Drag summed slab by slab (§2.2.2; spec/coupling.md).
    #[serde(default)]
    pub drag_per_slab: bool,
    /// Where eq 3.11's mixing length starts (spec/fluid.md).
    #[serde(default)]
    pub mixing_origin: MixingOrigin,
    /// The column's state at t = 0 (spec/forcing.md, "The start").
    #[serde(default)]
    pub start: FluidStart,
    /// What bounds the column above (spec/fluid.md, "The top"); default: the free stream,
    /// or stress-free under a steady pressure gradient (whose u∞ = a t is unbounded).
    #[serde(default)]
    pub top: Option<FluidTop>,
}

/// The top of the column: held at the free stream u∞(t) (the seed's strictly oscillatory
/// flow, no mean current), or stress-free (the column's momentum changes only by the
/// pressure gradient, the grains and the wall).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum FluidTop {
    FreeStream,
    StressFree,
}

/// How the fluid starts: at rest at a zero up-crossing of u∞ (the run's t = 0 is that
/// moment of the wave), or as a plug at u∞(0) in every slab, the wave from its t = 0.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum FluidStart {
    #[default]
    Rest,
    Plug,
}

/// Which fluid acceleration the grains feel (`coupling::coupled::FluidAcceleration`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum AccelerationSource {
    FreeStream,
    Slabs,
}

fn default_drag_multiplier() -> f64 {
    1.0
}
fn default_acceleration_source() -> AccelerationSource {
    AccelerationSource::FreeStream
}

fn default_fluid_density() -> f64 {
    crate::constants::SEAWATER_DENSITY
}
fn default_viscosity() -> f64 {
    crate::constants::SEAWATER_KINEMATIC_VISCOSITY
}
fn default_slabs() -> usize {
    40
}
fn default_slab_thickness() -> f64 {
    1e-3
}
fn default_mixing_threshold() -> f64 {
    crate::coupling::coupled::DEFAULT_MIXING_THRESHOLD
}
fn default_mixing_constant() -> f64 {
    crate::constants::VON_KARMAN
}
fn default_theta() -> f64 {
    1.0
}

/// `[forcing.<kind>]`: exactly one free-stream kind (keyed by its table name).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub enum ForcingSection {
    /// Eq 2.1 (canonical five-harmonic waveform).
    #[serde(rename = "eq_2_1")]
    Eq21(SeriesWave),
    /// Eq 3.14 taken literally (spec/waveforms.md).
    #[serde(rename = "eq_3_14_literal")]
    Eq314Literal(SeriesWave),
    /// King (1991) half-cycle sine pulses.
    #[serde(rename = "king_half_sine")]
    KingHalfSine(HalfSineWave),
    /// A pure sine of the same keys (the continuous reading of King's waves, spec/waveforms.md).
    #[serde(rename = "sine")]
    Sine(HalfSineWave),
    /// Constant a∞ (a steady current builds up until the bed stress balances it).
    #[serde(rename = "steady_pressure_gradient")]
    SteadyPressureGradient(SteadyGradient),
    /// u∞(t) from a CSV file (time_s, u_m_s[, v_m_s]), path relative to the scene file.
    #[serde(rename = "time_series")]
    TimeSeries(SeriesFile),
}

impl ForcingSection {
    /// The wave period of a wave table (`Forcing::period`'s); `None` for steady forcing and
    /// time series.
    pub fn period_s(&self) -> Option<f64> {
        match self {
            ForcingSection::Eq21(w) | ForcingSection::Eq314Literal(w) => Some(w.period_s),
            ForcingSection::KingHalfSine(w) | ForcingSection::Sine(w) => Some(w.period_s),
            _ => None,
        }
    }
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SeriesWave {
    pub period_s: f64,
    /// φ of eq 2.1, degrees (0 sinusoid-like … 90 sawtooth).
    pub phi_deg: f64,
    pub u_max_m_s: f64,
    /// Wave direction in the x–y plane, degrees from x.
    #[serde(default)]
    pub direction_deg: f64,
}

/// The keys of `[forcing.king_half_sine]` and `[forcing.sine]`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct HalfSineWave {
    pub period_s: f64,
    pub u_max_m_s: f64,
    #[serde(default)]
    pub direction_deg: f64,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SteadyGradient {
    pub a_x_m_s2: f64,
    #[serde(default)]
    pub a_y_m_s2: f64,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SeriesFile {
    pub path: String,
}

/// `[bed]`: a generated bed (seed §3.3.1) or a saved one (`file`).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BedSection {
    /// A bed saved by `surfdem settle` (path relative to the scene); excludes the keys below.
    pub file: Option<String>,
    /// Number of mobile grains to generate.
    pub grains: Option<usize>,
    pub distribution: Option<DistributionSection>,
    /// Generate composites of this shape instead of spheres, each with an equal-volume
    /// diameter drawn from `distribution` and an axis uniform on the sphere (spec/bed.md).
    pub composite: Option<BedCompositeShape>,
    pub fixed: Option<FixedSection>,
    #[serde(default = "default_gap")]
    pub lattice_gap: f64,
    #[serde(default = "default_jitter")]
    pub lattice_jitter: f64,
    pub settle: Option<SettleSection>,
    /// Shift a saved bed by a periodic translation in x and y drawn from `run.seed`, so
    /// that repeats on one bed differ (spec/scene.md, "Seeds").
    #[serde(default)]
    pub seeded_shift: bool,
}

fn default_gap() -> f64 {
    0.1
}
fn default_jitter() -> f64 {
    0.5
}

/// `[bed] composite`: the shape of every generated grain (seed §5.2), its size set by the
/// size distribution's equal-volume diameter.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BedCompositeShape {
    /// R2:R1 in (0, 1].
    pub ratio: f64,
    /// γ2 in [0, π] (rad).
    pub gamma2_rad: f64,
}

/// `[bed.distribution.<kind>]`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, rename_all = "snake_case")]
pub enum DistributionSection {
    Identical {
        diameter_m: f64,
    },
    Uniform {
        min_m: f64,
        max_m: f64,
    },
    Lognormal {
        median_m: f64,
        sigma_ln: f64,
        min_m: f64,
        max_m: f64,
    },
    #[serde(rename = "king_1991")]
    King1991 {},
    Table {
        diameters_m: Vec<f64>,
        mass_fractions: Vec<f64>,
    },
}

/// `[bed.fixed]`: fixed spheres on the bottom plane.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FixedSection {
    pub diameter_m: f64,
    pub spacing_x_m: f64,
    pub spacing_y_m: f64,
}

/// `[bed.settle]`: the settle phase ends when the rms grain speed falls below
/// `rms_speed_m_s` (checked every `check_interval_s`) or at `max_time_s`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SettleSection {
    #[serde(default = "default_settle_speed")]
    pub rms_speed_m_s: f64,
    #[serde(default = "default_settle_time")]
    pub max_time_s: f64,
    #[serde(default = "default_settle_check")]
    pub check_interval_s: f64,
    /// Gentle deposition: every grain's speed (and rim speed) capped to this after each
    /// step of the settle (spec/bed.md); none by default.
    #[serde(default)]
    pub max_speed_m_s: Option<f64>,
}

fn default_settle_speed() -> f64 {
    5e-3
}
fn default_settle_time() -> f64 {
    0.5
}
fn default_settle_check() -> f64 {
    2e-3
}

/// `[[grains]]`: one explicit body, a sphere (`diameter_m`) or a composite (`composite`).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct GrainEntry {
    pub diameter_m: Option<f64>,
    pub composite: Option<CompositeShape>,
    pub position_m: [f64; 3],
    #[serde(default)]
    pub velocity_m_s: [f64; 3],
    #[serde(default)]
    pub omega_rad_s: [f64; 3],
    /// Body axis of a composite (space frame, normalised); default z.
    pub axis: Option<[f64; 3]>,
    #[serde(default)]
    pub fixed: bool,
}

/// Composite of seed §5.2: R1, R2/R1 and γ2.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CompositeShape {
    pub r1_m: f64,
    pub ratio: f64,
    pub gamma2_rad: f64,
}
