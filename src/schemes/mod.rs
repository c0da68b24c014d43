//! Time schemes for the DAA1 modal system ([`crate::model::daa1`]): the paper's NSFD (Eqs. (15)–(16),
//! (25a)–(25d)), classical RK4, and the exact exponential integrator used as the verification
//! reference. All three share the state layout (structure of arrays over modes) and precompute
//! every per-mode coefficient so the step loop has no transcendental call and no allocation; the
//! cavitation clamp is applied between steps by [`crate::simulate`], whatever the scheme.

pub mod blocked;
pub mod eigen;
pub mod exact;
pub mod exact_coupled;
pub mod exact_membrane;
pub mod exact_rotary;
pub mod nsfd;
pub mod plan;
pub mod real;
pub mod rk4;
pub mod stability;

use crate::model::daa1::ModalSystem;

/// Time scheme.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Scheme {
    /// The paper's nonstandard finite differences, Eqs. (15)–(16), (25a)–(25d).
    Nsfd,
    /// Classical fourth-order Runge–Kutta on the same first-order system.
    Rk4,
    /// Exact exponential integrator of the linear system with its forcing.
    Exact,
}

impl Scheme {
    /// Every scheme, in the order the report's figures list them.
    pub const ALL: [Scheme; 3] = [Scheme::Nsfd, Scheme::Exact, Scheme::Rk4];

    /// The paper's own scheme (its NSFD, Sec. 2.1), which its run times of Table 5 are for.
    pub const PAPERS: Scheme = Scheme::Nsfd;

    /// The order p of the scheme's error in the peak, ε ∝ Δt^p: NSFD's lagged total pressure
    /// makes it first order (measured 0.99 over 1e-5 → 1e-6 s on the steel plate of
    /// [`crate::simulate::accuracy`], `tests/model/verification.rs`,
    /// `estimate_error_falls_with_the_schemes_order`), RK4
    /// fourth; the exact propagator has no error from the step (infinite order).
    pub fn peak_error_order(self) -> f64 {
        match self {
            Scheme::Nsfd => 1.0,
            Scheme::Rk4 => 4.0,
            Scheme::Exact => f64::INFINITY,
        }
    }

    /// Whether its peak carries an error from the step (NSFD, RK4), which `solver.tolerance`
    /// bounds; the exact propagator's does not.
    pub fn has_step_error(self) -> bool {
        self != Scheme::Exact
    }

    pub fn name(&self) -> &'static str {
        match self {
            Scheme::Nsfd => "nsfd",
            Scheme::Rk4 => "rk4",
            Scheme::Exact => "exact",
        }
    }
}

/// Modal state, one entry per mode.
#[derive(Debug, Clone, PartialEq)]
pub struct ModalStates {
    pub w_m: Vec<f64>,
    pub v_m_per_s: Vec<f64>,
    pub p_pa: Vec<f64>,
    /// (Ψx \[rad\], Ψy \[rad\], Ψ̇x, Ψ̇y \[rad/s\]) per mode when the plate carries rotatory
    /// inertia ([`ModalSystem::rotary`]); empty otherwise.
    pub rotations: Vec<[f64; 4]>,
}

impl ModalStates {
    /// W = V = 0, p = c·P0 (Sec. 2.1); V = [`ModalSystem::initial_velocity_m_per_s`] where
    /// the system starts in motion.
    pub fn initial(system: &ModalSystem) -> ModalStates {
        let n = system.modes.len();
        let p0 = system.wave.peak_pressure_pa();
        ModalStates {
            w_m: vec![0.0; n],
            v_m_per_s: if system.initial_velocity_m_per_s.is_empty() {
                vec![0.0; n]
            } else {
                system.initial_velocity_m_per_s.clone()
            },
            p_pa: system
                .modes
                .iter()
                .map(|m| m.initial_pressure_coefficient * p0)
                .collect(),
            rotations: match &system.rotary {
                Some(_) => vec![[0.0; 4]; n],
                None => Vec::new(),
            },
        }
    }
}

