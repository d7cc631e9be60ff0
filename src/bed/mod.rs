//! Generated beds as the seed builds them (§3.3.1): grains drawn from a size
//! distribution, placed on a regular lattice above a smooth plane carrying fixed
//! spheres, then settled under gravity (the settling itself is a run phase,
//! `run::settle`). Saved beds are CSV files (`bed_file`); the shared benchmark beds
//! and their dry protocol are in `benchmark`. See spec/bed.md.

pub mod bed_file;
pub mod benchmark;
pub mod distribution;
pub mod lattice;

/// A bed parameter outside its allowed range.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("{field} = {value} is out of range: allowed {allowed}")]
pub struct BedError {
    pub field: String,
    pub value: String,
    pub allowed: String,
}

impl BedError {
    pub fn new(field: impl Into<String>, value: impl ToString, allowed: impl Into<String>) -> Self {
        BedError {
            field: field.into(),
            value: value.to_string(),
            allowed: allowed.into(),
        }
    }
}
