//! The slab column (seed §3.2.2): `n` horizontal slabs of thickness `h` over a
//! no-slip bottom plane at z = 0, each with a bed-parallel velocity (x along the
//! wave, y transverse), a top that is stress-free or held at the free stream
//! ([`Top`]), and momentum per unit bed area
//!
//!   ρ(1 − N_i) h du_i/dt = ρ(1 − N_i) h a∞(t) + τ_{i+½} − τ_{i−½} + f_i,
//!
//! where a∞ = du∞/dt is the free-stream acceleration the uniform pressure
//! gradient imposes (−∂p/∂x = ρ a∞, acting on the fluid fraction 1 − N_i of the
//! slab), τ = ρ ν_eff ∂u/∂z with ν_eff from eq 3.11, and f_i the reaction of the
//! grains in the slab (eq 3.12, equal and opposite; supplied by the coupling).
//!
//! Time stepping is the θ-method, implicit in the viscous term (one tridiagonal
//! solve per component), with the eddy-viscosity stress Newton-linearised about
//! the start of the step (see `step`):
//! θ = 1 (backward Euler) is L-stable and is the default; θ = ½ (Crank–Nicolson)
//! is second order in time. The discrete momentum budget closes exactly:
//! the viscous fluxes telescope to the bottom and top stresses, which `step` records.

use super::eddy_viscosity::MixingLength;
use super::tridiagonal;
use crate::validate::{require, OutOfRange};

/// Smallest fluid fraction 1 − N used in a slab's mass (a guard: packed
/// spheres never exceed N ≈ 0.74, so this only acts on corrupted input).
pub const MIN_FLUID_FRACTION: f64 = 1e-3;

/// Fluid density and kinematic viscosity.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct FluidProperties {
    /// ρ, kg m⁻³.
    pub density: f64,
    /// ν, m² s⁻¹.
    pub kinematic_viscosity: f64,
}

impl Default for FluidProperties {
    /// Seawater at 20 °C (spec/constants.md).
    fn default() -> Self {
        FluidProperties {
            density: crate::constants::SEAWATER_DENSITY,
            kinematic_viscosity: crate::constants::SEAWATER_KINEMATIC_VISCOSITY,
        }
    }
}

/// What bounds the column above (spec/fluid.md, "The top").
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub enum Top {
    /// τ = 0 at z = n h: no momentum enters through the top.
    StressFree,
    /// The free stream held at the top face z = n h (u = u∞ there, like the wall's u = 0
    /// half a slab below slab 0). `velocity` is u∞ at the column's time, advanced by the
    /// same a∞ dt the pressure gradient gives every slab, so a plug flow stays a plug.
    FreeStream { velocity: [f64; 2] },
}

/// The stack of fluid slabs and the scratch its implicit step needs.
#[derive(Clone, serde::Serialize, serde::Deserialize)]
pub struct SlabColumn {
    thickness: f64,
    props: FluidProperties,
    mixing: Option<MixingLength>,
    theta: f64,
    top: Top,
    /// Slab velocities, x and y components (m s⁻¹).
    velocity: [Vec<f64>; 2],
    /// Slab accelerations over the last step, (u' − u)/dt (m s⁻²): Du_f/Dt for the coupling.
    acceleration: [Vec<f64>; 2],
    /// Solids volume concentration N_i of each slab (set by the coupling).
    concentration: Vec<f64>,
    /// Force per unit bed area of the grains on each slab (N m⁻², set by the coupling).
    grain_force: [Vec<f64>; 2],
    /// ν_eff at the bottom interface of each slab (index 0 is the wall), m² s⁻¹.
    nu_eff: Vec<f64>,
    /// Stress the wall exerts on the fluid over the last step, N m⁻² (θ-weighted).
    bottom_stress: [f64; 2],
    /// Stress the free stream exerts on the fluid through the top over the last step
    /// (N m⁻², θ-weighted; zero for a stress-free top).
    top_stress: [f64; 2],
    // Scratch for the tridiagonal solve: conductance K and, per component, K' (see
    // `step`), at the bottom interface of each slab and at the top face.
    conductance: Vec<f64>,
    stiffness: [Vec<f64>; 2],
    top_conductance: f64,
    top_stiffness: [f64; 2],
    lower: Vec<f64>,
    diag: Vec<f64>,
    upper: Vec<f64>,
    sweep: Vec<f64>,
    rhs: Vec<f64>,
}

