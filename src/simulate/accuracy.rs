//! The accuracy of a run of an explicit scheme (the paper's NSFD, RK4), known before the run.
//!
//! Stability is not accuracy: on a 0.5 m × 0.5 m × 5 mm steel plate under 10 kg of TNT at
//! 10 m, NSFD at its largest stable step (1.73e-5 s) peaks at 38.0 mm where the exact
//! propagator of the same steps gives 72.3 mm (−47 %). The paper's own rule, Δt ≤ π/(200ω)
//! (Sec. 2.1), says nothing of the higher modes and of the fluid's coupling: NSFD holds the
//! total pressure of Eq. (15) constant over a step, so the radiation damping ρc·V of each mode
//! lags by a step, and its error is first order in Δt with a constant set by Df = ρc/Mf of the
//! fastest modes.
//!
//! So before a run of NSFD or RK4 the same system is stepped twice over the run's own steps,
//! without output: by the scheme, and by the exact propagator e^{MΔt} of the same modal
//! equations (Eqs. (5), (18)–(23); [`crate::schemes::exact`]), both on the blocked loops at
//! every step where they apply. The estimate is the relative difference of their peaks |w|
//! on the Δt grid,
//!
//! ```text
//! ε(Δt) = | max_n |w_scheme(nΔt)| − max_n |w_exact(nΔt)| | / max_n |w_exact(nΔt)|
//! ```
//!
//! which is the scheme's own error in the peak (both runs share the sampling of the Δt grid,
//! so ε contains no sampling error). A run with ε > `solver.tolerance` is refused with the
//! largest step found within it: steps rounded down to three significant digits, the first
//! from the scheme's order (NSFD 1, RK4 4: ε ∝ Δt^p), then a bisection between the last step
//! refused and the first accepted to 5 %; every step advised is one whose ε was computed, so
//! the advice is accepted when followed. The estimate costs two runs of the scheme's cost
//! (0.6–1.4 ns per mode and step, `report/TIMING.md`); the search stops when its work would
//! pass [`SEARCH_WORK_LIMIT`], and then says the step it advises was not checked.

use super::{RunControl, SimulationError, Solver, run, step_count, work_per_step};
use crate::model::daa1::ModalSystem;
use crate::numfmt::round_down_sig3;
use crate::schemes::Scheme;

/// `solver.tolerance` when the file does not give it: 1 % of the peak, about the printed
/// resolution of the paper's own figures and well inside the ±10–15 % bands it validates
/// against (Secs. 5.1, 5.2).
pub const DEFAULT_TOLERANCE: f64 = 0.01;

/// Most mode-steps the search for an accurate step may spend on its estimates: 1e10, about
/// 10–15 s at the 0.6–1.4 ns per mode-step measured (`report/TIMING.md`), so a refusal comes
/// in seconds. A step whose estimate would pass it is advised from the scheme's order alone,
/// and the refusal says it was not checked.
pub const SEARCH_WORK_LIMIT: f64 = 1e10;

/// The two peaks of a run's accuracy estimate.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Accuracy {
    pub scheme: Scheme,
    pub time_step_s: f64,
    pub steps: u64,
    /// Largest |w| at the probe over the Δt grid \[m\], by the scheme.
    pub scheme_peak_m: f64,
    /// The same by the exact propagator of the same system and steps \[m\].
    pub exact_peak_m: f64,
}

impl Accuracy {
    /// The relative error of the scheme's peak, ε of the module doc (0 for the exact scheme;
    /// infinite where the exact peak is zero and the scheme's is not).
    pub fn relative_error(&self) -> f64 {
        let gap = (self.scheme_peak_m - self.exact_peak_m).abs();
        if gap == 0.0 {
            0.0
        } else if self.exact_peak_m > 0.0 {
            gap / self.exact_peak_m
        } else {
            f64::INFINITY
        }
    }

    /// The summary line of a run: what the estimate compared and what it found.
    pub fn summary_line(&self, tolerance: f64) -> String {
        match self.scheme {
            scheme if !scheme.has_step_error() => format!(
                "accuracy: the exact propagator has no error from the scheme on the Δt grid (solver.tolerance = {} is for nsfd and rk4)",
                crate::numfmt::sig(tolerance, 3)
            ),
            scheme => format!(
                "accuracy: {}'s peak |w| = {} m against {} m by the exact propagator over the same {} steps: {} apart, within solver.tolerance = {}",
                scheme.name(),
                crate::numfmt::sig(self.scheme_peak_m, 6),
                crate::numfmt::sig(self.exact_peak_m, 6),
                self.steps,
                percent(self.relative_error()),
                percent(tolerance)
            ),
        }
    }
}

/// A relative error as a percentage with three significant digits ("0.312 %").
pub fn percent(fraction: f64) -> String {
    format!("{} %", crate::numfmt::sig(fraction * 100.0, 3))
}

/// The step a refusal advises.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StepAdvice {
    pub time_step_s: f64,
    /// Its estimate, when it was computed; `None` when that would have passed
    /// [`SEARCH_WORK_LIMIT`] (the step then comes from the scheme's order alone).
    pub checked: Option<Accuracy>,
}

