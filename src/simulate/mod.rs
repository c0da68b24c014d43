//! Time integration of a [`ModalSystem`] with a chosen scheme: the output history at a point
//! (deflection, velocity, acceleration, total and scattered pressure), peaks, and the cavitation
//! clamp of Sec. 2.1: whenever the total pressure is ≤ 0, only the scattered pressure is changed,
//! so that the total pressure is 0 (applied after every step, identically in every scheme).

use crate::model::daa1::ModalSystem;
use crate::schemes::blocked::Blocked;
use crate::schemes::exact::Exact;
use crate::schemes::plan::{self, PlanRequest};
use crate::schemes::{ModalStates, Scheme, Stepper};

/// Solver settings.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Solver {
    pub scheme: Scheme,
    pub time_step_s: f64,
    pub duration_s: f64,
    pub cavitation: bool,
    pub output_every: u64,
    /// Whether the exact scheme may step from output to output when it can (no cavitation,
    /// `output_every` > 1); `bench` turns it off to time the Δt step loop itself.
    pub exact_output_interval: bool,
    /// `solver.tolerance`: the largest relative error in the peak deflection a run of an
    /// explicit scheme (NSFD, RK4) may carry, estimated before the run against the exact
    /// propagator on the same steps ([`accuracy`]); default [`accuracy::DEFAULT_TOLERANCE`].
    pub tolerance: f64,
    /// `solver.time_step = "auto"`: `time_step_s` is then the output interval, the largest
    /// candidate, and the step is chosen by [`auto_step::choose`] before the run ([`run`]
    /// refuses a solver whose step is still to be chosen).
    pub time_step_auto: bool,
}

/// One output sample at the probe point.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Sample {
    pub t_s: f64,
    pub w_m: f64,
    pub v_m_per_s: f64,
    pub a_m_per_s2: f64,
    pub p_total_pa: f64,
    pub p_scattered_pa: f64,
}

/// A run's output.
#[derive(Debug, Clone, PartialEq)]
pub struct History {
    pub samples: Vec<Sample>,
    /// Largest Σ e_k W_k² (plus the membrane energy in large deflection) over the output samples
    /// \[J for a plate, J/m² for the rigid plate\].
    pub peak_strain_energy: f64,
    /// Time of the first output sample at which cavitation clamped the pressure, if any.
    pub first_cavitation_s: Option<f64>,
    /// Extra linear outputs Σ weight_k W_k (e.g. ply stresses), one series per probe.
    pub extra: Vec<Vec<f64>>,
}

impl History {
    /// (max w, time of max w) at the probe.
    pub fn peak_deflection(&self) -> (f64, f64) {
        self.samples
            .iter()
            .fold((f64::NEG_INFINITY, 0.0), |(w, t), s| {
                if s.w_m > w { (s.w_m, s.t_s) } else { (w, t) }
            })
    }
}

/// Most mode-steps (steps × modes) one run may take: one to two minutes at the 0.6–1.4 ns per
/// mode-step measured for NSFD and the exact integrator on a 2-core machine (`report/TIMING.md`;
/// the spread is the machine's load), so a run can never go on for days by a typing slip in
/// `time_step` or `duration`.
pub const MAX_MODE_STEPS: f64 = 1e11;

/// Number of steps covering `duration` with `time_step` (the last step ends at or just past it).
pub fn step_count(time_step_s: f64, duration_s: f64) -> u64 {
    (duration_s / time_step_s - 1e-9).ceil().max(1.0) as u64
}
/// Optional feedback for long runs, and their cancellation.
#[derive(Default, Clone, Copy)]
pub struct RunControl<'a> {
    /// Called now and then with (steps done, steps in all).
    pub progress: Option<&'a dyn Fn(u64, u64)>,
    /// Threads for the blocked step loops (0 or 1: one). Each thread steps its own range of
    /// mode groups; the modal states do not depend on it, the outputs' sums over the modes only
    /// by rounding (their order).
    pub threads: usize,
    /// Polled with the progress: once set, the run ends with [`SimulationError::Interrupted`]
    /// (the commands pass the signal flag, [`crate::files::interrupt::flag`]; none: the run
    /// is not cancelled).
    pub cancel: Option<&'a std::sync::atomic::AtomicBool>,
    /// The observer reads the modal deflections W of every output (the stresses of
    /// [`crate::model::stress::field`]): the run keeps its modal states at every output (no
    /// blocked loops, which carry only the outputs' sums).
    pub states: bool,
}

impl RunControl<'_> {
    /// Whether the run was asked to stop.
    pub fn cancelled(&self) -> bool {
        self.cancel
            .is_some_and(|c| c.load(std::sync::atomic::Ordering::Relaxed))
    }
}

/// Steps between two polls of the interrupt flag, the finiteness guard and the progress callback
/// (also the block length of the blocked loops).
const POLL_EVERY_STEPS: u64 = 4096;

/// [`POLL_EVERY_STEPS`] of a run in large deflection, whose steps cost about 5–50 µs (a membrane
/// evaluation each, measured 2026-12-25): 64 steps are at most about 3 ms, well inside the interrupt's grace.
const POLL_EVERY_MEMBRANE_STEPS: u64 = 64;
pub use crate::schemes::plan::cavitation_modelled;
/// Integrate `system` with `solver`, handing every output sample, the `extra_probes` outputs
/// Σ weight_k W_k at that instant, and the modal deflections W \[m\] (empty unless probes are
/// asked or `control.states` is set) to `observe` as it is computed, so memory stays flat
/// whatever the duration. The run is checked first ([`check_run`]); a non-finite state ends it
/// with [`SimulationError::Diverged`], an interrupt (Ctrl-C) with [`SimulationError::Interrupted`].
pub fn run(
    system: &ModalSystem,
    solver: &Solver,
    extra_probes: &[Vec<f64>],
    control: RunControl,
    observe: impl FnMut(&Sample, &[f64], &[f64]) -> std::io::Result<()>,
) -> Result<RunSummary, SimulationError> {
    check_run(system, solver)?.run(extra_probes, control, observe)
}