// Slab fields and the tridiagonal scratch.
crate::memory::heap_bytes_of_fields!(SlabColumn: velocity, acceleration, concentration,
    grain_force, nu_eff, conductance, stiffness, lower, diag, upper, sweep, rhs);

impl SlabColumn {
    /// A column of `n_slabs` slabs of `thickness` m, at rest.
    /// `theta` in [½, 1] selects the time scheme (see the module docs).
    pub fn new(
        n_slabs: usize,
        thickness: f64,
        props: FluidProperties,
        mixing: Option<MixingLength>,
        theta: f64,
    ) -> Result<SlabColumn, OutOfRange> {
        require(
            "fluid.n_slabs",
            n_slabs as f64,
            n_slabs >= 1,
            "at least 1 slab",
        )?;
        require(
            "fluid.slab_thickness_m",
            thickness,
            thickness > 0.0,
            "> 0 m",
        )?;
        require(
            "fluid.density_kg_m3",
            props.density,
            props.density > 0.0,
            "> 0 kg/m3",
        )?;
        require(
            "fluid.kinematic_viscosity_m2_s",
            props.kinematic_viscosity,
            props.kinematic_viscosity > 0.0,
            "> 0 m2/s",
        )?;
        require(
            "fluid.theta",
            theta,
            (0.5..=1.0).contains(&theta),
            "[0.5, 1]",
        )?;
        if let Some(m) = mixing {
            require(
                "fluid.mixing_length_constant",
                m.kappa,
                m.kappa >= 0.0,
                ">= 0",
            )?;
            require(
                "fluid.mixing_length_origin_m",
                m.z0,
                true,
                "a finite height in m",
            )?;
        }
        let zeros = || vec![0.0; n_slabs];
        Ok(SlabColumn {
            thickness,
            props,
            mixing,
            theta,
            top: Top::StressFree,
            velocity: [zeros(), zeros()],
            acceleration: [zeros(), zeros()],
            concentration: zeros(),
            grain_force: [zeros(), zeros()],
            nu_eff: vec![props.kinematic_viscosity; n_slabs],
            bottom_stress: [0.0; 2],
            top_stress: [0.0; 2],
            conductance: zeros(),
            stiffness: [zeros(), zeros()],
            top_conductance: 0.0,
            top_stiffness: [0.0; 2],
            lower: zeros(),
            diag: zeros(),
            upper: zeros(),
            sweep: zeros(),
            rhs: zeros(),
        })
    }

    /// Holds the top face at the free stream, `u_inf` now (see [`Top::FreeStream`]).
    pub fn hold_top_at_free_stream(&mut self, u_inf: [f64; 2]) {
        self.top = Top::FreeStream { velocity: u_inf };
    }

    pub fn top(&self) -> Top {
        self.top
    }

    pub fn len(&self) -> usize {
        self.concentration.len()
    }

    pub fn is_empty(&self) -> bool {
        self.concentration.is_empty()
    }

    pub fn thickness(&self) -> f64 {
        self.thickness
    }

    pub fn properties(&self) -> FluidProperties {
        self.props
    }

    /// Height of the centre of slab i above the bottom plane (m).
    pub fn z_centre(&self, i: usize) -> f64 {
        (i as f64 + 0.5) * self.thickness
    }

    /// Component `c` (0 = x, 1 = y) of the slab velocities.
    pub fn velocity(&self, c: usize) -> &[f64] {
        &self.velocity[c]
    }

    pub fn velocity_mut(&mut self, c: usize) -> &mut [f64] {
        &mut self.velocity[c]
    }

    /// Component `c` of the slab accelerations over the last step.
    pub fn acceleration(&self, c: usize) -> &[f64] {
        &self.acceleration[c]
    }