impl StepAdvice {
    /// "3.41e-7 s (its peak 0.982 % off the exact one, checked)".
    pub fn describe(&self) -> String {
        match &self.checked {
            Some(a) => format!(
                "{} s (its peak {} off the exact one, checked)",
                crate::numfmt::sig(self.time_step_s, 3),
                percent(a.relative_error())
            ),
            None => format!(
                "about {} s (from the scheme's order; not checked: its estimate would pass the search's work limit of {:e} mode-steps)",
                crate::numfmt::sig(self.time_step_s, 3),
                SEARCH_WORK_LIMIT
            ),
        }
    }
}

/// What an unstable step's refusal adds after its largest stable step: whether that step is
/// also within the tolerance, or the largest step that is (empty without the estimate).
pub fn after_stable_step(stable_s: f64, accurate: Option<&(StepAdvice, f64)>) -> String {
    match accurate {
        Some((advice, tolerance)) if advice.time_step_s == stable_s && advice.checked.is_some() => {
            format!(
                ", and its peak |w| is within solver.tolerance = {} of the exact propagator's{}",
                percent(*tolerance),
                advice
                    .checked
                    .map(|a| format!(" ({} off, checked)", percent(a.relative_error())))
                    .unwrap_or_default()
            )
        }
        Some((advice, tolerance)) => format!(
            ", but stability is not accuracy: the largest step whose peak |w| is within solver.tolerance = {} of the exact propagator's is {}",
            percent(*tolerance),
            advice.describe()
        ),
        None => String::new(),
    }
}

/// A run refused for its accuracy: its estimate, the tolerance and the step advised.
#[derive(Debug, Clone, PartialEq)]
pub struct Inaccurate {
    pub accuracy: Accuracy,
    pub tolerance: f64,
    pub advice: StepAdvice,
}

impl std::fmt::Display for Inaccurate {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let a = &self.accuracy;
        write!(
            f,
            "solver.scheme = \"{}\" at solver.time_step = {} s is not accurate enough: its peak |w| is {} m against {} m by the exact propagator over the same {} steps, {} off, above solver.tolerance = {}; use solver.time_step = {}, or scheme = \"exact\" (no error from the scheme at any step), or raise solver.tolerance",
            a.scheme.name(),
            crate::numfmt::sig(a.time_step_s, 4),
            crate::numfmt::sig(a.scheme_peak_m, 4),
            crate::numfmt::sig(a.exact_peak_m, 4),
            a.steps,
            percent(a.relative_error()),
            percent(self.tolerance),
            self.advice.describe()
        )
    }
}

/// The accuracy estimate of `solver` on `system` (module doc): the scheme and the exact
/// propagator over the run's steps, their peaks on the Δt grid. The exact scheme is its own
/// reference (error 0, nothing is run).
pub fn estimate(
    system: &ModalSystem,
    solver: &Solver,
    cancel: Option<&std::sync::atomic::AtomicBool>,
) -> Result<Accuracy, SimulationError> {
    let steps = step_count(solver.time_step_s, solver.duration_s);
    let peak = |scheme: Scheme| -> Result<f64, SimulationError> {
        // One output, at the end: the peak is taken over every step whatever the output
        // interval, and the exact scheme steps at Δt (no output-interval stepping).
        let quiet = Solver {
            scheme,
            output_every: steps,
            exact_output_interval: false,
            ..*solver
        };
        let control = RunControl {
            cancel,
            threads: 1,
            ..RunControl::default()
        };
        Ok(run(system, &quiet, &[], control, |_, _, _| Ok(()))?.peak_abs_deflection_m)
    };
    let exact_peak_m = peak(Scheme::Exact)?;
    let scheme_peak_m = if solver.scheme.has_step_error() {
        peak(solver.scheme)?
    } else {
        exact_peak_m
    };
    Ok(Accuracy {
        scheme: solver.scheme,
        time_step_s: solver.time_step_s,
        steps,
        scheme_peak_m,
        exact_peak_m,
    })
}

/// The accuracy of `solver` on `system` if it is within `solver.tolerance`, else the refusal
/// [`SimulationError::Inaccurate`] with the largest step found within it. The exact scheme
/// passes without a run.
pub fn require(
    system: &ModalSystem,
    solver: &Solver,
    cancel: Option<&std::sync::atomic::AtomicBool>,
) -> Result<Accuracy, SimulationError> {
    if !solver.scheme.has_step_error() {
        return Ok(Accuracy {
            scheme: Scheme::Exact,
            time_step_s: solver.time_step_s,
            steps: step_count(solver.time_step_s, solver.duration_s),
            scheme_peak_m: 0.0,
            exact_peak_m: 0.0,
        });
    }
    let accuracy = estimate(system, solver, cancel)?;
    if accuracy.relative_error() <= solver.tolerance {
        return Ok(accuracy);
    }
    let advice = largest_accurate_step(
        system,
        solver,
        solver.time_step_s,
        accuracy.relative_error(),
        cancel,
    )?;
    Err(SimulationError::Inaccurate(Box::new(Inaccurate {
        accuracy,
        tolerance: solver.tolerance,
        advice,
    })))
}