/// Largest |a − b| over the largest |b|: the tests' measure of how far two state vectors are.
#[cfg(test)]
pub(crate) fn rel_gap(a: &[f64], b: &[f64]) -> f64 {
    let scale = b.iter().fold(0.0f64, |s, x| s.max(x.abs()));
    a.iter()
        .zip(b)
        .fold(0.0f64, |s, (x, y)| s.max((x - y).abs()))
        / scale
}

/// D = diag(Df): the uncoupled modes written as a fluid coupling (the tests of the coupled
/// integrators against the per-mode ones).
#[cfg(test)]
pub(crate) fn diagonal_coupling(system: &ModalSystem) -> nalgebra::DMatrix<f64> {
    let n = system.modes.len();
    nalgebra::DMatrix::from_fn(n, n, |i, j| {
        if i == j {
            system.modes[i].decay_rate_per_s
        } else {
            0.0
        }
    })
}

/// Incident pressure and its rate at one instant.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Incident {
    pub pressure_pa: f64,
    pub rate_pa_per_s: f64,
}

impl Incident {
    pub fn at(system: &ModalSystem, t_s: f64) -> Incident {
        let pressure_pa = system.wave.pressure_pa(t_s);
        Incident {
            pressure_pa,
            rate_pa_per_s: system.wave.rate_at_pressure(pressure_pa),
        }
    }
}

/// sin(x)/x, exact to rounding for all x.
pub(crate) fn sinc(x: f64) -> f64 {
    if x.abs() < 1e-4 {
        1.0 - x * x / 6.0
    } else {
        x.sin() / x
    }
}

/// (1 − e^(−x))/x, exact to rounding for all x ≥ 0.
pub(crate) fn one_minus_exp_over(x: f64) -> f64 {
    if x.abs() < 1e-8 {
        1.0 - x / 2.0
    } else {
        -(-x).exp_m1() / x
    }
}

/// A step a stepper's own check refused ([`Stepper::step_trouble`]): the stiffest membrane
/// rate's (Δt·ω_m)² against what the step accepts, and when it was estimated.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StepTrouble {
    /// The estimate passed the bound (else the state diverged between two estimates).
    pub too_large: bool,
    pub phase_sq: f64,
    pub t_s: f64,
    pub accepted_sq: f64,
}

/// One configured scheme, ready to step a system.
#[derive(Debug, Clone)]
pub enum Stepper {
    Nsfd(nsfd::Nsfd),
    Rk4(rk4::Rk4),
    Exact(exact::Exact),
    /// The exact integrator of a fluid-coupled system (full exact added-mass matrix), with or
    /// without rotatory inertia.
    ExactCoupled(exact_coupled::ExactCoupled),
    /// The exact integrator of a plate with rotatory inertia (rotations as states).
    ExactRotary(exact_rotary::ExactRotary),
    /// The exact linear integrator with the von Kármán membrane's kicks (large deflection).
    ExactMembrane(exact_membrane::ExactMembrane),
}

impl Stepper {
    pub fn new(scheme: Scheme, system: &ModalSystem, time_step_s: f64) -> Stepper {
        if scheme == Scheme::Exact && system.membrane.is_some() {
            let linear = Stepper::linear(scheme, system, time_step_s);
            return Stepper::ExactMembrane(exact_membrane::ExactMembrane::new(
                system,
                linear,
                time_step_s,
            ));
        }
        Stepper::linear(scheme, system, time_step_s)
    }

    /// The stepper of the linear part of `system` (its membrane, if any, left out).
    fn linear(scheme: Scheme, system: &ModalSystem, time_step_s: f64) -> Stepper {
        match scheme {
            Scheme::Nsfd => Stepper::Nsfd(nsfd::Nsfd::new(system, time_step_s)),
            Scheme::Rk4 => Stepper::Rk4(rk4::Rk4::new(system, time_step_s)),
            Scheme::Exact => match (&system.fluid_coupling, &system.rotary) {
                (Some(d), _) => {
                    Stepper::ExactCoupled(exact_coupled::ExactCoupled::new(system, d, time_step_s))
                }
                (None, Some(r)) => {
                    Stepper::ExactRotary(exact_rotary::ExactRotary::new(system, r, time_step_s))
                }
                (None, None) => Stepper::Exact(exact::Exact::new(system, time_step_s)),
            },
        }
    }

