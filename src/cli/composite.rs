//! `surfdem composite`: mass properties of a composite particle (seed ch. 5) as JSON.
//! Spec: `spec/shape-composite.md` (section "Command line").

use super::CliError;
use crate::constants::QUARTZ_DENSITY;
use crate::shape::composite::Composite;
use crate::validate::OutOfRange;
use serde_json::{json, Value};

#[derive(clap::Args)]
pub struct Args {
    /// Radius R1 of the larger sphere, m (finite, > 0).
    #[arg(long, allow_hyphen_values = true)]
    pub r1: f64,
    /// Radius ratio R2:R1, in (0, 1].
    #[arg(long, allow_hyphen_values = true)]
    pub ratio: f64,
    /// Angle γ2 of sphere 2 (seed Fig. 5.1), rad, in [0, π].
    #[arg(long, allow_hyphen_values = true)]
    pub gamma2: f64,
    /// Uniform density, kg/m³ (finite, > 0); default quartz.
    #[arg(long, default_value_t = QUARTZ_DENSITY, allow_hyphen_values = true)]
    pub density: f64,
}

/// Library errors name the parameter as the flag does; prefix it with `--`.
fn flag_error(e: OutOfRange) -> CliError {
    CliError::flag_out_of_range(&e.name, e.value, &e.allowed)
}

/// Builds the particle and reports every mass property of seed §5.2 and §5.4 (SI units).
pub fn run(args: &Args) -> Result<Value, CliError> {
    if !(args.density.is_finite() && args.density > 0.0) {
        return Err(flag_error(OutOfRange::new(
            "density",
            args.density,
            "finite and > 0 (kg/m3)",
        )));
    }
    let p = Composite::new(args.r1, args.ratio, args.gamma2).map_err(flag_error)?;
    let rho = args.density;
    Ok(json!({
        "r1": p.r1,
        "ratio": args.ratio,
        "gamma2": p.gamma2,
        "density": rho,
        "r2": p.r2,
        "gamma1": p.gamma1,
        "volume": p.volume(),
        "mass": p.mass(rho),
        "cm_offset": p.cm_offset(),
        "inertia_origin": p.inertia_origin(rho),
        "inertia_cm": p.inertia_cm(rho),
        "sphere_centres_from_cm": p.sphere_centres_from_cm(),
        "axial_length": p.axial_length(),
        "sphericity": p.sphericity(),
        "projected_area_max": p.projected_area_max(),
        "projected_area_min": p.projected_area_min(),
    }))
}
