//! The exact integrator of a plate in large deflection ([`ModalSystem::membrane`], the von
//! Kármán membrane of [`crate::model::membrane`]): Strang splitting of the modal system into
//! its linear part, stepped exactly by the system's linear exact integrator (per mode,
//! fluid-coupled or with rotatory inertia), and the membrane's restoring pressure g(W), whose
//! own flow is exact over any time h because g depends on W alone:
//!
//! ```text
//! kick(h):  V_k ← V_k − h·g_k(W)/ms,   p_k ← p_k + ρw cw·h·g_k(W)/ms,   W unchanged
//! step(Δt) = kick(Δt/2) ∘ exact linear step(Δt) ∘ kick(Δt/2)
//! ```
//! (in Eq. (5), ṗ = −Df p − ρw cw V̇ + c Ṗi, the membrane's share of V̇ enters the pressure; on
//! the baffled plate the same holds for the radiated pressure). The composition is second order
//! in Δt, and in air (ρw cw = 0) symplectic, so the energy error stays bounded over long runs
//! instead of drifting (`tests/model/large_deflection.rs` measures both). The kick that ends a
//! step is the one that starts the next: one membrane evaluation per step.
//!
//! The linear part is exact at any step, but the kicks make the step conditionally stable. For
//! one mode of linear rate ω0 kicked by a membrane stiffness ms·ω_m², the step's matrix has the
//! trace 2cos θ − (ω_mΔt)²·sin θ/θ with θ = ω0Δt, stable while that lies in [−2, 2]: for
//! θ < π while (ω_mΔt)² ≤ 4cos²(θ/2)/(sin θ/θ) (4 as θ → 0, leapfrog's bound), and near every
//! θ = jπ not at all, however weak the membrane. Hence two checks:
//! - before the run, θ_max = Δt·ω0_max ≤ [`LARGEST_LINEAR_PHASE`] (2 rad, away from π) over
//!   the system's modes ([`largest_linear_phase`]);
//! - during the run, every [`STIFFNESS_CHECK_EVERY`] steps, ω_m from the current state (one
//!   warm-started power iteration on the exact tangent: the tangent is symmetric, the Hessian of
//!   the membrane energy, and changes little between checks), against half the bound at θ_max,
//!   (ω_mΔt)² ≤ 2cos²(θ_max/2)/(sin θ_max/θ_max) ([`ExactMembrane::accepted_kick_phase_sq`]).
//!
//! The largest (ω_mΔt)² seen is kept; the run stops with the step to use when it passes.
//!
//! The largest slope |∇w| over the membrane's grid (the validity bound of the von Kármán
//! model) is taken at every step, but evaluated on the grid only when the modal bound
//! Σ |W_k|·max(α_k, β_k) ≥ |∇w| is above the largest so far ([`ExactMembrane::slope_evaluations`]):
//! the same largest as evaluating every step, at part of the cost (measured: 22–24 % of the
//! steps on the thick and thin CFRP plates, 51 % on the thin steel plate's 10 ms step load,
//! whose slope keeps rising for a while; one evaluation is about 37 % of a membrane
//! evaluation).

use super::{ModalStates, Stepper};
use crate::model::daa1::ModalSystem;
use crate::model::membrane::VonKarman;
use std::sync::Arc;

/// Steps between two estimates of the membrane's stiffest rate (each costs about two membrane
/// evaluations: 14 % on top of the one per step).
pub const STIFFNESS_CHECK_EVERY: u64 = 16;

/// The largest Δt·ω0 over the modes a large-deflection run accepts \[rad\]: below π, where
/// the splitting is unstable at any membrane strength.
pub const LARGEST_LINEAR_PHASE: f64 = 2.0;

/// Δt·ω0_max of `system` at the step `time_step_s` (ω0² the modes' linear ω²).
pub fn largest_linear_phase(system: &ModalSystem, time_step_s: f64) -> f64 {
    let largest = system
        .modes
        .iter()
        .fold(0.0f64, |s, m| s.max(m.omega_sq_per_s2));
    largest.sqrt() * time_step_s
}

