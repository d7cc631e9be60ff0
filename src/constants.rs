//! Physical constants and default material properties (SI units).
//! Sources are given on `spec/constants.md`.

/// Standard gravity, m s⁻² (the seed uses 9.8; we use the conventional value).
pub const GRAVITY: f64 = 9.81;

/// Density of quartz, kg m⁻³ (seed Fig. 3.1).
pub const QUARTZ_DENSITY: f64 = 2650.0;

/// Density of seawater at 20 °C, salinity 35 g/kg, atmospheric pressure, kg m⁻³
/// (UNESCO EOS-80; Millero & Poisson 1981).
pub const SEAWATER_DENSITY: f64 = 1024.76;

/// Dynamic viscosity of seawater at 20 °C, salinity 35 g/kg, Pa s
/// (Sharqawy, Lienhard & Zubair 2010, eq 22).
pub const SEAWATER_DYNAMIC_VISCOSITY: f64 = 1.0766e-3;

/// Kinematic viscosity of seawater at 20 °C, m² s⁻¹ (= μ/ρ of the two above).
pub const SEAWATER_KINEMATIC_VISCOSITY: f64 = SEAWATER_DYNAMIC_VISCOSITY / SEAWATER_DENSITY;

/// Von Kármán constant used by the reference laws (law of the wall).
pub const VON_KARMAN: f64 = 0.41;
