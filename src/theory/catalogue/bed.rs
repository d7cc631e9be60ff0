//! The catalogue's laws of the bed: slope effects on the critical Shields parameter,
//! bed-frame gravity, settling, granular numbers and reference transport laws
//! (seed chs. 3–4; `spec/critical-shields.md` and neighbours). Viscosities on the command line
//! are dynamic (Pa s); the kinematic value is viscosity / fluid-density.

use super::{out_of_range, Formula, Kind, LawError, Param, Values};
use crate::theory::bed_frame::Slope;
use crate::theory::granular::{self, SheetFlowCriteria};
use crate::theory::input::{OutOfRange, SubmergedGrain};
use crate::theory::quasi_steady::HalfSinePulse;
use crate::theory::settling::{FergusonChurchShape, Settler};
use crate::theory::shields::{self, Grain};
use crate::theory::transport_laws::{self, BedloadLaw, FluxScale};
use serde_json::{json, Value};

/// A numeric parameter with inclusive bounds given as a (min, max) pair.
fn num(
    name: &'static str,
    unit: &'static str,
    range: (f64, f64),
    default: Option<&'static str>,
    help: &'static str,
) -> Param {
    super::number(name, unit, range.0, range.1, default, help)
}

const ANGLE: (f64, f64) = (-90.0, 90.0);
const POSITIVE_DENSITY: (f64, f64) = (1.0, 25_000.0);

fn alpha_deg() -> Param {
    num(
        "alpha-deg",
        "deg",
        ANGLE,
        Some("0"),
        "transverse bed angle α (seed Fig. 4.1)",
    )
}
fn beta_deg() -> Param {
    num(
        "beta-deg",
        "deg",
        ANGLE,
        Some("0"),
        "along-flow bed angle β; > 0 = waves propagate up-slope",
    )
}
fn gravity() -> Param {
    num(
        "gravity",
        "m s^-2",
        (0.1, 100.0),
        Some("9.81"),
        "gravitational acceleration",
    )
}
fn diameter(default: Option<&'static str>) -> Param {
    num("diameter", "m", (1e-7, 1.0), default, "grain diameter D")
}
fn density() -> Param {
    num(
        "density",
        "kg m^-3",
        POSITIVE_DENSITY,
        Some("2650"),
        "grain density ρs (default quartz)",
    )
}
fn fluid_density() -> Param {
    num(
        "fluid-density",
        "kg m^-3",
        POSITIVE_DENSITY,
        Some("1024.76"),
        "fluid density ρ (default seawater, 20 °C)",
    )
}
fn viscosity() -> Param {
    num(
        "viscosity",
        "Pa s",
        (1e-7, 10.0),
        Some("1.0766e-3"),
        "dynamic viscosity μ (default seawater, 20 °C)",
    )
}

/// A theory range error named by the catalogue parameter it comes from.
fn law_err(e: OutOfRange) -> LawError {
    let flag = match e.name.as_ref() {
        "grain_density" => "density",
        "alpha" => "alpha-deg",
        "beta" => "beta-deg",
        "kinematic_viscosity" | "dynamic_viscosity" => "viscosity",
        "total_along_flux" => "total-flux",
        "linear_concentration" | "concentration" => "concentration",
        other => return out_of_range(&other.replace('_', "-"), e.value, &e.allowed),
    };
    out_of_range(flag, e.value, &e.allowed)
}

