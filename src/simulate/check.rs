//! The checks of a run before it starts: its step, what the scheme's integrators carry
//! ([`crate::schemes::plan::check`]), the membrane's step, its work, the finiteness of every
//! coefficient and the stability of the scheme at this step.

use super::{MAX_MODE_STEPS, RunControl, RunSummary, Sample, SimulationError, Solver, step_count};
use crate::model::daa1::ModalSystem;
use crate::schemes::plan;

/// Input rule, defined once: the time step is positive and below the duration. [`check_run`]
/// applies it to a run; the scenario reader to the file's `solver` table, naming the field.
pub fn time_step_fits(time_step_s: f64, duration_s: f64) -> bool {
    time_step_s > 0.0 && time_step_s < duration_s
}

/// A run that passed [`check_run`]: [`CheckedRun::run`] integrates it without checking again.
#[derive(Debug, Clone, Copy)]
pub struct CheckedRun<'a> {
    system: &'a ModalSystem,
    solver: &'a Solver,
    steps: u64,
}

impl CheckedRun<'_> {
    /// The number of steps the run takes.
    pub fn steps(&self) -> u64 {
        self.steps
    }

    /// [`super::run`] of the checked system and solver.
    pub fn run(
        self,
        extra_probes: &[Vec<f64>],
        control: RunControl,
        observe: impl FnMut(&Sample, &[f64], &[f64]) -> std::io::Result<()>,
    ) -> Result<RunSummary, SimulationError> {
        super::run_checked(
            self.system,
            self.solver,
            self.steps,
            extra_probes,
            control,
            observe,
        )
    }
}

/// Check a run before it starts: step, cavitation, work, the finiteness of every coefficient and
/// the stability of the scheme at this step.
pub fn check_run<'a>(
    system: &'a ModalSystem,
    solver: &'a Solver,
) -> Result<CheckedRun<'a>, SimulationError> {
    check_run_with(system, solver, None)
}

/// What an observer of a run adds to its work at every step, for [`check_run_with`]: its
/// mode-steps and what they are ("the stresses of 81 points × 29 ply faces").
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ObserverWork {
    pub mode_steps_per_step: f64,
    pub what: &'static str,
}

/// [`check_run`] of a run whose observer adds `observer` to every step's work (the stresses of
/// `simulate --stresses`), counted against [`MAX_MODE_STEPS`] with the step's own work.
pub fn check_run_with<'a>(
    system: &'a ModalSystem,
    solver: &'a Solver,
    observer: Option<ObserverWork>,
) -> Result<CheckedRun<'a>, SimulationError> {
    if solver.time_step_auto {
        return Err(SimulationError::StepNotChosen);
    }
    if !time_step_fits(solver.time_step_s, solver.duration_s) {
        return Err(SimulationError::BadTimeStep {
            time_step_s: solver.time_step_s,
            duration_s: solver.duration_s,
        });
    }
    // What the chosen scheme's integrators carry, decided by the plan (the one place).
    plan::check(system, &super::plan_request(solver, false))?;
    if system.membrane.is_some() {
        let phase_rad =
            crate::schemes::exact_membrane::largest_linear_phase(system, solver.time_step_s);
        let largest = crate::schemes::exact_membrane::LARGEST_LINEAR_PHASE;
        if phase_rad.is_nan() || phase_rad > largest {
            // Rounded down to the digits printed, and lowered until that step passes this same
            // check: the advice is accepted when followed.
            let phase = |dt| crate::schemes::exact_membrane::largest_linear_phase(system, dt);
            let mut advised_step_s =
                crate::numfmt::round_down_sig3(solver.time_step_s * largest / phase_rad);
            for _ in 0..1000 {
                if phase(advised_step_s) <= largest {
                    break;
                }
                advised_step_s = crate::numfmt::round_down_sig3(advised_step_s * (1.0 - 1e-3));
            }
            return Err(SimulationError::LinearPhaseTooLarge {
                time_step_s: solver.time_step_s,
                phase_rad,
                advised_step_s,
            });
        }
    }
    let steps = step_count(solver.time_step_s, solver.duration_s);
    let observed = observer.map_or(0.0, |o| o.mode_steps_per_step);
    let mode_steps = steps as f64 * (work_per_step(system) + observed);
    if mode_steps > MAX_MODE_STEPS {
        return Err(SimulationError::TooMuchWork {
            mode_steps,
            steps,
            breakdown: work_breakdown(system, observer),
        });
    }
    system.check_finite()?;
    crate::schemes::stability::check(solver.scheme, system, solver.time_step_s).map_err(|u| {
        SimulationError::Unstable {
            mode: system.mode_label(u.mode_index),
            unstable: u,
            accurate: None,
        }
    })?;
    Ok(CheckedRun {
        system,
        solver,
        steps,
    })
}

/// The work of one step of `system` in mode-steps: its modes, or for modes coupled through the
/// fluid the dense product, whose work grows as the square of the states (3 per mode, 7 with the
/// rotations).
pub fn work_per_step(system: &ModalSystem) -> f64 {
    work_per_step_of(
        system.modes.len(),
        system.fluid_coupling.is_some(),
        system.rotary.is_some(),
    ) + system
        .membrane
        .as_ref()
        .map_or(0.0, |m| m.work_mode_steps())
}

/// The parts of one step's work, as [`SimulationError::TooMuchWork`] states them.
fn work_breakdown(system: &ModalSystem, observer: Option<ObserverWork>) -> String {
    let n = system.modes.len();
    let linear = work_per_step_of(n, system.fluid_coupling.is_some(), system.rotary.is_some());
    let mut parts = vec![if system.fluid_coupling.is_some() {
        format!(
            "{} for the dense product of {n} fluid-coupled modes",
            crate::numfmt::sig(linear, 4)
        )
    } else {
        format!("{n} modes")
    }];
    if let Some(m) = &system.membrane {
        parts.push(format!(
            "{} for the membrane's force evaluation",
            crate::numfmt::sig(m.work_mode_steps(), 4)
        ));
    }
    if let Some(o) = observer {
        parts.push(format!(
            "{} for {}",
            crate::numfmt::sig(o.mode_steps_per_step, 4),
            o.what
        ));
    }
    parts.join(" + ")
}

/// [`work_per_step`] from the mode count and the system's kind alone, before it is built (its
/// set-up, e.g. the exact added-mass matrix, can cost far more than counting).
pub fn work_per_step_of(modes: usize, fluid_coupled: bool, rotary: bool) -> f64 {
    let n = modes as f64;
    match (fluid_coupled, rotary) {
        (true, false) => 9.0 * n.powi(2),
        (true, true) => 49.0 * n.powi(2),
        (false, _) => n,
    }
}