    /// Whether every precomputed step coefficient is finite (an extreme step against the
    /// system's frequencies can overflow them).
    pub fn coefficients_finite(&self) -> bool {
        match self {
            Stepper::Nsfd(s) => s.coefficients_finite(),
            Stepper::Rk4(_) => true,
            Stepper::Exact(s) => s.coefficients_finite(),
            Stepper::ExactCoupled(s) => s.coefficients_finite(),
            Stepper::ExactRotary(s) => s.coefficients_finite(),
            Stepper::ExactMembrane(s) => s.coefficients_finite(),
        }
    }

    /// The stepper's own check of the step just taken, if it has one and it failed: the
    /// membrane's stiffening against its kick's stability bound, or a state that diverged
    /// between two estimates of it ([`exact_membrane::ExactMembrane`]).
    pub fn step_trouble(&self, states: &ModalStates) -> Option<StepTrouble> {
        let Stepper::ExactMembrane(m) = self else {
            return None;
        };
        let diverged = || {
            let bad = |v: &[f64]| v.iter().any(|x| !x.is_finite());
            bad(&states.w_m)
                || bad(&states.v_m_per_s)
                || bad(&states.p_pa)
                || states.rotations.iter().any(|r| bad(r))
        };
        if !(m.step_too_large() || diverged()) {
            return None;
        }
        let (phase_sq, t_s, accepted_sq) = m.largest_kick_phase_sq();
        Some(StepTrouble {
            too_large: m.step_too_large(),
            phase_sq,
            t_s,
            accepted_sq,
        })
    }

    /// The membrane's restoring pressure g(W) the step just evaluated at `w_m`, when it has
    /// one (large deflection), for the output's acceleration.
    pub fn restoring_at(&self, w_m: &[f64]) -> Option<&[f64]> {
        match self {
            Stepper::ExactMembrane(m) => m.restoring_at(w_m),
            _ => None,
        }
    }

    /// The largest slope |∇w| over the plate at every step \[rad\], for a stepper that tracks
    /// it (large deflection).
    pub fn largest_slope_rad(&self) -> Option<f64> {
        match self {
            Stepper::ExactMembrane(m) => Some(m.largest_slope_rad()),
            _ => None,
        }
    }

    /// Advance every mode from t_n to t_n + Δt.
    pub fn step(&mut self, system: &ModalSystem, states: &mut ModalStates, t_n_s: f64) {
        match self {
            Stepper::Nsfd(s) => s.step(system, states, t_n_s),
            Stepper::Rk4(s) => s.step(system, states, t_n_s),
            Stepper::Exact(s) => s.step(system, states, t_n_s),
            Stepper::ExactCoupled(s) => s.step(system, states, t_n_s),
            Stepper::ExactRotary(s) => s.step(system, states, t_n_s),
            Stepper::ExactMembrane(s) => s.step(system, states, t_n_s),
        }
    }

    /// Floating-point operations per mode and step of `scheme`, counted on its per-mode update
    /// ([`real`]); the per-step incident-pressure evaluation (one exponential for NSFD and exact,
    /// three for RK4) is shared by all modes and not included.
    pub fn operations_per_mode_step(scheme: Scheme) -> u64 {
        Self::counted_mode_step(scheme).operations
    }

    /// Evaluations of the DAA1 right-hand side per mode and step of `scheme`, counted where
    /// they happen: on the calls its per-mode update makes to [`rk4::rate`] ([`real`]).
    pub fn rhs_evaluations_per_mode_step(scheme: Scheme) -> u64 {
        Self::counted_mode_step(scheme).rhs_evaluations
    }

    fn counted_mode_step(scheme: Scheme) -> real::Counts {
        match scheme {
            Scheme::Nsfd => nsfd::Nsfd::counted_mode_step(),
            Scheme::Rk4 => rk4::Rk4::counted_mode_step(),
            Scheme::Exact => exact::Exact::counted_mode_step(),
        }
    }
}