/// Eq 4.11 from the CLI angles (deg), with range errors naming the CLI flags in degrees.
fn critical_shields(v: &Values) -> Result<Value, LawError> {
    let repose = v.num("repose-deg");
    let (a, b) = (v.num("alpha-deg"), v.num("beta-deg"));
    if repose <= 0.0 || repose >= 90.0 {
        return Err(out_of_range("repose-deg", repose, "(0, 90) deg"));
    }
    if a.abs() >= repose {
        let allowed = format!("(-{repose}, {repose}) deg: |alpha| < --repose-deg (no stable bed)");
        return Err(out_of_range("alpha-deg", a, &allowed));
    }
    let repose_rad = repose.to_radians();
    let beta_max = shields::max_along_flow_angle(a.to_radians(), repose_rad)
        .map_err(law_err)?
        .to_degrees();
    let beta_error = || {
        let allowed = format!(
            "(-{beta_max:.6}, {beta_max:.6}) deg for this alpha and repose (bed stable at rest, θc > 0)"
        );
        out_of_range("beta-deg", b, &allowed)
    };
    if b.abs() >= beta_max {
        return Err(beta_error());
    }
    let slope = Slope::from_degrees(a, b).map_err(law_err)?;
    let ratio =
        shields::critical_shields_ratio(&slope, repose_rad).map_err(|e| match e.name.as_ref() {
            "beta" => beta_error(),
            _ => law_err(e),
        })?;
    let theta_c = ratio * v.num("theta-c0");
    Ok(json!({"ratio": ratio, "theta_c": theta_c, "velocity_ratio": ratio.sqrt()}))
}

fn bed_gravity(v: &Values) -> Result<Value, LawError> {
    let slope = Slope::from_degrees(v.num("alpha-deg"), v.num("beta-deg")).map_err(law_err)?;
    let g = v.num("gravity");
    Ok(json!({
        "euler_matrix": slope.euler_matrix(),
        "seed_frame": slope.gravity_seed_frame(g),
        "sim_frame": slope.gravity_sim_frame(g),
    }))
}

fn settler(v: &Values) -> Result<Settler, LawError> {
    let rho = v.num("fluid-density");
    let nu = v.num("viscosity") / rho;
    Settler::new(
        v.num("diameter"),
        v.num("density"),
        rho,
        nu,
        v.num("gravity"),
    )
    .map_err(law_err)
}

fn settling_velocity(v: &Values) -> Result<Value, LawError> {
    let s = settler(v)?;
    let t = s.terminal_velocity();
    Ok(json!({
        "w": t.velocity, "re": t.reynolds, "cd": t.drag_coefficient, "iterations": t.iterations,
        "stokes_w": s.stokes_velocity(),
        "ferguson_church_sphere_w": s.ferguson_church(FergusonChurchShape::Sphere),
        "ferguson_church_natural_w": s.ferguson_church(FergusonChurchShape::NaturalSand),
    }))
}

fn shields_drag(v: &Values) -> Result<Value, LawError> {
    let grain = Grain::new(
        v.num("relative-density"),
        v.num("diameter"),
        v.num("gravity"),
    )
    .map_err(law_err)?;
    let c_f = grain
        .friction_factor(v.num("theta-c"), v.num("velocity"))
        .map_err(law_err)?;
    Ok(json!({"friction_factor": c_f}))
}

fn soulsby(v: &Values) -> Result<Value, LawError> {
    let rho = v.num("fluid-density");
    let grain =
        Grain::new(v.num("density") / rho, v.num("diameter"), v.num("gravity")).map_err(law_err)?;
    let nu = v.num("viscosity") / rho;
    Ok(json!({
        "theta_cr": shields::soulsby_critical_shields(&grain, nu).map_err(law_err)?,
        "d_star": shields::dimensionless_grain_size(&grain, nu).map_err(law_err)?,
    }))
}

/// (λ, B) of eqs 3.5 and 3.4 from the CLI values.
fn bagnold(v: &Values) -> Result<(f64, f64), LawError> {
    let lambda = granular::linear_concentration(v.num("concentration"), v.num("max-concentration"))
        .map_err(law_err)?;
    let b = granular::bagnold_number(
        v.num("density"),
        v.num("diameter"),
        lambda,
        v.num("shear-rate"),
        v.num("viscosity"),
    )
    .map_err(law_err)?;
    Ok((lambda, b))
}

