//! Why a run was refused or stopped ([`SimulationError`]).

use super::{MAX_MODE_STEPS, accuracy};
use crate::schemes::plan;

/// Why a run was refused or stopped. Each message names the scenario field to change.
#[derive(Debug, thiserror::Error)]
pub enum SimulationError {
    /// No integrator of the chosen scheme carries this run ([`plan::check`]).
    #[error(transparent)]
    Refused(#[from] plan::Refusal),
    #[error(
        "solver.time_step = {} s is too large for a large-deflection run: the fastest mode turns by Δt·ω = {} rad per step, above the accepted {} rad (the membrane's kicks make the step unstable near π, at any amplitude); lower solver.time_step to at most {} s, or lower structure.modes",
        crate::numfmt::sig(*time_step_s, 4),
        crate::numfmt::sig(*phase_rad, 3),
        crate::schemes::exact_membrane::LARGEST_LINEAR_PHASE,
        crate::numfmt::sig(*advised_step_s, 3)
    )]
    LinearPhaseTooLarge {
        time_step_s: f64,
        phase_rad: f64,
        /// The largest step of three significant digits whose phase is accepted (checked).
        advised_step_s: f64,
    },
    #[error(
        "solver.time_step = {} s is too large for the membrane stiffening of this large-deflection run: at t = {} s (Δt·ω_m)² of the stiffest membrane rate ω_m reached {}, above the {} this step accepts (half its stability bound); lower solver.time_step to about {} s or less",
        crate::numfmt::sig(*time_step_s, 4),
        crate::numfmt::sig(*t_s, 4),
        crate::numfmt::sig(*phase_sq, 3),
        crate::numfmt::sig(*accepted_sq, 3),
        crate::numfmt::sig(crate::numfmt::round_down_sig3(time_step_s * (accepted_sq / phase_sq).sqrt()), 3)
    )]
    MembraneStepTooLarge {
        time_step_s: f64,
        t_s: f64,
        phase_sq: f64,
        accepted_sq: f64,
    },
    #[error(
        "the large-deflection run diverged at t = {} s, between two estimates of the membrane's stiffening ((Δt·ω_m)² was last {}, against the {} solver.time_step = {} s accepts); no result is written: lower solver.time_step to at most {} s (half this step: the stiffening grew faster than its estimates, so no bound is known; halve it again if the run diverges again)",
        crate::numfmt::sig(*t_s, 4),
        crate::numfmt::sig(*phase_sq, 3),
        crate::numfmt::sig(*accepted_sq, 3),
        crate::numfmt::sig(*time_step_s, 4),
        crate::numfmt::sig(crate::numfmt::round_down_sig3(time_step_s / 2.0), 3)
    )]
    MembraneDiverged {
        time_step_s: f64,
        t_s: f64,
        phase_sq: f64,
        accepted_sq: f64,
    },
    #[error(
        "solver.time_step = {time_step_s} s must be > 0 and below solver.duration = {duration_s} s"
    )]
    BadTimeStep { time_step_s: f64, duration_s: f64 },
    #[error(
        "this run needs {mode_steps:.3e} mode-steps ({steps} steps, solver.duration / solver.time_step, × {} per step: {breakdown}), more than the limit of {MAX_MODE_STEPS:e} (about two minutes): raise solver.time_step, shorten solver.duration or lower structure.modes",
        crate::numfmt::sig(*mode_steps / *steps as f64, 4)
    )]
    TooMuchWork {
        mode_steps: f64,
        steps: u64,
        /// What one step costs, part by part ("36 modes + 1.049e6 for the membrane's forces").
        breakdown: String,
    },
    #[error(
        "solver.scheme = \"{}\" is unstable at solver.time_step = {} s: mode {mode} has a spectral radius of {} per step, so the run would grow without bound; the largest stable step is about {} s{}, or use scheme = \"exact\", which is stable and has no error from the scheme at any step",
        .unstable.scheme.name(),
        crate::numfmt::sig(.unstable.time_step_s, 4),
        crate::numfmt::sig(.unstable.spectral_radius, 4),
        crate::numfmt::sig(.unstable.largest_stable_step_s, 3),
        accuracy::after_stable_step(.unstable.largest_stable_step_s, .accurate.as_deref())
    )]
    Unstable {
        unstable: crate::schemes::stability::Unstable,
        mode: String,
        /// The largest step within `solver.tolerance` and that tolerance, when the run's
        /// accuracy is asked for ([`accuracy::checked_run`]).
        accurate: Option<Box<(accuracy::StepAdvice, f64)>>,
    },
    #[error("{0}")]
    Inaccurate(Box<accuracy::Inaccurate>),
    #[error(transparent)]
    NonFinite(#[from] crate::model::daa1::NonFinite),
    #[error(transparent)]
    Membrane(#[from] crate::model::membrane::MembraneError),
    #[error(transparent)]
    NoStep(#[from] super::auto_step::NoStep),
    /// A solver with `time_step = "auto"` handed to a run before its step was chosen (a
    /// programming error: [`super::auto_step::choose`] gives the run's solver).
    #[error(
        "solver.time_step = \"auto\" reached a run before its step was chosen; this command does not choose the step yet: give solver.time_step in seconds"
    )]
    StepNotChosen,
    /// The stresses of a candidate step of `time_step = "auto"` could not be set up.
    #[error("{0}")]
    StressSetup(String),
    /// The two-step's stage II cannot be written from this system ([`crate::model::two_step`]).
    #[error(transparent)]
    TwoStep(#[from] crate::model::two_step::TwoStepError),
    #[error(transparent)]
    StaticNotConverged(#[from] crate::model::membrane::NotConverged),
    #[error(
        "the run diverged: {quantity} is {value} at t = {t_s} s; no result is written (check the inputs, or use scheme = \"exact\")"
    )]
    Diverged {
        quantity: &'static str,
        value: f64,
        t_s: f64,
    },
    #[error("interrupted at t = {} s: no result is written", crate::numfmt::sig(*t_s, 6))]
    Interrupted { t_s: f64 },
    #[error("writing the output")]
    Output(#[source] std::io::Error),
}
