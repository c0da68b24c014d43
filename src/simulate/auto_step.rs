//! `solver.time_step = "auto"` (issue 46): the exact scheme's step chosen for the accuracy of
//! the run's peak, with and without the von Kármán membrane.
//!
//! The exact scheme's error in a run's peak |w| has two parts, both of second order in the step
//! h: the peak read off the Δt grid (a smooth maximum sampled at spacing h is low by at most
//! ½|ẅ|(h/2)²; the linear part is exact at any step), and in large deflection the Strang
//! splitting of the membrane's kicks ([`crate::schemes::exact_membrane`], second order); with
//! `cavitation = true` (the rigid plate) the clamp's switching times are first order. So the
//! estimate is step doubling over the whole run with the order observed: with P(h) a run's
//! peak and three levels h, h/2, h/4, the relative changes u = |P(h) − P(h/2)|/P(h/2) and
//! l = |P(h/2) − P(h/4)|/P(h/4) give the order p = log₂(u/l), clamped to [1, 2], and
//!
//! ```text
//! ε(h/4) = max( l/(2^p − 1),  u/((2^p − 1)·2^p) )
//! ```
//!
//! (Richardson on the lower pair, and the upper pair's estimate carried down by the order: a
//! chance agreement of one pair is covered by the other; p is 1 where either change is 0). A
//! single pair is not enough: on the thin CFRP plate in large deflection the peaks at 4 and
//! 2 µs differ by 5.5e-7 of the peak while the 2 µs run is 1.1e-5 off the converged one (the
//! grid's sampling and the splitting cancel). Nested grids can also share the sample next to
//! the peak at every level, so the peak's sampling error is taken from the finest run itself,
//! v²/(2|a|) at its peak sample ([`PeakSample`]), and ε is the larger of the two. With
//! `--stresses` the peak equivalent stress or failure index is compared too. The
//! candidates are h = T_out/2^j, T_out the output interval (`solver.output_interval`), so every
//! output stays on the step grid; the first is the largest the membrane's linear phase accepts
//! (Δt·ω0_max ≤ [`LARGEST_LINEAR_PHASE`], the splitting's stability before the run) or T_out
//! without the membrane; a candidate whose run the membrane's stiffening refuses (its check
//! during the run) is halved as well, and the levels start again below it. Halving stops at the
//! first ε within `solver.tolerance`, and the finest run is the answer: its step is what the
//! summary reports, with the bound that set it. The search costs the runs of the halvings
//! before, about 1.75 times the accepted run's cost at the least, and is refused when a candidate's run would pass the work
//! limit [`super::MAX_MODE_STEPS`] or the step reaches [`SMALLEST_FRACTION`] of T_out.
//!
//! The estimate assumes the pair is in the asymptotic range of second order; the tests measure
//! it against converged runs (0.01 µs and Richardson over three levels) on the paper's plates and
//! the thin steel and CFRP plates in large deflection (`tests/model/auto_step.rs`).

use super::{MAX_MODE_STEPS, SimulationError, Solver, step_count, work_per_step};
use crate::model::daa1::ModalSystem;
use crate::schemes::exact_membrane::{LARGEST_LINEAR_PHASE, largest_linear_phase};

/// The smallest step the search tries, as a fraction of the output interval: 2⁻²⁰ (20
/// halvings), far below any step the stability or the tolerance needs on the plates here.
pub const SMALLEST_FRACTION: f64 = 1.0 / 1_048_576.0;

/// What set the chosen step.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum StepBound {
    /// The first three levels were within the tolerance: the step is a quarter of the largest
    /// candidate, the output interval.
    OutputInterval,
    /// The first three levels were within the tolerance: the step is a quarter of the largest
    /// candidate the membrane's linear phase accepts.
    LinearPhase,
    /// The first three levels below a candidate the membrane's stiffening refused during its
    /// run were within the tolerance.
    Stiffening,
    /// Halvings for the tolerance: the levels above were not within it.
    Accuracy,
}

impl StepBound {
    pub fn describe(self) -> &'static str {
        match self {
            StepBound::OutputInterval => {
                "set by the output interval (a quarter of it, the first level the estimate can accept, is within the tolerance)"
            }
            StepBound::LinearPhase => {
                "set by the membrane's stability (a quarter of the largest step whose fastest mode turns by at most 2 rad, the first level the estimate can accept, is within the tolerance)"
            }
            StepBound::Stiffening => {
                "set by the membrane's stiffening (a quarter of the largest step it did not refuse during the run)"
            }
            StepBound::Accuracy => {
                "set by the tolerance (the estimate one level up was not within it)"
            }
        }
    }
}