    pub fn concentration(&self) -> &[f64] {
        &self.concentration
    }

    pub fn concentration_mut(&mut self) -> &mut [f64] {
        &mut self.concentration
    }

    /// Component `c` of the grains' force per unit bed area on each slab.
    pub fn grain_force_mut(&mut self, c: usize) -> &mut [f64] {
        &mut self.grain_force[c]
    }

    /// ν_eff at the bottom interface of each slab over the last step (index 0: the wall).
    pub fn effective_viscosity(&self) -> &[f64] {
        &self.nu_eff
    }

    /// Stress the wall exerted on the fluid over the last step (N m⁻²).
    pub fn bottom_stress(&self) -> [f64; 2] {
        self.bottom_stress
    }

    /// Stress the free stream exerted on the fluid through the top over the last step
    /// (N m⁻²; zero for a stress-free top).
    pub fn top_stress(&self) -> [f64; 2] {
        self.top_stress
    }

    pub fn set_mixing_origin(&mut self, z0: f64) {
        if let Some(m) = &mut self.mixing {
            m.z0 = z0;
        }
    }

    /// Fluid mass per unit bed area of slab i, ρ(1 − N_i)h (kg m⁻²).
    pub fn slab_mass(&self, i: usize) -> f64 {
        self.props.density * (1.0 - self.concentration[i]).max(MIN_FLUID_FRACTION) * self.thickness
    }

    /// Fluid momentum per unit bed area, Σ ρ(1 − N_i) h u_i (kg m⁻¹ s⁻¹).
    pub fn momentum(&self) -> [f64; 2] {
        let mut p = [0.0; 2];
        for (c, pc) in p.iter_mut().enumerate() {
            *pc = (0..self.len())
                .map(|i| self.slab_mass(i) * self.velocity[c][i])
                .sum();
        }
        p
    }

    /// ν_eff at every interface from the current velocities (eq 3.11), the
    /// conductance K = ρν_eff/Δz and, per component, the derivative of the
    /// stress with respect to the shear, K'_c = ρ ∂τ_c/∂(∂u_c/∂z)/Δz: K' = K where
    /// ν_eff = ν, and K'_c = ρ l²(|u'| + u'_c²/|u'|)/Δz where the eddy viscosity
    /// wins (τ = ρ l²|u'|u', the diagonal of its Jacobian). A free-stream top is one
    /// more interface, at z = n h, half a slab above the top slab's centre.
    fn update_viscosity(&mut self) {
        let (h, n) = (self.thickness, self.len());
        for i in 0..n {
            let (below, dist) = if i == 0 {
                ([0.0, 0.0], 0.5 * h)
            } else {
                ([self.velocity[0][i - 1], self.velocity[1][i - 1]], h)
            };
            let above = [self.velocity[0][i], self.velocity[1][i]];
            let (nu_eff, k, kp) = self.interface(i as f64 * h, dist, below, above);
            self.nu_eff[i] = nu_eff;
            self.conductance[i] = k;
            self.stiffness[0][i] = kp[0];
            self.stiffness[1][i] = kp[1];
        }
        if let Top::FreeStream { velocity } = self.top {
            let below = [self.velocity[0][n - 1], self.velocity[1][n - 1]];
            let (_, k, kp) = self.interface(n as f64 * h, 0.5 * h, below, velocity);
            self.top_conductance = k;
            self.top_stiffness = kp;
        }
    }

    /// (ν_eff, K, K') of the interface at height `z` between velocities `below` and
    /// `above` a distance `dist` apart (see `update_viscosity`).
    fn interface(
        &self,
        z: f64,
        dist: f64,
        below: [f64; 2],
        above: [f64; 2],
    ) -> (f64, f64, [f64; 2]) {
        let nu = self.props.kinematic_viscosity;
        let rho = self.props.density;
        let shear = [(above[0] - below[0]) / dist, (above[1] - below[1]) / dist];
        let magnitude = (shear[0] * shear[0] + shear[1] * shear[1]).sqrt();
        let nu_eff = match &self.mixing {
            Some(m) => m.effective_viscosity(nu, z, magnitude),
            None => nu,
        };
        let k = rho * nu_eff / dist;
        let kp = shear.map(|s| {
            if nu_eff > nu && magnitude > 0.0 {
                rho * (nu_eff + nu_eff * s * s / (magnitude * magnitude)) / dist
            } else {
                k
            }
        });
        (nu_eff, k, kp)
    }