/// [`super::check_run_with`] and then [`require`]: the checked run and its accuracy. An unstable
/// step's refusal also names the largest step within `solver.tolerance` (the largest stable
/// step if it is, else the search of [`largest_accurate_step`] below it), so that the advice is
/// accepted when followed.
pub fn checked_run<'a>(
    system: &'a ModalSystem,
    solver: &'a Solver,
    observer: Option<super::ObserverWork>,
    cancel: Option<&std::sync::atomic::AtomicBool>,
) -> Result<(super::CheckedRun<'a>, Accuracy), SimulationError> {
    let checked = match super::check_run_with(system, solver, observer) {
        Err(SimulationError::Unstable { unstable, mode, .. }) => {
            let stable_s = unstable.largest_stable_step_s;
            let stable = Solver {
                time_step_s: stable_s,
                ..*solver
            };
            let work = step_count(stable_s, solver.duration_s) as f64 * work_per_step(system);
            let advice = if work > super::MAX_MODE_STEPS {
                StepAdvice {
                    time_step_s: stable_s,
                    checked: None,
                }
            } else {
                let at_stable = estimate(system, &stable, cancel)?;
                if at_stable.relative_error() <= solver.tolerance {
                    StepAdvice {
                        time_step_s: stable_s,
                        checked: Some(at_stable),
                    }
                } else {
                    largest_accurate_step(
                        system,
                        solver,
                        stable_s,
                        at_stable.relative_error(),
                        cancel,
                    )?
                }
            };
            return Err(SimulationError::Unstable {
                unstable,
                mode,
                accurate: Some(Box::new((advice, solver.tolerance))),
            });
        }
        other => other?,
    };
    let accuracy = require(system, solver, cancel)?;
    Ok((checked, accuracy))
}

/// The largest step found below `refused_step_s` (whose error is `refused_error`, infinite for
/// an unstable step) whose estimate is within `solver.tolerance` (module doc).
pub fn largest_accurate_step(
    system: &ModalSystem,
    solver: &Solver,
    refused_step_s: f64,
    refused_error: f64,
    cancel: Option<&std::sync::atomic::AtomicBool>,
) -> Result<StepAdvice, SimulationError> {
    let tolerance = solver.tolerance;
    let p = solver.scheme.peak_error_order();
    let mut spent = 0.0;
    // The estimate at `dt`, or None when its work would pass the search's limit. An unstable
    // step counts as refused.
    let mut at = |dt: f64| -> Result<Option<Result<Accuracy, ()>>, SimulationError> {
        let run_work = step_count(dt, solver.duration_s) as f64 * work_per_step(system);
        let work = 2.0 * run_work;
        if run_work > super::MAX_MODE_STEPS || spent + work > SEARCH_WORK_LIMIT {
            return Ok(None);
        }
        spent += work;
        let trial = Solver {
            time_step_s: dt,
            ..*solver
        };
        match estimate(system, &trial, cancel) {
            Ok(a) => Ok(Some(Ok(a))),
            Err(SimulationError::Unstable { .. }) => Ok(Some(Err(()))),
            Err(e) => Err(e),
        }
    };
    let accepted = |a: &Accuracy| a.relative_error() <= tolerance;
    // Down from the refused step by the scheme's order, aiming at 70 % of the tolerance.
    let (mut refused, mut error) = (refused_step_s, refused_error);
    let mut found: Option<Accuracy> = None;
    for _ in 0..40 {
        let factor = if error.is_finite() {
            (0.7 * tolerance / error).powf(1.0 / p).clamp(1e-3, 0.9)
        } else {
            0.5
        };
        let dt = round_down_sig3(refused * factor);
        match at(dt)? {
            None => {
                return Ok(StepAdvice {
                    time_step_s: dt,
                    checked: None,
                });
            }
            Some(Ok(a)) if accepted(&a) => {
                found = Some(a);
                break;
            }
            Some(Ok(a)) => (refused, error) = (dt, a.relative_error()),
            Some(Err(())) => (refused, error) = (dt, f64::INFINITY),
        }
    }
    let Some(mut best) = found else {
        // Forty reductions of at least 10 % each without an accepted step: the last one tried.
        return Ok(StepAdvice {
            time_step_s: round_down_sig3(refused),
            checked: None,
        });
    };
    // Up again towards the refused step: geometric bisection to 5 %.
    while refused / best.time_step_s > 1.05 {
        let mid = round_down_sig3((refused * best.time_step_s).sqrt());
        if mid <= best.time_step_s || mid >= refused {
            break;
        }
        match at(mid)? {
            None => break,
            Some(Ok(a)) if accepted(&a) => best = a,
            Some(_) => refused = mid,
        }
    }
    Ok(StepAdvice {
        time_step_s: best.time_step_s,
        checked: Some(best),
    })
}