/// The step chosen and its estimate.
#[derive(Debug, Clone, PartialEq)]
pub struct AutoStep {
    pub time_step_s: f64,
    /// Steps between outputs (T_out / time_step).
    pub output_every: u64,
    /// ε(h/4) of the module doc for the chosen step.
    pub estimated_error: f64,
    /// The compared peaks at twice the step and at the step (peak |w| first).
    pub coarse_peaks: Vec<f64>,
    pub fine_peaks: Vec<f64>,
    pub bound: StepBound,
    /// Runs made by the search (the accepted one included).
    pub runs: u32,
}

impl AutoStep {
    /// The solver of the chosen step.
    pub fn solver(&self, template: &Solver) -> Solver {
        Solver {
            time_step_s: self.time_step_s,
            output_every: self.output_every,
            time_step_auto: false,
            ..*template
        }
    }

    /// The summary line of a run.
    pub fn summary_line(&self, tolerance: f64) -> String {
        format!(
            "time step (solver.time_step = \"auto\"): {} s, {}; its peak |w| = {} m against {} m at twice the step, an estimated error of {} (step doubling over three levels at their observed order, and the peak's sampling) within solver.tolerance = {}; {} runs",
            crate::numfmt::sig(self.time_step_s, 4),
            self.bound.describe(),
            crate::numfmt::sig(self.fine_peaks[0], 7),
            crate::numfmt::sig(self.coarse_peaks[0], 7),
            super::accuracy::percent(self.estimated_error),
            super::accuracy::percent(tolerance),
            self.runs
        )
    }
}

/// The relative change of the compared peaks between two levels, the largest over the peaks:
/// |P(h) − P(h/2)|/|P(h/2)| (0 where both are 0, infinite where only the coarse one is not).
pub fn relative_change(coarse: &[f64], fine: &[f64]) -> f64 {
    coarse
        .iter()
        .zip(fine)
        .map(|(c, f)| {
            let gap = (c - f).abs();
            if gap == 0.0 {
                0.0
            } else if f.abs() > 0.0 {
                gap / f.abs()
            } else {
                f64::INFINITY
            }
        })
        .fold(0.0, f64::max)
}

/// ε(h/4) of the module doc from the relative changes of three levels, `upper` between h and
/// h/2 and `lower` between h/2 and h/4: the observed order p = log₂(upper/lower) clamped to
/// [1, 2] (1 where either change is 0: no order is seen, so the lower one is assumed), and
/// the larger of the lower pair's Richardson estimate lower/(2^p − 1) and the upper pair's
/// carried down, upper/((2^p − 1)·2^p).
pub fn three_level_estimate(upper: f64, lower: f64) -> f64 {
    let order = if upper > 0.0 && lower > 0.0 {
        (upper / lower).log2().clamp(1.0, 2.0)
    } else {
        1.0
    };
    let factor = 2f64.powf(order) - 1.0;
    (lower / factor).max(upper / factor / 2f64.powf(order))
}

/// What a candidate's run gives the search: the compared peaks (peak |w| first) and the
/// sampling error of the peak |w| ([`PeakSample`]).
#[derive(Debug, Clone, PartialEq)]
pub struct Trial {
    pub peaks: Vec<f64>,
    /// v²/(2|a|) at the sample of the peak |w| \[m\] ([`PeakSample::sampling_error_m`]).
    pub sampling_error_m: f64,
}

/// The sample of the largest |w| of a run seen sample by sample, with its velocity and
/// acceleration: near a maximum w(t) ≈ w + vτ + ½aτ², whose vertex is v²/(2|a|) above the
/// sample. That is the peak's sampling error, which step doubling cannot see when the grids
/// share the sample next to the maximum (on the paper's steel plate under its step load the
/// peak is at 220.5 µs and every grid of 20/2^j µs samples it at 220 µs, 7.8e-6 of the peak
/// low, at every level).
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct PeakSample {
    pub abs_w_m: f64,
    pub v_m_per_s: f64,
    pub a_m_per_s2: f64,
}

impl PeakSample {
    pub fn observe(&mut self, s: &super::Sample) {
        if s.w_m.abs() > self.abs_w_m {
            *self = PeakSample {
                abs_w_m: s.w_m.abs(),
                // As for |w|: the signs of w's.
                v_m_per_s: s.v_m_per_s * s.w_m.signum(),
                a_m_per_s2: s.a_m_per_s2 * s.w_m.signum(),
            };
        }
    }

