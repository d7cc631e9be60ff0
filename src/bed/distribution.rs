//! Grain-size distributions for generated beds (seed §3.3.1, Fig. 3.2).
//!
//! The seed's beds follow King's (1991) sand, "sharply peaked about a mean grain size
//! of 1.1 mm" (Fig. 3.2). The figure's data are not in the text, so `King1991` is our
//! stand-in: a lognormal with median 1.1 mm and σ_ln = 0.15, truncated to
//! [0.7, 1.7] mm (≈ ±3σ; spec/bed.md). Sampling is by rejection from the untruncated
//! law with a seeded generator, so a bed is reproducible from its seed.

use crate::validate::OutOfRange;
use rand::RngExt;
use rand_pcg::Pcg64;

/// King (1991)-like median diameter, m.
pub const KING_MEDIAN: f64 = 1.1e-3;
/// King (1991)-like log-standard deviation.
pub const KING_SIGMA_LN: f64 = 0.15;
/// King (1991)-like truncation, m.
pub const KING_RANGE: [f64; 2] = [0.7e-3, 1.7e-3];

/// How grain diameters are drawn.
#[derive(Debug, Clone, PartialEq)]
pub enum SizeDistribution {
    /// Every grain has diameter d (m).
    Identical { diameter: f64 },
    /// Diameter uniform in [min, max] (m).
    Uniform { min: f64, max: f64 },
    /// ln d normal with median `median` (m) and standard deviation `sigma_ln`,
    /// truncated to [min, max] (m).
    Lognormal {
        median: f64,
        sigma_ln: f64,
        min: f64,
        max: f64,
    },
    /// Sieve-style table: diameters (m) with mass fractions; a grain of class i is drawn
    /// with probability ∝ fraction_i / d_i³ (number fraction from mass fraction).
    Table {
        diameters: Vec<f64>,
        mass_fractions: Vec<f64>,
    },
}

impl SizeDistribution {
    /// The King (1991)-like distribution (see the module docs).
    pub fn king_1991() -> Self {
        SizeDistribution::Lognormal {
            median: KING_MEDIAN,
            sigma_ln: KING_SIGMA_LN,
            min: KING_RANGE[0],
            max: KING_RANGE[1],
        }
    }

    /// Checks the parameters; `field` prefixes the names in the error.
    pub fn validate(&self, field: &str) -> Result<(), OutOfRange> {
        let positive = |name: &str, v: f64| {
            if v.is_finite() && v > 0.0 {
                Ok(())
            } else {
                Err(OutOfRange::new(
                    format!("{field}.{name}"),
                    v,
                    "finite and > 0 m",
                ))
            }
        };
        match self {
            SizeDistribution::Identical { diameter } => positive("diameter_m", *diameter),
            SizeDistribution::Uniform { min, max }
            | SizeDistribution::Lognormal { min, max, .. } => {
                positive("min_m", *min)?;
                positive("max_m", *max)?;
                if max < min {
                    return Err(OutOfRange::new(
                        format!("{field}.max_m"),
                        max,
                        format!(">= min_m = {min}"),
                    ));
                }
                if let SizeDistribution::Lognormal {
                    median, sigma_ln, ..
                } = self
                {
                    positive("median_m", *median)?;
                    if !(sigma_ln.is_finite() && *sigma_ln >= 0.0) {
                        return Err(OutOfRange::new(
                            format!("{field}.sigma_ln"),
                            sigma_ln,
                            "finite and >= 0",
                        ));
                    }
                    if *sigma_ln == 0.0 && !(min..=max).contains(&median) {
                        return Err(OutOfRange::new(
                            format!("{field}.median_m"),
                            median,
                            "inside [min_m, max_m] when sigma_ln = 0",
                        ));
                    }
                }
                Ok(())
            }
            SizeDistribution::Table {
                diameters,
                mass_fractions,
            } => {
                if diameters.is_empty() || diameters.len() != mass_fractions.len() {
                    return Err(OutOfRange::new(
                        format!("{field}.mass_fractions"),
                        format!("{} entries", mass_fractions.len()),
                        format!(
                            "one per diameter ({} diameters, at least 1)",
                            diameters.len()
                        ),
                    ));
                }
                for &d in diameters {
                    positive("diameters_m", d)?;
                }
                if mass_fractions.iter().any(|w| !(w.is_finite() && *w >= 0.0))
                    || mass_fractions.iter().sum::<f64>() <= 0.0
                {
                    return Err(OutOfRange::new(
                        format!("{field}.mass_fractions"),
                        format!("{mass_fractions:?}"),
                        "finite, >= 0, not all 0",
                    ));
                }
                Ok(())
            }
        }
    }

    /// Largest diameter the distribution can produce (m): sets the lattice spacing.
    pub fn max_diameter(&self) -> f64 {
        match self {
            SizeDistribution::Identical { diameter } => *diameter,
            SizeDistribution::Uniform { max, .. } | SizeDistribution::Lognormal { max, .. } => *max,
            SizeDistribution::Table { diameters, .. } => {
                diameters.iter().cloned().fold(0.0, f64::max)
            }
        }
    }

    /// Draws one diameter (m). The parameters must have passed [`Self::validate`].
    pub fn sample(&self, rng: &mut Pcg64) -> f64 {
        match self {
            SizeDistribution::Identical { diameter } => *diameter,
            SizeDistribution::Uniform { min, max } => min + (max - min) * rng.random::<f64>(),
            SizeDistribution::Lognormal {
                median,
                sigma_ln,
                min,
                max,
            } => loop {
                let d = median * (sigma_ln * standard_normal(rng)).exp();
                if (*min..=*max).contains(&d) {
                    break d;
                }
            },
            SizeDistribution::Table {
                diameters,
                mass_fractions,
            } => {
                let weight = |i: usize| {
                    let d = diameters[i];
                    mass_fractions[i] / (d * d * d)
                };
                let total: f64 = (0..diameters.len()).map(weight).sum();
                let mut pick = rng.random::<f64>() * total;
                for (i, &d) in diameters.iter().enumerate() {
                    pick -= weight(i);
                    if pick < 0.0 {
                        return d;
                    }
                }
                diameters[diameters.len() - 1]
            }
        }
    }
}

/// A standard normal deviate (Box–Muller, cosine branch).
fn standard_normal(rng: &mut Pcg64) -> f64 {
    let u1 = 1.0 - rng.random::<f64>(); // (0, 1]: ln is finite
    let u2 = rng.random::<f64>();
    (-2.0 * u1.ln()).sqrt() * (std::f64::consts::TAU * u2).cos()
}