    /// Advance the column by `dt` under the free-stream acceleration `a_inf`
    /// (m s⁻², x and y; evaluate it at mid-step for second order).
    ///
    /// Interface flux (Newton-linearised θ-method): F = K Δu + θ K' (Δu' − Δu),
    /// with Δu the velocity jump across the interface at the start (Δu) and end
    /// (Δu') of the step. For a constant viscosity this is the plain θ-method;
    /// with the eddy viscosity it converges to the steady state where a lagged
    /// (Picard) viscosity would oscillate from step to step at large dt. At a
    /// free-stream top the jump is u∞ − u_top, with u∞ at the end of the step known.
    // Slab-indexed parallel arrays read best with an index.
    #[allow(clippy::needless_range_loop)]
    pub fn step(&mut self, dt: f64, a_inf: [f64; 2]) {
        let n = self.len();
        self.update_viscosity();
        let theta = self.theta;
        for (c, &a) in a_inf.iter().enumerate() {
            // The top face: its conductances and u∞ at the start and end of the step.
            let top = match self.top {
                Top::StressFree => None,
                Top::FreeStream { velocity } => Some((
                    self.top_conductance,
                    self.top_stiffness[c],
                    velocity[c],
                    velocity[c] + a * dt,
                )),
            };
            let u = &self.velocity[c];
            let jump = |j: usize| if j == 0 { u[0] } else { u[j] - u[j - 1] };
            for i in 0..n {
                let m = self.slab_mass(i);
                let (k_below, kp_below) = (self.conductance[i], self.stiffness[c][i]);
                let (k_above, kp_above, jump_above) = if i + 1 < n {
                    (
                        self.conductance[i + 1],
                        self.stiffness[c][i + 1],
                        jump(i + 1),
                    )
                } else if let Some((k, kp, u_inf, _)) = top {
                    (k, kp, u_inf - u[i])
                } else {
                    (0.0, 0.0, 0.0) // zero stress at the top
                };
                let explicit = (k_above - theta * kp_above) * jump_above
                    - (k_below - theta * kp_below) * jump(i);
                self.lower[i] = -theta * kp_below;
                self.upper[i] = -theta * kp_above;
                self.diag[i] = m / dt + theta * (kp_below + kp_above);
                self.rhs[i] = m * u[i] / dt + m * a + self.grain_force[c][i] + explicit;
            }
            // At a free-stream top Δu' = u∞' − u'_top with u∞' known: θK'u∞' is a load.
            if let Some((_, kp, _, u_inf_end)) = top {
                self.rhs[n - 1] += theta * kp * u_inf_end;
            }
            tridiagonal::solve_in_place(
                &self.lower,
                &self.diag,
                &self.upper,
                &mut self.rhs,
                &mut self.sweep,
            );
            let old_u0 = self.velocity[c][0];
            let wall_flux = self.conductance[0] * old_u0
                + theta * self.stiffness[c][0] * (self.rhs[0] - old_u0);
            self.bottom_stress[c] = -wall_flux;
            self.top_stress[c] = top.map_or(0.0, |(k, kp, u_inf, u_inf_end)| {
                let (before, after) =
                    (u_inf - self.velocity[c][n - 1], u_inf_end - self.rhs[n - 1]);
                k * before + theta * kp * (after - before)
            });
            for i in 0..n {
                self.acceleration[c][i] = (self.rhs[i] - self.velocity[c][i]) / dt;
                self.velocity[c][i] = self.rhs[i];
            }
        }
        if let Top::FreeStream { velocity } = &mut self.top {
            for (v, a) in velocity.iter_mut().zip(a_inf) {
                *v += a * dt;
            }
        }
    }
}