#[derive(Debug, Clone)]
pub struct ExactMembrane {
    linear: Box<Stepper>,
    membrane: Arc<VonKarman>,
    half_step_s: f64,
    inverse_mass: f64,
    impedance: f64,
    /// W and g(W) of the last evaluation (the kick ending a step starts the next), once
    /// there was one.
    cached_w: Vec<f64>,
    cached_g: Vec<f64>,
    cached: bool,
    /// The buffers of the membrane's evaluation, reused every step.
    work: Box<crate::model::membrane::Workspace>,
    /// The second workspace of the tangent's product (v's fields), and its result.
    tangent_work: Box<crate::model::membrane::Workspace>,
    tangent_out: Vec<f64>,
    steps: u64,
    /// The power iteration's vector, kept between estimates.
    direction: Vec<f64>,
    /// The largest (Δt·ω_m)² estimated so far, and when.
    largest_phase_sq: f64,
    largest_phase_t_s: f64,
    time_step_s: f64,
    /// The accepted (Δt·ω_m)² at this step ([`ExactMembrane::accepted_kick_phase_sq`]).
    accepted_phase_sq: f64,
    /// The largest slope |∇w| over the plate grid at every step so far \[rad\].
    largest_slope_rad: f64,
    /// Each mode's largest shape slope ([`VonKarman::slope_bounds_per_m`]): a step whose
    /// Σ |W_k|·bound_k is not above the largest slope so far cannot raise it, and is skipped.
    slope_bounds_per_m: Vec<f64>,
    /// Steps whose slope was evaluated on the grid (the others were skipped by the bound).
    slope_evaluations: u64,
}

impl ExactMembrane {
    /// The membrane of `system` (which must have one) around the linear exact stepper `linear`.
    ///
    /// # Panics
    /// If `system` has no membrane (a programming error: the plan builds this stepper only for
    /// a system in large deflection).
    pub fn new(system: &ModalSystem, linear: Stepper, time_step_s: f64) -> ExactMembrane {
        let membrane = system
            .membrane
            .clone()
            .expect("ExactMembrane steps a system in large deflection");
        let n = system.modes.len();
        ExactMembrane {
            linear: Box::new(linear),
            half_step_s: 0.5 * time_step_s,
            inverse_mass: 1.0 / system.areal_mass_kg_per_m2,
            impedance: system.fluid.impedance_pa_s_per_m(),
            cached_w: vec![0.0; n],
            cached_g: vec![0.0; n],
            cached: false,
            work: Box::new(membrane.workspace()),
            tangent_work: Box::new(membrane.workspace()),
            tangent_out: vec![0.0; n],
            steps: 0,
            direction: (0..n).map(|k| 1.0 / (1 + k) as f64).collect(),
            largest_phase_sq: 0.0,
            largest_phase_t_s: 0.0,
            time_step_s,
            accepted_phase_sq: Self::accepted_kick_phase_sq(largest_linear_phase(
                system,
                time_step_s,
            )),
            largest_slope_rad: 0.0,
            slope_bounds_per_m: membrane.slope_bounds_per_m(),
            slope_evaluations: 0,
            membrane,
        }
    }

    /// Half the stability bound of the kicked step at the linear phase θ:
    /// 2cos²(θ/2)/(sin θ/θ) (2 as θ → 0); 0 at θ ≥ π.
    pub fn accepted_kick_phase_sq(theta: f64) -> f64 {
        if theta >= std::f64::consts::PI {
            return 0.0;
        }
        2.0 * (theta / 2.0).cos().powi(2) / super::sinc(theta)
    }

    pub fn coefficients_finite(&self) -> bool {
        self.linear.coefficients_finite()
    }

    /// g(W) of the states' W, from the cache when the last evaluation was there.
    fn evaluate_at(&mut self, w: &[f64]) {
        if !(self.cached && self.cached_w.as_slice() == w) {
            self.membrane
                .restoring_pressure_into(w, &mut self.work, &mut self.cached_g);
            self.cached_w.copy_from_slice(w);
            self.cached = true;
        }
    }

    /// The restoring pressure g(W) \[Pa\] of the last evaluation when it was at `w` (after a
    /// step, at its end state: the kick that ends it evaluates there).
    pub fn restoring_at(&self, w: &[f64]) -> Option<&[f64]> {
        (self.cached && self.cached_w.as_slice() == w).then_some(self.cached_g.as_slice())
    }