/// [`run`] after its check: the plan's strategy, each recording through one [`Recorder`].
fn run_checked(
    system: &ModalSystem,
    solver: &Solver,
    steps: u64,
    extra_probes: &[Vec<f64>],
    control: RunControl,
    observe: impl FnMut(&Sample, &[f64], &[f64]) -> std::io::Result<()>,
) -> Result<RunSummary, SimulationError> {
    let plan = plan::plan(
        system,
        &plan_request(solver, !extra_probes.is_empty() || control.states),
    )?;
    let states = ModalStates::initial(system);
    let mut rec = Recorder::new(system, steps, extra_probes, control, observe);
    let first = rec.states(&states, 0.0, None)?;
    plan.drive(Driver {
        system,
        solver,
        states,
        first,
        rec,
    })
}

/// A checked run, its initial states and first sample recorded, waiting for its strategy.
struct Driver<'a, F> {
    system: &'a ModalSystem,
    solver: &'a Solver,
    states: ModalStates,
    first: Sample,
    rec: Recorder<'a, F>,
}

impl<F> plan::Drive for Driver<'_, F>
where
    F: FnMut(&Sample, &[f64], &[f64]) -> std::io::Result<()>,
{
    type Output = Result<RunSummary, SimulationError>;

    fn blocked(self, blocked: Blocked) -> Self::Output {
        blocked::run(self.system, self.solver, blocked, self.rec)
    }

    // Both propagators by value: the blocked loops copy them, and they are dropped before the
    // run (their memory is reused: fewer fresh pages).
    fn blocked_at_output_interval(self, fine: Exact, coarse: Exact) -> Self::Output {
        blocked::run_at_output_interval(
            self.system,
            self.solver,
            fine,
            coarse,
            self.first,
            self.rec,
        )
    }

    fn at_output_interval(self, fine: Stepper, coarse: Stepper) -> Self::Output {
        let (system, solver) = (self.system, self.solver);
        output_interval::run(
            system,
            solver,
            (fine, coarse),
            self.states,
            self.first,
            self.rec,
        )
    }

    fn every_step(self, stepper: Stepper) -> Self::Output {
        every_step::run(self.system, self.solver, stepper, self.states, self.rec)
    }
}

pub mod accuracy;
pub mod answer;
pub mod auto_step;
mod blocked;
mod check;
mod csv;
mod error;
mod every_step;
mod output_interval;
mod record;
mod summary;

pub use check::{
    CheckedRun, ObserverWork, check_run, check_run_with, time_step_fits, work_per_step,
    work_per_step_of,
};
pub use csv::{
    CSV_HEADER, CSV_HEADER_WITH_FAILURE, CSV_HEADER_WITH_PLY_STRESSES, CSV_HEADER_WITH_STRESSES,
    CSV_HEADERS, CSV_INTEGER_COLUMNS, csv_numbers, to_csv,
};
pub use error::SimulationError;
use record::Recorder;
pub use summary::{PressureRecord, RunSummary, decay_warning, peak_at_end_warning};

/// What the run plan of `solver` depends on.
fn plan_request(solver: &Solver, extra_probes: bool) -> PlanRequest {
    PlanRequest {
        scheme: solver.scheme,
        time_step_s: solver.time_step_s,
        output_every: solver.output_every.max(1),
        cavitation: solver.cavitation,
        extra_probes,
        exact_output_interval: solver.exact_output_interval,
    }
}

/// Whether [`run`] steps the exact scheme from output to output (one e^{M·kΔt} per output,
/// the peak refined on the Δt grid): [`PlanRequest::at_output_interval`].
pub fn at_output_interval(solver: &Solver) -> bool {
    plan_request(solver, false).at_output_interval()
}

/// Integrate `system` with `solver` and keep the whole history in memory (the cases' use);
/// `extra_probes` are weight vectors on W (one series per probe).
pub fn simulate(
    system: &ModalSystem,
    solver: &Solver,
    extra_probes: &[Vec<f64>],
) -> Result<History, SimulationError> {
    simulate_with(system, solver, extra_probes, RunControl::default())
}

/// [`simulate`] with a [`RunControl`] (threads, progress).
pub fn simulate_with(
    system: &ModalSystem,
    solver: &Solver,
    extra_probes: &[Vec<f64>],
    control: RunControl,
) -> Result<History, SimulationError> {
    let capacity = (step_count(
        solver.time_step_s,
        solver.duration_s.max(solver.time_step_s),
    ) / solver.output_every.max(1)
        + 1)
    .min(1 << 24) as usize;
    let mut samples = Vec::with_capacity(capacity);
    let mut series = vec![Vec::with_capacity(capacity); extra_probes.len()];
    let summary = run(system, solver, extra_probes, control, |s, extra, _| {
        samples.push(*s);
        for (v, x) in series.iter_mut().zip(extra) {
            v.push(*x);
        }
        Ok(())
    })?;
    Ok(History {
        samples,
        peak_strain_energy: summary.peak_strain_energy,
        first_cavitation_s: summary.first_cavitation_s,
        extra: series,
    })
}

/// A solver with defaults for library use.
pub fn solver(scheme: Scheme, time_step_s: f64, duration_s: f64) -> Solver {
    Solver {
        scheme,
        time_step_s,
        duration_s,
        cavitation: false,
        output_every: 1,
        exact_output_interval: true,
        tolerance: accuracy::DEFAULT_TOLERANCE,
        time_step_auto: false,
    }
}
