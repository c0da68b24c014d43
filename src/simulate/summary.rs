//! What a run reports besides its samples: the peak, the energy, the total pressure over
//! the run, and the warnings read off them.

use super::Solver;

/// What a run reports besides its samples.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RunSummary {
    /// Largest |w| \[m\] and its time \[s\] on the Δt grid, whatever the output interval: every
    /// step's probe deflection is looked at (the exact scheme stepping from output to output
    /// re-steps at Δt the intervals that may hold it, `output_interval.rs`).
    pub peak_abs_deflection_m: f64,
    pub peak_time_s: f64,
    /// Largest Σ e_k W_k² (plus the membrane energy in large deflection) over the output samples
    /// \[J for a plate, J/m² for the rigid plate\].
    pub peak_strain_energy: f64,
    /// Time of the first step at which cavitation clamped the pressure, if any.
    pub first_cavitation_s: Option<f64>,
    pub steps: u64,
    pub samples: u64,
    /// Largest slope |∇w| over the plate grid at every step \[rad\], for a run in large
    /// deflection (its validity bound, [`crate::model::membrane::MODERATE_ROTATION_LIMIT_RAD`];
    /// [`crate::schemes::exact_membrane::ExactMembrane::largest_slope_rad`]); `None` for the
    /// linear model.
    pub peak_slope_rad: Option<f64>,
    /// The total pressure at the probe over the output samples ([`PressureRecord`]).
    pub pressure: PressureRecord,
}

/// The total pressure at the probe over a run: where it goes below zero, which water cannot
/// sustain (the paper's "nonphysical suction", Sec. 5.2.2; the plate model carries no
/// cavitation). Read at every step where the run steps one mode vector at a time (RK4, the
/// cavitation clamp, damping, large deflection: [`PressureRecord::every_step`]), else at the
/// samples the run records (its output rows), whose times it is then known to.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PressureRecord {
    /// Lowest p_total \[Pa\] and its time \[s\].
    pub min_pa: f64,
    pub min_time_s: f64,
    /// The first sample below zero (time \[s\]) and the sample before it, at or above zero.
    pub first_negative: Option<(f64, f64)>,
    /// Samples below zero, and all samples.
    pub negative_samples: u64,
    pub samples: u64,
    /// Whether every step was a sample (else the output rows were).
    pub every_step: bool,
    last_time_s: f64,
}

impl Default for PressureRecord {
    fn default() -> Self {
        PressureRecord {
            min_pa: f64::INFINITY,
            min_time_s: 0.0,
            first_negative: None,
            negative_samples: 0,
            samples: 0,
            every_step: false,
            last_time_s: 0.0,
        }
    }
}

impl PressureRecord {
    /// Take the sample at `t_s` with total pressure `p_total_pa`.
    pub fn observe(&mut self, t_s: f64, p_total_pa: f64) {
        if p_total_pa < self.min_pa {
            self.min_pa = p_total_pa;
            self.min_time_s = t_s;
        }
        if p_total_pa < 0.0 {
            self.negative_samples += 1;
            if self.first_negative.is_none() {
                self.first_negative = Some((t_s, self.last_time_s));
            }
        }
        self.samples += 1;
        self.last_time_s = t_s;
    }

    /// The share of the samples below zero.
    pub fn negative_share(&self) -> f64 {
        if self.samples == 0 {
            0.0
        } else {
            self.negative_samples as f64 / self.samples as f64
        }
    }

    /// The warning of a total pressure below zero, if it went there: the first time (and the
    /// sample before, at or above zero), the lowest p_total/P0 and the share of the samples
    /// below zero; `rows` names the samples ("the 1001 output rows", "the 10001 steps").
    pub fn negative_warning(
        &self,
        peak_pressure_pa: f64,
        probe: &str,
        rows: &str,
    ) -> Option<String> {
        let (first, before) = self.first_negative?;
        Some(format!(
            "the total pressure {probe} goes below zero, which water cannot sustain (the paper's \"nonphysical suction\", Sec. 5.2.2; this model carries no cavitation): first at t = {} s (at or above zero at the sample before, t = {} s), lowest p_total/P0 = {} at t = {} s, below zero at {} of {rows}; the response after t = {} s may be off",
            crate::numfmt::sig(first, 4),
            crate::numfmt::sig(before, 4),
            crate::numfmt::sig(self.min_pa / peak_pressure_pa, 3),
            crate::numfmt::sig(self.min_time_s, 4),
            crate::numfmt::percent(self.negative_share()),
            crate::numfmt::sig(first, 4),
        ))
    }
}

impl RunSummary {
    /// Whether the peak |w| lies on the run's last step: the maximum may then come after the
    /// run's end.
    pub fn peak_at_end(&self, solver: &Solver) -> bool {
        let dt = solver.time_step_s;
        self.peak_abs_deflection_m > 0.0 && self.peak_time_s >= (self.steps as f64 - 0.5) * dt
    }
}

/// The warning of a peak at the run's end ([`RunSummary::peak_at_end`]), where `t_s` is its time.
pub fn peak_at_end_warning(t_s: f64) -> String {
    format!(
        "the peak |w| is at the end of the run (t = {} s): the maximum may come later, so this is a lower bound; lengthen solver.duration",
        crate::numfmt::sig(t_s, 4)
    )
}

/// The warning of a plate loaded by an exponential wave whose τ/T0 is below the paper's bound
/// (T0 = 1/(4 f0), Sec. 3.3; τ/T0 ≥ [`crate::model::plate::MIN_DECAY_OVER_T0`], Sec. 5.2.2 and
/// Fig. 10), if it is.
pub fn decay_warning(plate: &crate::model::plate::Plate, decay_time_s: f64) -> Option<String> {
    let ratio = decay_time_s / plate.reference_period_t0_s();
    (ratio < crate::model::plate::MIN_DECAY_OVER_T0).then(|| {
        format!(
            "τ/T0 = {} is below {} (τ = {} s, T0 = 1/(4 f0) = {} s): there the paper finds cavitation, which the plate model does not carry, starting to matter (Sec. 5.2.2, Fig. 10), so the result may be off; solver.approach = \"by_region\" answers with the two-step approach of Appendix C below τ/T0 = 0.57 and with both models between",
            crate::numfmt::sig(ratio, 3),
            crate::model::plate::MIN_DECAY_OVER_T0,
            crate::numfmt::sig(decay_time_s, 4),
            crate::numfmt::sig(plate.reference_period_t0_s(), 4)
        )
    })
}