fn bagnold_number(v: &Values) -> Result<Value, LawError> {
    let (lambda, b) = bagnold(v)?;
    Ok(
        json!({"bagnold": b, "linear_concentration": lambda, "collisional": b >= granular::BAGNOLD_COLLISIONAL}),
    )
}

fn sheet_flow_criterion(v: &Values) -> Result<Value, LawError> {
    let (_, b) = bagnold(v)?;
    let grain = submerged_grain(v)?;
    let mobility = granular::dingler_inman_number(v.num("velocity"), &grain).map_err(law_err)?;
    let u_sheet = granular::dingler_inman_velocity(granular::DINGLER_INMAN_SHEET_FLOW, &grain)
        .map_err(law_err)?;
    let c = SheetFlowCriteria::evaluate(b, mobility);
    Ok(json!({
        "bagnold": b, "mobility": mobility, "collisional": c.collisional, "sheet_flow": c.sheet_flow,
        "both": c.both(), "sheet_flow_velocity": u_sheet,
    }))
}

fn transverse_flux(v: &Values) -> Result<Value, LawError> {
    let q_t = transport_laws::transverse_flux(
        v.num("alpha-deg").to_radians(),
        v.num("total-flux"),
        v.num("k"),
    )
    .map_err(|e| match e.name.as_ref() {
        "alpha" => out_of_range("alpha-deg", v.num("alpha-deg"), "(-90, 90) deg"),
        _ => law_err(e),
    })?;
    Ok(json!({"transverse_flux": q_t}))
}

/// The grain of `--diameter`, `--density`, `--fluid-density` and `--gravity`.
fn submerged_grain(v: &Values) -> Result<SubmergedGrain, LawError> {
    SubmergedGrain::new(
        v.num("diameter"),
        v.num("density"),
        v.num("fluid-density"),
        v.num("gravity"),
    )
    .map_err(law_err)
}

/// Φ of a reference law and the matching mass and volume fluxes.
fn law_output(law: BedloadLaw, v: &Values) -> Result<Value, LawError> {
    let phi = law.phi(v.num("theta")).map_err(law_err)?;
    let scale = FluxScale::new(&submerged_grain(v)?);
    Ok(
        json!({"phi": phi, "mass_flux": scale.mass_flux(phi), "volume_flux": scale.volume_flux(phi)}),
    )
}

fn wilson(v: &Values) -> Result<Value, LawError> {
    law_output(BedloadLaw::Wilson1987, v)
}
fn mpm(v: &Values) -> Result<Value, LawError> {
    law_output(BedloadLaw::MeyerPeterMuller1948, v)
}
fn wong_parker(v: &Values) -> Result<Value, LawError> {
    law_output(BedloadLaw::WongParker2006, v)
}
fn ribberink(v: &Values) -> Result<Value, LawError> {
    law_output(
        BedloadLaw::Ribberink1998 {
            theta_c: v.num("theta-c"),
        },
        v,
    )
}

/// One King half-sine pulse under a reference law with Swart skin friction
/// (src/theory/quasi_steady.rs).
fn half_sine_transport(v: &Values) -> Result<Value, LawError> {
    let law = match v.word("law") {
        "wilson" => BedloadLaw::Wilson1987,
        _ => BedloadLaw::Ribberink1998 {
            theta_c: v.num("theta-c"),
        },
    };
    let grain = submerged_grain(v)?;
    let pulse = HalfSinePulse::new(
        v.num("u-max"),
        v.num("period"),
        v.num("roughness-ratio") * grain.diameter,
    )
    .map_err(law_err)?;
    let r = pulse.transport(law, grain).map_err(law_err)?;
    Ok(
        json!({"transport_kg_m": r.transport_kg_m, "friction_factor": r.friction_factor,
              "peak_shields": r.peak_shields}),
    )
}

