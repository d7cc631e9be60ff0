//! The catalogue's laws of waves and energetics (seed eqs 2.1–2.3, 3.1–3.3, 3.14–3.19).
//! Keys carry their units (`_m_s` = m s⁻¹, `_m3_s3` = m³ s⁻³, `_kg_m_s` = kg m⁻¹ s⁻¹, …).

use super::{number, out_of_range, Formula, Kind, LawError, Param, Values};
use crate::theory::energetics::{self, Energetics};
use crate::theory::wave_stats::WaveStats;
use crate::theory::waveform::Waveform;
use serde_json::{json, Value};

/// Samples per period for the statistics (exact moments for the five-harmonic series).
const SAMPLES: usize = 4096;

fn waveform_params() -> Vec<Param> {
    vec![
        Param {
            name: "waveform",
            unit: "",
            kind: Kind::Choice(&["eq2.1", "eq3.14", "king", "steady"]),
            default: Some("eq2.1"),
            help: "eq2.1 (canonical, onshore-skewed), eq3.14 (forcing integrated literally), king (half-sine pulse), steady (u = umax)",
        },
        number("phi", "rad", -10.0, 10.0, Some("0"), "waveform parameter φ (0 skewed … π/2 sawtooth)"),
        number("period", "s", 0.01, 1000.0, Some("6"), "wave period T"),
        number("umax", "m/s", 0.0, 20.0, Some("1"), "maximum velocity U_max"),
    ]
}

fn waveform(v: &Values) -> Result<Waveform, LawError> {
    let (phi, period, u_max) = (v.num("phi"), v.num("period"), v.num("umax"));
    let w = match v.word("waveform") {
        "eq2.1" => Waveform::eq_2_1(period, phi, u_max),
        "eq3.14" => Waveform::eq_3_14_literal(period, phi, u_max),
        "king" => Waveform::king_half_sine(period, u_max),
        _ => Waveform::steady(period, u_max),
    };
    w.map_err(|e| LawError(e.to_string()))
}

fn stats(v: &Values) -> Result<WaveStats, LawError> {
    WaveStats::of_waveform(&waveform(v)?, SAMPLES).map_err(|e| LawError(e.to_string()))
}

fn tan_phi_r() -> Param {
    number(
        "tan-phi-r",
        "",
        0.001,
        10.0,
        Some("0.63"),
        "tan φ_r (Bagnold 1956)",
    )
}

fn sediment_params() -> Vec<Param> {
    vec![
        number(
            "rho-s",
            "kg/m^3",
            1.0,
            30000.0,
            Some("2650"),
            "sediment density ρs (quartz)",
        ),
        number(
            "rho",
            "kg/m^3",
            1.0,
            30000.0,
            Some("1024.76"),
            "fluid density ρ (seawater at 20 °C; King's tunnel: 1000)",
        ),
        number(
            "g",
            "m/s^2",
            0.01,
            100.0,
            Some("9.81"),
            "gravitational acceleration",
        ),
        number(
            "c-f",
            "",
            1e-6,
            1.0,
            Some("0.003"),
            "friction coefficient c_f",
        ),
        number(
            "tan-phi",
            "",
            0.001,
            10.0,
            Some("0.47"),
            "tan φ, internal friction (seed: 0.47; 0.63 reproduces e_b = 1.03)",
        ),
    ]
}

fn sediment(v: &Values) -> Result<Energetics, LawError> {
    let (rho_s, rho) = (v.num("rho-s"), v.num("rho"));
    if rho >= rho_s {
        return Err(out_of_range(
            "rho",
            rho,
            "< --rho-s (sediment must be denser than the fluid)",
        ));
    }
    Ok(Energetics {
        rho_s,
        rho,
        g: v.num("g"),
        c_f: v.num("c-f"),
        tan_phi: v.num("tan-phi"),
    })
}

fn lib_error(e: energetics::EnergeticsError) -> LawError {
    LawError(e.to_string())
}

fn with(mut params: Vec<Param>, more: Vec<Param>) -> Vec<Param> {
    params.extend(more);
    params
}

fn equilibrium_slope(v: &Values) -> Result<Value, LawError> {
    let s = stats(v)?;
    if s.abs_u3 <= 0.0 {
        return Err(out_of_range(
            "umax",
            v.num("umax"),
            "> 0 (eq 2.3 needs a moving fluid)",
        ));
    }
    let tan_beta =
        energetics::bailard_inman_slope(s.u3, s.abs_u3, v.num("tan-phi-r")).map_err(lib_error)?;
    Ok(
        json!({"beta_deg": tan_beta.atan().to_degrees(), "tan_beta": tan_beta,
              "u3_m3_s3": s.u3, "abs_u3_m3_s3": s.abs_u3}),
    )
}

fn wave_stats(v: &Values) -> Result<Value, LawError> {
    let s = stats(v)?;
    let imp = s.impulse;
    Ok(
        json!({"mean_m_s": s.mean, "u3_m3_s3": s.u3, "abs_u3_m3_s3": s.abs_u3,
              "velocity_skewness": s.velocity_skewness, "acceleration_skewness": s.acceleration_skewness,
              "a_spike_m_s2": s.a_spike, "impulse_m_s": imp.map(|i| i.value),
              "impulse_t_up_s": imp.map(|i| i.t_up), "impulse_t_down_s": imp.map(|i| i.t_down)}),
    )
}