    fn kick(&mut self, st: &mut ModalStates) {
        self.evaluate_at(&st.w_m);
        let (h, inv_ms, rc) = (self.half_step_s, self.inverse_mass, self.impedance);
        for (k, gk) in self.cached_g.iter().enumerate() {
            let dv = h * gk * inv_ms;
            st.v_m_per_s[k] -= dv;
            st.p_pa[k] += rc * dv;
        }
    }

    pub fn step(&mut self, system: &ModalSystem, st: &mut ModalStates, t_n_s: f64) {
        self.kick(st);
        self.linear.step(system, st, t_n_s);
        self.kick(st);
        self.steps += 1;
        self.observe_slope(&st.w_m);
        if self.steps.is_multiple_of(STIFFNESS_CHECK_EVERY) {
            let w = st.w_m.clone();
            let lambda = self.power_iteration(&w, 1);
            let phase_sq = lambda * self.inverse_mass * self.time_step_s.powi(2);
            if phase_sq.is_nan() || phase_sq > self.largest_phase_sq {
                self.largest_phase_sq = phase_sq;
                self.largest_phase_t_s = t_n_s + self.time_step_s;
            }
        }
    }

    /// `iterations` power iterations on the tangent at W from the kept direction: the largest
    /// |eigenvalue| estimate \[Pa/m\] (+∞ if the tangent is not finite).
    fn power_iteration(&mut self, w: &[f64], iterations: usize) -> f64 {
        let mut lambda = 0.0;
        for _ in 0..iterations {
            self.membrane.tangent_times_into(
                w,
                &self.direction,
                &mut self.work,
                &mut self.tangent_work,
                &mut self.tangent_out,
            );
            let t = &self.tangent_out;
            let norm = t.iter().map(|x| x * x).sum::<f64>().sqrt();
            let length = self.direction.iter().map(|x| x * x).sum::<f64>().sqrt();
            if !norm.is_finite() {
                return f64::INFINITY;
            }
            if norm == 0.0 {
                return 0.0;
            }
            lambda = norm / length;
            for (d, x) in self.direction.iter_mut().zip(t) {
                *d = x / norm;
            }
        }
        lambda
    }

    /// ω_m \[rad/s\]: the square root of the largest eigenvalue of the membrane tangent over
    /// ms at W, by power iteration (converged from the kept direction).
    pub fn stiffest_rate_per_s(&mut self, w: &[f64]) -> f64 {
        (self.power_iteration(w, 30) * self.inverse_mass).sqrt()
    }

    /// The largest (Δt·ω_m)² estimated during the run, the time of that estimate, and the
    /// accepted value at this step.
    pub fn largest_kick_phase_sq(&self) -> (f64, f64, f64) {
        (
            self.largest_phase_sq,
            self.largest_phase_t_s,
            self.accepted_phase_sq,
        )
    }

    /// Take the slope of the displacement `w_m` into the largest: on the grid only when the
    /// modal bound Σ |W_k|·max(α_k, β_k) is above the largest so far (below it the grid's
    /// slope cannot be), so the result is the largest over every step.
    fn observe_slope(&mut self, w_m: &[f64]) {
        let bound: f64 = w_m
            .iter()
            .zip(&self.slope_bounds_per_m)
            .map(|(w, b)| w.abs() * b)
            .sum();
        if bound > self.largest_slope_rad || bound.is_nan() {
            self.slope_evaluations += 1;
            self.largest_slope_rad = self
                .largest_slope_rad
                .max(self.membrane.largest_slope_into(w_m, &mut self.work));
        }
    }

    /// The largest slope |∇w| over the plate grid at every step so far \[rad\].
    pub fn largest_slope_rad(&self) -> f64 {
        self.largest_slope_rad
    }

    /// How many steps had their slope evaluated on the grid (the others could not raise it).
    pub fn slope_evaluations(&self) -> u64 {
        self.slope_evaluations
    }

    /// Whether the largest (Δt·ω_m)² seen is above the accepted one.
    pub fn step_too_large(&self) -> bool {
        self.largest_phase_sq.is_nan() || self.largest_phase_sq > self.accepted_phase_sq
    }
}
