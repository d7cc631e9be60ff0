//! Measurements on simulations and fits to them.

pub mod fit;
pub mod measure;
pub mod periods;
pub mod sorting;
pub mod stats;