fn bailard(v: &Values) -> Result<Value, LawError> {
    let k = sediment(v)?.k(v.num("e-b")).map_err(lib_error)?;
    let q = energetics::bailard_oscillatory(k, v.num("u3")).map_err(lib_error)?;
    Ok(json!({"k_kg_s2_m4": k, "q_kg_m_s": q}))
}

fn modified_bailard(v: &Values) -> Result<Value, LawError> {
    let (k, u3) = (v.num("k"), v.num("u3"));
    let q = energetics::modified_bailard(k, u3, v.num("a-spike"), v.num("k-a"), v.num("a-crit"))
        .map_err(lib_error)?;
    let velocity_term = energetics::bailard_oscillatory(k, u3).map_err(lib_error)?;
    Ok(
        json!({"q_kg_m_s": q, "velocity_term_kg_m_s": velocity_term, "acceleration_term_kg_m_s": q - velocity_term}),
    )
}

fn bedload_efficiency(v: &Values) -> Result<Value, LawError> {
    let e_b = sediment(v)?
        .bedload_efficiency(v.num("k"))
        .map_err(lib_error)?;
    Ok(json!({"e_b": e_b}))
}

fn inman_bagnold(v: &Values) -> Result<Value, LawError> {
    let tan_beta =
        energetics::inman_bagnold_slope(v.num("c"), v.num("tan-phi-r")).map_err(lib_error)?;
    Ok(json!({"tan_beta": tan_beta, "beta_deg": tan_beta.atan().to_degrees()}))
}

fn u3_param() -> Param {
    number("u3", "m^3/s^3", -1e6, 1e6, None, "⟨u³⟩ (see `wave-stats`)")
}

fn k_param() -> Param {
    number(
        "k",
        "kg s^2/m^4",
        1e-9,
        1e6,
        Some("0.8"),
        "k of eq 3.3 (seed best fit 0.8)",
    )
}

pub fn formulas() -> Vec<Formula> {
    vec![
        Formula {
            name: "equilibrium-slope",
            source: "seed eq 2.3 (Bailard & Inman 1981) with waveform eq 2.1 / 3.14 / King",
            summary: "local equilibrium bed slope tan β = tan φ_r ⟨u³⟩/⟨|u|³⟩",
            params: with(waveform_params(), vec![tan_phi_r()]),
            eval: equilibrium_slope,
        },
        Formula {
            name: "wave-stats",
            source: "seed eqs 3.15, 3.17; Elgar (1987) skewness",
            summary: "moments, skewness, a_spike (signed a) and impulse of one wave period",
            params: waveform_params(),
            eval: wave_stats,
        },
        Formula {
            name: "bailard",
            source: "seed eqs 3.2, 3.19 (Bailard 1981)",
            summary: "q = k ⟨u³⟩ with k = ρs ρ c_f e_b / (g (ρs − ρ) tan φ)",
            params: with(
                sediment_params(),
                vec![
                    u3_param(),
                    number(
                        "e-b",
                        "",
                        1e-6,
                        10.0,
                        Some("1.03"),
                        "bedload efficiency e_b",
                    ),
                ],
            ),
            eval: bailard,
        },
        Formula {
            name: "modified-bailard",
            source: "seed eq 3.18 (Drake & Calantoni 2001)",
            summary: "q = k⟨u³⟩ + K_a (a_spike − a_crit) when a_spike ≥ a_crit, else k⟨u³⟩",
            params: vec![
                u3_param(),
                number(
                    "a-spike",
                    "m/s^2",
                    -1e6,
                    1e6,
                    None,
                    "a_spike = ⟨a³⟩/⟨a²⟩, signed a (see `wave-stats`)",
                ),
                k_param(),
                number(
                    "k-a",
                    "kg s/m^2",
                    0.0,
                    1e6,
                    Some("0.07"),
                    "K_a (seed best fit 0.07)",
                ),
                number("a-crit", "m/s^2", 0.0, 1e6, Some("1"), "a_crit (seed ≈ 1)"),
            ],
            eval: modified_bailard,
        },
        Formula {
            name: "bedload-efficiency",
            source: "seed eq 3.19 solved for e_b",
            summary: "e_b = k g (ρs − ρ) tan φ / (ρs ρ c_f)",
            params: with(sediment_params(), vec![k_param()]),
            eval: bedload_efficiency,
        },
        Formula {
            name: "inman-bagnold",
            source: "seed eq 2.2 (Inman & Bagnold 1963)",
            summary: "equilibrium slope tan β = tan φ_r (1 − c)/(1 + c)",
            params: vec![
                number(
                    "c",
                    "",
                    0.0,
                    1e12,
                    None,
                    "offshore/onshore energy dissipation ratio",
                ),
                tan_phi_r(),
            ],
            eval: inman_bagnold,
        },
    ]
}