/// Parameters shared by the reference transport laws.
fn law_params(extra: Option<Param>) -> Vec<Param> {
    let theta = num(
        "theta",
        "-",
        (-1e3, 1e3),
        None,
        "Shields number θ (sign = flow direction)",
    );
    let mut p = vec![theta];
    p.extend(extra);
    p.extend([
        diameter(Some("0.0011")),
        density(),
        fluid_density(),
        gravity(),
    ]);
    p
}

/// Parameters of eqs 3.4–3.5.
fn bagnold_params() -> Vec<Param> {
    vec![
        density(),
        diameter(Some("0.0011")),
        num(
            "concentration",
            "-",
            (1e-9, 1.0),
            None,
            "solids volume concentration N (< max-concentration)",
        ),
        num(
            "max-concentration",
            "-",
            (1e-3, 0.999),
            Some("0.65"),
            "maximum concentration N0 (seed eq 3.5)",
        ),
        num(
            "shear-rate",
            "s^-1",
            (-1e7, 1e7),
            None,
            "velocity gradient du/dz",
        ),
        viscosity(),
    ]
}

pub fn formulas() -> Vec<Formula> {
    let mut sheet = bagnold_params();
    sheet.extend([
        num(
            "velocity",
            "m s^-1",
            (-100.0, 100.0),
            None,
            "maximum orbital velocity U_max",
        ),
        fluid_density(),
        gravity(),
    ]);
    vec![
        Formula {
            name: "critical-shields",
            source: "seed eqs 4.10-4.13 (Fredsoe & Deigaard 1992)",
            summary: "critical Shields ratio θc/θc0 on a sloping bed, θc, and u_c/u_c0 = sqrt(θc/θc0)",
            params: vec![
                alpha_deg(),
                beta_deg(),
                num("repose-deg", "deg", (0.0, 90.0), Some("26"), "angle of repose Φ (tan Φ = friction)"),
                num("theta-c0", "-", (0.0, 10.0), Some("0.05"), "critical Shields parameter on a flat bed"),
            ],
            eval: critical_shields,
        },
        Formula {
            name: "bed-gravity",
            source: "seed eqs 4.4-4.5",
            summary: "Euler matrix and gravity in the seed bed frame (x' flow, y' normal, z' transverse) and \
                      the simulation frame (x flow, y transverse, z normal)",
            params: vec![alpha_deg(), beta_deg(), gravity()],
            eval: bed_gravity,
        },
        Formula {
            name: "settling-velocity",
            source: "seed eq 3.13; Ferguson & Church 2004",
            summary: "terminal velocity of a sphere with C_d = 24/Re + 4/sqrt(Re) + 0.4",
            params: vec![diameter(None), density(), fluid_density(), viscosity(), gravity()],
            eval: settling_velocity,
        },
        Formula {
            name: "shields-drag",
            source: "seed eq 4.3",
            summary: "friction factor c_f = θc (s-1) g D / u_c^2",
            params: vec![
                num("velocity", "m s^-1", (1e-6, 100.0), Some("0.8"), "critical free-stream velocity u_c"),
                diameter(Some("0.0011")),
                num("theta-c", "-", (0.0, 10.0), Some("0.05"), "critical Shields parameter θc"),
                num("relative-density", "-", (1.0, 25.0), Some("2.65"), "s = ρs/ρ (> 1)"),
                gravity(),
            ],
            eval: shields_drag,
        },
        Formula {
            name: "soulsby-critical-shields",
            source: "Soulsby 1997 eq 77",
            summary: "θcr = 0.30/(1 + 1.2 D*) + 0.055 (1 - exp(-0.020 D*))",
            params: vec![diameter(None), density(), fluid_density(), viscosity(), gravity()],
            eval: soulsby,
        },
        Formula {
            name: "bagnold-number",
            source: "seed eqs 3.4-3.5 (Bagnold 1954)",
            summary: "B = ρs λ^(1/2) D^2 (du/dz) / μ; collisional when B >= 450",
            params: bagnold_params(),
            eval: bagnold_number,
        },
        Formula {
            name: "sheet-flow-criterion",
            source: "seed eqs 3.4-3.6 (Bagnold 1954; Dingler & Inman 1976)",
            summary: "B >= 450 and Θ = ρ U^2 / ((ρs - ρ) g D) >= 240",
            params: sheet,
            eval: sheet_flow_criterion,
        },
        Formula {
            name: "transverse-flux",
            source: "seed eq 4.2",
            summary: "q_t = k α q_c (α in rad internally)",
            params: vec![
                alpha_deg(),
                num("total-flux", "kg m^-1 s^-1", (0.0, 1e6), None, "q_c: sum of magnitudes of along-flow flux"),
                num("k", "-", (0.0, 100.0), Some("0.5"), "regression constant"),
            ],
            eval: transverse_flux,
        },
        Formula {
            name: "wilson",
            source: "Wilson 1987",
            summary: "Φ = 12 θ^1.5",
            params: law_params(None),
            eval: wilson,
        },
        Formula {
            name: "mpm",
            source: "Meyer-Peter & Muller 1948",
            summary: "Φ = 8 (θ - 0.047)^1.5",
            params: law_params(None),
            eval: mpm,
        },
        Formula {
            name: "wong-parker",
            source: "Wong & Parker 2006",
            summary: "Φ = 3.97 (θ - 0.0495)^1.5",
            params: law_params(None),
            eval: wong_parker,
        },
        Formula {
            name: "ribberink",
            source: "Ribberink 1998",
            summary: "Φ = 11 (θ - θc)^1.65",
            params: law_params(Some(num("theta-c", "-", (0.0, 10.0), Some("0.05"), "critical Shields parameter θc"))),
            eval: ribberink,
        },
        Formula {
            name: "half-sine-transport",
            source: "Ribberink 1998 / Wilson 1987 with Swart 1974 friction (King 1991 pulses)",
            summary: "∫ ρs √((s-1)gD³) Φ(θ'(t)) dt over u = U sin(2πt/T), 0 ≤ t ≤ T/2; θ' = f_w u²/(2(s-1)gD)",
            params: half_sine_params(),
            eval: half_sine_transport,
        },
    ]
}