    /// v²/(2|a|) where |w| turns down (a < 0 for |w|) \[m\]; 0 at a peak that is not a turn
    /// (at the end of the run, or still rising: no sampling error below the sample's).
    pub fn sampling_error_m(&self) -> f64 {
        if self.a_m_per_s2 < 0.0 {
            self.v_m_per_s * self.v_m_per_s / (2.0 * -self.a_m_per_s2)
        } else {
            0.0
        }
    }
}

/// Why the search found no step.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum NoStep {
    #[error(
        "solver.time_step = \"auto\" found no step within solver.tolerance = {}: at {} s the estimate is still {} and the next halving's run would need {:.3e} mode-steps, above the limit of {:e}; raise solver.tolerance, shorten solver.duration or lower structure.modes",
        super::accuracy::percent(*tolerance),
        crate::numfmt::sig(*time_step_s, 3),
        super::accuracy::percent(*estimate),
        work,
        MAX_MODE_STEPS
    )]
    TooMuchWork {
        time_step_s: f64,
        estimate: f64,
        tolerance: f64,
        work: f64,
    },
    #[error(
        "solver.time_step = \"auto\" found no step within solver.tolerance = {} down to {} s ({} of solver.output_interval): the last estimate is {}; give solver.time_step in seconds",
        super::accuracy::percent(*tolerance),
        crate::numfmt::sig(*time_step_s, 3),
        SMALLEST_FRACTION,
        super::accuracy::percent(*estimate)
    )]
    TooSmall {
        time_step_s: f64,
        estimate: f64,
        tolerance: f64,
    },
}

/// The candidate `halvings` times below the output interval of `template`.
pub fn candidate(template: &Solver, halvings: u32) -> Solver {
    Solver {
        time_step_s: template.time_step_s / f64::from(1u32 << halvings),
        output_every: 1u64 << halvings,
        time_step_auto: false,
        ..*template
    }
}

/// The first candidate's halvings of the output interval and what set it: the output interval
/// itself, or the largest halving of it the membrane's linear phase accepts.
pub fn first_candidate(system: &ModalSystem, template: &Solver) -> (u32, StepBound) {
    let mut halvings = 0u32;
    let mut start = StepBound::OutputInterval;
    if system.membrane.is_some() {
        while largest_linear_phase(system, candidate(template, halvings).time_step_s)
            > LARGEST_LINEAR_PHASE
        {
            halvings += 1;
            start = StepBound::LinearPhase;
        }
    }
    (halvings, start)
}

/// The step of `template` (whose `time_step_s` is the output interval, the largest candidate)
/// chosen on `system` for `template.tolerance` (module doc). `trial` runs a candidate solver
/// without output and returns its peaks.
pub fn choose(
    system: &ModalSystem,
    template: &Solver,
    mut trial: impl FnMut(&Solver) -> Result<Trial, SimulationError>,
) -> Result<AutoStep, SimulationError> {
    let interval = template.time_step_s;
    let (mut halvings, start) = first_candidate(system, template);
    let mut runs = 0u32;
    let mut last_estimate = f64::INFINITY;
    // The peaks of the last run, and the estimate of the pair before it (two halvings up).
    let mut coarse: Option<Vec<f64>> = None;
    let mut pair_before: Option<f64> = None;
    let mut after_refusal = false;
    loop {
        let solver = candidate(template, halvings);
        if solver.time_step_s < interval * SMALLEST_FRACTION {
            return Err(NoStep::TooSmall {
                time_step_s: solver.time_step_s,
                estimate: last_estimate,
                tolerance: template.tolerance,
            }
            .into());
        }
        let work = step_count(solver.time_step_s, solver.duration_s) as f64 * work_per_step(system);
        if work > MAX_MODE_STEPS {
            return Err(NoStep::TooMuchWork {
                time_step_s: solver.time_step_s,
                estimate: last_estimate,
                tolerance: template.tolerance,
                work,
            }
            .into());
        }
        runs += 1;
        match trial(&solver) {
            Ok(Trial {
                peaks: fine,
                sampling_error_m,
            }) => {
                if let Some(coarse) = coarse.take() {
                    let this_pair = relative_change(&coarse, &fine);
                    if let Some(before) = pair_before {
                        let sampling = if fine[0] > 0.0 {
                            sampling_error_m / fine[0]
                        } else {
                            0.0
                        };
                        let estimate = three_level_estimate(before, this_pair).max(sampling);
                        if estimate <= template.tolerance {
                            let bound = if after_refusal {
                                StepBound::Stiffening
                            } else if runs == 3 {
                                start
                            } else {
                                StepBound::Accuracy
                            };
                            return Ok(AutoStep {
                                time_step_s: solver.time_step_s,
                                output_every: solver.output_every,
                                estimated_error: estimate,
                                coarse_peaks: coarse,
                                fine_peaks: fine.clone(),
                                bound,
                                runs,
                            });
                        }
                        last_estimate = estimate;
                    }
                    pair_before = Some(this_pair);
                }
                coarse = Some(fine);
            }
            // The membrane's stiffening refused this step during its run: halve it, and start
            // the pairs again below it.
            Err(SimulationError::MembraneStepTooLarge { .. })
            | Err(SimulationError::MembraneDiverged { .. }) => {
                coarse = None;
                pair_before = None;
                after_refusal = true;
            }
            Err(e) => return Err(e),
        }
        halvings += 1;
    }
}

