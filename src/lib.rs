//! surfdem: a verification-first discrete particle model of bedload (sheet-flow)
//! sediment transport in the surf zone, after Calantoni (2002), "Discrete particle
//! model for bedload sediment transport in the surf zone" (the *seed*).
//!
//! Equations are cited by their number in the seed (e.g. eq 3.12). Every model
//! component has a page in `spec/` naming the tests that check it.

pub mod bed;
pub mod campaign;
#[cfg(feature = "charts")]
pub mod chart;
pub mod cli;
pub mod constants;
pub mod contact;
pub mod coupling;
pub mod engine;
pub mod figure;
pub mod fluid;
pub mod forcing;
pub mod io;
pub mod memory;
pub mod observe;
pub mod particle;
pub mod progress;
pub mod repose;
pub mod rigid_body;
pub mod run;
pub mod scene;
pub mod shape;
pub mod sim;
pub mod theory;
pub mod validate;