/// Parameters of `half-sine-transport`.
fn half_sine_params() -> Vec<Param> {
    vec![
        Param {
            name: "law",
            unit: "",
            kind: Kind::Choice(&["ribberink", "wilson"]),
            default: Some("ribberink"),
            help: "Ribberink 1998 Φ = 11(θ'-θc)^1.65 or Wilson 1987 Φ = 12 θ'^1.5",
        },
        num("u-max", "m s^-1", (1e-6, 20.0), None, "U_max of the pulse"),
        num(
            "period",
            "s",
            (1e-3, 1e4),
            Some("5"),
            "period T of the sine (the pulse lasts T/2)",
        ),
        num(
            "roughness-ratio",
            "-",
            (1e-3, 1e3),
            Some("2.5"),
            "skin roughness k_s / D (Swart's f_w)",
        ),
        num(
            "theta-c",
            "-",
            (0.0, 10.0),
            Some("0.05"),
            "critical Shields parameter θc (Ribberink)",
        ),
        diameter(Some("0.0011")),
        density(),
        fluid_density(),
        gravity(),
    ]
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::constants;

    /// The defaults typed as strings above must be the constants of `src/constants.rs`.
    #[test]
    fn defaults_match_constants() {
        let parse = |p: Param| p.default.unwrap().parse::<f64>().unwrap();
        assert_eq!(parse(gravity()), constants::GRAVITY);
        assert_eq!(parse(density()), constants::QUARTZ_DENSITY);
        assert_eq!(parse(fluid_density()), constants::SEAWATER_DENSITY);
        assert_eq!(parse(viscosity()), constants::SEAWATER_DYNAMIC_VISCOSITY);
    }
}