/// The trial of `solver` on `system` without stresses: its peak |w| over every step and the
/// peak's sampling error, from a run with every step an output (no rows written).
pub fn peak_deflection(
    system: &ModalSystem,
    solver: &Solver,
    cancel: Option<&std::sync::atomic::AtomicBool>,
) -> Result<Trial, SimulationError> {
    Ok(peak_deflection_run(system, solver, cancel)?.0)
}

/// [`peak_deflection`] with the run's summary (a sweep point answered by its last trial).
pub fn peak_deflection_run(
    system: &ModalSystem,
    solver: &Solver,
    cancel: Option<&std::sync::atomic::AtomicBool>,
) -> Result<(Trial, super::RunSummary), SimulationError> {
    trial_run(system, solver, cancel, None)
}

/// What a trial hands every step's time \[s\] and modal deflections \[m\] to: the second
/// compared peak so far.
pub type StateObserver<'a> = dyn FnMut(f64, &[f64]) -> f64 + 'a;

/// A candidate's run with every step an output and no rows written: its peak |w| and the
/// peak's sampling error, and the run's summary. With `observe` (the modal deflections of
/// every step, `--stresses`' judge) the states are handed over and its value is the second
/// compared peak.
pub fn trial_run(
    system: &ModalSystem,
    solver: &Solver,
    cancel: Option<&std::sync::atomic::AtomicBool>,
    mut observe: Option<&mut StateObserver>,
) -> Result<(Trial, super::RunSummary), SimulationError> {
    let every_step = Solver {
        output_every: 1,
        ..*solver
    };
    let control = super::RunControl {
        cancel,
        threads: 1,
        states: observe.is_some(),
        ..super::RunControl::default()
    };
    let mut peak = PeakSample::default();
    let mut second = None;
    let summary = super::run(system, &every_step, &[], control, |s, _, w_m| {
        peak.observe(s);
        if let Some(observe) = observe.as_mut() {
            second = Some(observe(s.t_s, w_m));
        }
        Ok(())
    })?;
    let mut peaks = vec![summary.peak_abs_deflection_m];
    peaks.extend(second);
    let trial = Trial {
        peaks,
        sampling_error_m: peak.sampling_error_m(),
    };
    Ok((trial, summary))
}

#[cfg(test)]
mod tests {
    use super::three_level_estimate;

    /// Second-order changes (each a quarter of the one above) give Richardson's l/3; first
    /// order (halves) l/1; a change of 0 assumes the first order; both 0 is 0.
    #[test]
    fn the_estimate_follows_the_observed_order() {
        assert!((three_level_estimate(4e-4, 1e-4) - 1e-4 / 3.0).abs() < 1e-18);
        assert!((three_level_estimate(2e-4, 1e-4) - 1e-4).abs() < 1e-18);
        // Faster than second order is taken as second; slower than first as first.
        assert!((three_level_estimate(1.6e-3, 1e-4) - 1.6e-3 / 12.0).abs() < 1e-18);
        assert!((three_level_estimate(1e-4, 1e-4) - 1e-4).abs() < 1e-18);
        assert_eq!(three_level_estimate(0.0, 1e-4), 1e-4);
        assert_eq!(three_level_estimate(1e-4, 0.0), 0.5e-4);
        assert_eq!(three_level_estimate(0.0, 0.0), 0.0);
    }
}
