//! Closed-form theory the seed compares against (seed chs. 2–4).
//!
//! Pure functions of their arguments; this module imports nothing from the
//! engine, so the engine can be checked against it.

pub mod bed_frame;
pub mod catalogue;
pub mod energetics;
pub mod granular;
pub mod input;
pub mod quadrature;
pub mod quasi_steady;
pub mod settling;
pub mod shields;
pub mod transport_laws;
pub mod wave_stats;
pub mod waveform;
