//! Measurements made on simulation or model output (fits, later flux and profiles).

pub mod fit;
