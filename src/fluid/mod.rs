//! The discrete fluid of seed §§2.2.2, 3.2.2: a stack of horizontal slabs over the
//! bottom plane, driven by a uniform wave pressure gradient and exchanging
//! momentum through the effective viscosity of eq 3.11.
//!
//! This module knows nothing about grains: the coupling supplies each slab's
//! solids concentration, the mixing-length origin z0 and the reaction force of
//! the grains (eq 3.12, equal and opposite).

pub mod column;
pub mod eddy_viscosity;
pub mod tridiagonal;
