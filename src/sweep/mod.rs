//! `sweep`: the threat space of a plate, a charge–standoff grid of TNT loads (Eq. (2)) each run
//! through the plate's modal DAA1 system, in parallel. Every point is exactly what `simulate`
//! of that charge and standoff gives (the same [`crate::simulate::run`]); the map marks where
//! the result is outside the model's validity as the paper states it:
//!
//! - w_max/h > 0.5: the linear small-deflection theory no longer holds (Sec. 5.1, conclusions);
//! - τ/T0 < 2.1 with the paper's T0 = 1/(4 f0), f0 the in-air fundamental frequency (Sec. 3.3):
//!   the region where the paper finds cavitation, which the plate model does not carry, starts
//!   to matter (Sec. 5.2.2, Fig. 10: DAA1 "works quite well for the region bounded by
//!   τ/T0 ≥ 2.1");
//! - the far field: a standoff too close for the plane wave of Sec. 2 over the plate, or closer
//!   than the similitude bound of Eq. (2) ([`crate::model::load::far_field`]; both this project's
//!   bounds, stated there).
//!
//! `sweep.csv` says which bounds a point fails (`invalid_reason`), and gives the lowest total
//! pressure at the plate centre (`min_p_total_pa`: below zero the nonphysical suction of
//! Sec. 5.2.2). With the material's strengths
//! (`yield_stress`, or the lamina strengths) every point also carries its stress verdict over
//! the whole plate ([`crate::model::stress::field`]): the largest von Mises stress
//! (`max_stress_pa`) or failure index (`max_failure_index`) and whether the panel yields or
//! fails (`fails`), sampled [`INTERVALS_PER_PERIOD`] times per in-air fundamental period, as
//! the pressure is.

use crate::model::fluid::Fluid;
use crate::model::fluid::added_mass::AddedMassModel;
use crate::model::load::similitude::SimilitudeConstants;
use crate::model::plate::Plate;
use crate::model::stress::field::{StressField, Verdict};
use crate::model::two_step::{Approach, Region};
use crate::simulate::{MAX_MODE_STEPS, SimulationError, Solver};
use std::sync::atomic::{AtomicUsize, Ordering};

/// How the points of an axis are spaced.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Spacing {
    Log,
    Linear,
}

/// One axis of the grid: `points` values from `from` to `to` (both included).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SweepAxis {
    pub from: f64,
    pub to: f64,
    pub points: usize,
    pub spacing: Spacing,
}

impl SweepAxis {
    pub fn values(&self) -> Vec<f64> {
        if self.points == 1 {
            return vec![self.from];
        }
        let last = (self.points - 1) as f64;
        (0..self.points)
            .map(|i| {
                let f = i as f64 / last;
                match self.spacing {
                    Spacing::Linear => self.from + f * (self.to - self.from),
                    Spacing::Log => (self.from.ln() + f * (self.to / self.from).ln()).exp(),
                }
            })
            .collect()
    }
}

/// The `[sweep]` section: charge mass \[kg\] × standoff \[m\].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SweepGrid {
    pub charge_mass_kg: SweepAxis,
    pub standoff_m: SweepAxis,
}

/// What `sweep` runs at every grid point: the scenario's fluid, plate and solver.
#[derive(Debug, Clone)]
pub struct SweepInputs<'a> {
    pub fluid: Fluid,
    pub plate: &'a Plate,
    pub modes_per_direction: u32,
    pub added_mass: AddedMassModel,
    pub solver: Solver,
    pub constants: SimilitudeConstants,
    /// The plate set in an infinite rigid baffle ([`crate::model::daa1::ModalSystem::baffled`]).
    pub baffle: bool,
    /// The von Kármán membrane with these in-plane edges ([`crate::model::daa1::ModalSystem::with_membrane`]);
    /// `None`: the paper's linear model.
    pub large_deflection: Option<crate::model::membrane::InplaneEdges>,
    /// How the stresses are judged, when the material's strengths are given (a verdict at every
    /// point); `None`: no stresses.
    pub stresses: Option<Verdict>,
    /// `solver.approach`: which model answers each point ([`Approach::region`]).
    pub approach: Approach,
}

/// One grid point's result.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SweepPoint {
    pub charge_mass_kg: f64,
    pub standoff_m: f64,
    pub peak_pressure_pa: f64,
    pub decay_time_s: f64,
    /// √C/R \[kg^½/m\].
    pub shock_factor: f64,
    /// ψ = ρw·cw·τ/ms.
    pub psi: f64,
    pub w_max_m: f64,
    pub t_max_s: f64,
    pub w_max_over_h: f64,
    /// τ/T0 with the paper's T0 = 1/(4 f0) ([`Plate::reference_period_t0_s`]).
    pub tau_over_t0: f64,
    /// The lowest total pressure at the plate centre \[Pa\] over the point's run (at every
    /// step, or where the run outputs [`INTERVALS_PER_PERIOD`] per in-air fundamental period,
    /// [`crate::simulate::PressureRecord`]): below zero, the water's tension the model cannot
    /// carry (Sec. 5.2.2).
    pub min_p_total_pa: f64,
    /// The largest slope |∇w| over the plate grid at every step \[rad\] of a large-deflection
    /// point; `None` for the linear model.
    pub largest_slope_rad: Option<f64>,
    /// Which validity bound the point fails, if any: for a large-deflection point the
    /// deflection bound is the moderate-rotation one, |∇w| ≤
    /// [`crate::model::membrane::MODERATE_ROTATION_LIMIT_RAD`], instead of w_max/h ≤ 0.5.
    pub invalid_reason: Option<InvalidReason>,
    /// The stress verdict over the whole plate, with the material's strengths.
    pub stress: Option<PointStress>,
    /// The model that answered the point when `solver.approach` is not "daa1" (`None`: DAA1,
    /// the paper's model, by default).
    pub answered_by: Option<Region>,
    /// In the band between the paper's two regions: |w_DAA1 − w_two-step| / the larger, the
    /// stated model uncertainty of the point's answer.
    pub model_spread: Option<f64>,
    /// The step `solver.time_step = "auto"` chose for this point \[s\] (`None` with a step in
    /// seconds).
    pub time_step_s: Option<f64>,
}

/// The stress verdict of one grid point ([`crate::model::stress::field::StressPeaks`] over the
/// point's run).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PointStress {
    /// The largest von Mises stress \[Pa\] (isotropic) or failure index (laminate) over the
    /// plate's grid, every ply face and the sampled instants.
    pub max_judged: f64,
    /// max_judged as a fraction of failure: von Mises / yield_stress, or the index itself.
    pub failure_ratio: f64,
    /// The panel yields or a ply fails (failure_ratio ≥ 1).
    pub fails: bool,
}

impl SweepPoint {
    /// Inside the model's validity (both bounds met).
    pub fn valid(&self) -> bool {
        self.invalid_reason.is_none()
    }
}

/// A sweep refused before it starts, or a grid point whose run was refused or failed.
#[derive(Debug, thiserror::Error)]
pub enum SweepError {
    #[error(
        "sweep point charge_mass = {} kg, standoff = {} m",
        crate::numfmt::sig(*charge_mass_kg, 4),
        crate::numfmt::sig(*standoff_m, 4)
    )]
    Point {
        charge_mass_kg: f64,
        standoff_m: f64,
        #[source]
        source: SimulationError,
    },
    #[error("the stress verdict of the sweep")]
    Stresses(#[from] crate::model::stress::field::StressFieldError),
    #[error(
        "this sweep needs {total:.3e} mode-steps ({points} points × {per_point:.3e} each{}), more than the limit of {MAX_MODE_STEPS:e} (about two minutes): lower sweep.charge_mass.points or sweep.standoff.points, or lighten each point (raise solver.time_step or solver.output_every with scheme = \"exact\", shorten solver.duration, lower structure.modes)",
        if *band_points > 0 { format!(", the {band_points} in the band between the paper's two regions twice: they run both models") } else { String::new() }
    )]
    TooMuchWork {
        points: usize,
        /// Of them, the points in the band (`approach = "by_region"`), which run both models.
        band_points: usize,
        per_point: f64,
        total: f64,
    },
}

/// Run one grid point.
pub fn point(
    inputs: &SweepInputs,
    charge_mass_kg: f64,
    standoff_m: f64,
) -> Result<SweepPoint, SweepError> {
    let field = stress_field(inputs)?;
    point::point_with(inputs, None, field.as_ref(), charge_mass_kg, standoff_m).map_err(|source| {
        SweepError::Point {
            charge_mass_kg,
            standoff_m,
            source,
        }
    })
}

/// The stress field of the sweep's plate, when its stresses are judged (built once: it depends
/// on the plate alone; in large deflection with the membrane of the same plate and modes).
fn stress_field(inputs: &SweepInputs) -> Result<Option<StressField>, SweepError> {
    let Some(verdict) = inputs.stresses else {
        return Ok(None);
    };
    StressField::check(inputs.plate)?;
    let membrane = match inputs.large_deflection {
        Some(edges) => Some(std::sync::Arc::new(
            crate::model::membrane::VonKarman::new(
                &inputs.plate.basis(),
                &inputs.plate.laminate.membrane_stiffness(),
                &inputs.plate.modes(inputs.modes_per_direction),
                edges,
            )
            .map_err(crate::model::stress::field::StressFieldError::from)?,
        )),
        None => None,
    };
    Ok(Some(StressField::new(
        inputs.plate,
        inputs.modes_per_direction,
        verdict,
        membrane,
    )?))
}

impl SweepInputs<'_> {
    /// What every point's system is built from but its load (the builder `simulate` uses).
    pub fn system_spec(&self) -> crate::model::daa1::SystemSpec<'_> {
        crate::model::daa1::SystemSpec {
            fluid: self.fluid,
            structure: crate::model::daa1::StructureRef::Plate {
                plate: self.plate,
                modes_per_direction: self.modes_per_direction,
                added_mass: self.added_mass,
            },
            baffle: self.baffle,
            large_deflection: self.large_deflection,
        }
    }
}

/// Output intervals per in-air fundamental period with which an exact-scheme sweep steps
/// ([`with_fastest_stepping`]): the scheme re-steps at Δt every interval in which the centre
/// deflection may turn, so the peak is that of the Δt grid while w turns at most once per
/// interval (the higher modes' ripple can hide a turn in a longer one). Measured on the CFRP
/// example (`tests/model/sweep.rs`, against `simulate` at every step): 32 per period missed a
/// far-standoff peak by 4e-4, 64 and 128 find every peak to 1e-12. The in-air fundamental is
/// faster than the wet one, so this is 64 or more per wet period.
pub const INTERVALS_PER_PERIOD: f64 = 64.0;

/// `inputs` with the fastest stepping that gives the same peaks: `sweep` writes no time series,
/// so its stepping need not follow `output_every`. The exact scheme without cavitation steps
/// from output to output and refines the peak on the Δt grid (`simulate`'s output interval), at
/// [`INTERVALS_PER_PERIOD`] intervals per in-air fundamental period whatever the scenario's
/// `output_every`; the other runs step at Δt and take their peak over every step whatever the
/// output interval, and output once, at the end, unless their stresses or (NSFD, on the blocked
/// loops) their total pressure ([`SweepPoint::min_p_total_pa`]) are sampled at the outputs:
/// then at those intervals.
pub fn with_fastest_stepping<'a>(inputs: &SweepInputs<'a>) -> SweepInputs<'a> {
    let solver = &inputs.solver;
    let steps = crate::simulate::step_count(solver.time_step_s, solver.duration_s).max(1);
    let every = steps_per_interval(inputs, steps);
    // What the plan does with a run of this scenario (src/schemes/plan.rs decides; nothing of
    // it is repeated here).
    let layout = crate::schemes::plan::Layout {
        fluid_coupled: inputs.added_mass.is_coupled(),
        rotary: inputs.plate.rotary_inertia,
        membrane: inputs.large_deflection.is_some(),
        damped: inputs.plate.structural_damping_ratio > 0.0,
    };
    let request = |output_every| crate::schemes::plan::PlanRequest {
        scheme: solver.scheme,
        time_step_s: solver.time_step_s,
        output_every,
        cavitation: solver.cavitation,
        extra_probes: false,
        exact_output_interval: true,
    };
    // A run that steps at Δt whatever the output interval takes its peak (and in large
    // deflection its slope) over the steps: one output, at the end, unless its stresses, or its
    // total pressure where the plan's loops see it at the outputs only, are sampled there.
    if layout.membrane || !request(every).at_output_interval() {
        let seen_every_step = crate::schemes::plan::every_step_per_mode(layout, &request(steps));
        return SweepInputs {
            solver: Solver {
                output_every: if inputs.stresses.is_some() || !seen_every_step {
                    every
                } else {
                    steps
                },
                ..*solver
            },
            ..inputs.clone()
        };
    }
    SweepInputs {
        solver: Solver {
            output_every: every,
            exact_output_interval: true,
            ..*solver
        },
        ..inputs.clone()
    }
}

/// Steps of Δt in 1/[`INTERVALS_PER_PERIOD`] of the in-air fundamental period (at least one,
/// at most the run's `steps`).
fn steps_per_interval(inputs: &SweepInputs, steps: u64) -> u64 {
    let solver = &inputs.solver;
    // In air, ω² = K_mn/ms (Eq. (18)); the slowest of the scenario's modes.
    let slowest = inputs
        .plate
        .modes(inputs.modes_per_direction)
        .iter()
        .map(|&m| {
            (inputs.plate.modal_stiffness_n_per_m3(m) / inputs.plate.areal_mass_kg_per_m2()).sqrt()
        })
        .fold(f64::INFINITY, f64::min);
    let period_s = 2.0 * std::f64::consts::PI / slowest;
    let every = (period_s / INTERVALS_PER_PERIOD / solver.time_step_s).floor();
    if every.is_finite() { every as u64 } else { 1 }.clamp(1, steps)
}

/// Run every point of `grid` on `threads` threads (each point is independent), calling
/// `progress` with the number of points done. Points come back charge-major: for each charge
/// mass, every standoff in order.
pub fn run(
    inputs: &SweepInputs,
    grid: &SweepGrid,
    threads: usize,
    progress: &(dyn Fn(usize) + Sync),
) -> Result<Vec<SweepPoint>, SweepError> {
    let (charges, standoffs) = (grid.charge_mass_kg.values(), grid.standoff_m.values());
    let grid_points: Vec<(f64, f64)> = charges
        .iter()
        .flat_map(|&c| standoffs.iter().map(move |&r| (c, r)))
        .collect();
    // The exact added mass depends on the plate alone: computed once, not at every point.
    let exact_added_mass = || {
        crate::model::fluid::rayleigh::modal_added_mass(
            &inputs.fluid,
            &inputs.plate.basis(),
            &inputs.plate.modes(inputs.modes_per_direction),
        )
    };
    let needs_exact = matches!(
        inputs.added_mass,
        AddedMassModel::Rayleigh | AddedMassModel::RayleighCoupled
    );
    // With solver.time_step = "auto" each point chooses its step and then its stepping
    // (point::run_point); the estimate takes the first step the choice can accept (a quarter of
    // its first candidate) for its three trial runs (1.75 times that run) and, with stresses,
    // the point's run.
    let first_point = grid_points.first().copied();
    let (stepping, per_point) = if let (true, Some((c, r))) =
        (inputs.solver.time_step_auto, first_point)
    {
        let system = inputs
            .system_spec()
            .build(inputs.constants.wave(c, r), None)
            .map_err(|source| SweepError::Point {
                charge_mass_kg: c,
                standoff_m: r,
                source: source.into(),
            })?;
        let (halvings, _) = crate::simulate::auto_step::first_candidate(&system, &inputs.solver);
        let first_accepted = SweepInputs {
            solver: crate::simulate::auto_step::candidate(&inputs.solver, halvings + 2),
            ..inputs.clone()
        };
        // Without stresses the accepted trial is the point's run (point::run_point).
        let run = if inputs.stresses.is_some() {
            point_work_mode_steps(&with_fastest_stepping(&first_accepted))
        } else {
            0.0
        };
        let trials = point_work_mode_steps(&first_accepted) * 1.75;
        (inputs.clone(), trials + run)
    } else {
        let stepping = with_fastest_stepping(inputs);
        let per_point = point_work_mode_steps(&stepping);
        (stepping, per_point)
    };
    // A point in the band runs both models (its load's τ/T0 is known before its run).
    let t0_s = inputs.plate.reference_period_t0_s();
    let band_points = grid_points
        .iter()
        .filter(|&&(c, r)| {
            let tau_over_t0 = inputs.constants.wave(c, r).decay_time_s() / t0_s;
            inputs.approach.region(tau_over_t0) == Region::Band
        })
        .count();
    let total = per_point * (grid_points.len() + band_points) as f64;
    if total > MAX_MODE_STEPS {
        return Err(SweepError::TooMuchWork {
            points: grid_points.len(),
            band_points,
            per_point,
            total,
        });
    }
    let exact = needs_exact.then(exact_added_mass);
    let field = stress_field(inputs)?;
    let inputs = &stepping;
    let done = AtomicUsize::new(0);
    // After a point fails no further point is started.
    crate::parallel::try_map(grid_points.len(), threads, &|i| {
        let (c, r) = grid_points[i];
        // After an interrupt the remaining points are not started (each would run up to its
        // first poll).
        let result = if crate::files::interrupt::requested() {
            Err(SimulationError::Interrupted { t_s: 0.0 })
        } else {
            point::point_with(inputs, exact.as_ref(), field.as_ref(), c, r)
        }
        .map_err(|source| SweepError::Point {
            charge_mass_kg: c,
            standoff_m: r,
            source,
        });
        progress(done.fetch_add(1, Ordering::Relaxed) + 1);
        result
    })
}

/// The work of one point in mode-steps, as its run will take it: every step × mode, or with the
/// exact scheme stepping from output to output, the coarse steps and one re-stepped interval
/// (× the coupled system's dense factor). The grid's points differ only in the load, so this is
/// the same at every point.
fn point_work_mode_steps(inputs: &SweepInputs) -> f64 {
    let solver = &inputs.solver;
    let steps = crate::simulate::step_count(solver.time_step_s, solver.duration_s) as f64;
    let steps_taken = if crate::simulate::at_output_interval(solver) {
        let every = solver.output_every as f64;
        (steps / every).ceil() + every
    } else {
        steps
    };
    steps_taken
        * (crate::simulate::work_per_step_of(
            inputs.modes_per_direction.pow(2) as usize,
            inputs.added_mass.is_coupled(),
            inputs.plate.rotary_inertia,
        ) + inputs.large_deflection.map_or(0.0, |_| {
            crate::model::membrane::work_mode_steps_of_odd_modes(inputs.modes_per_direction)
        }))
        + inputs.stresses.map_or(0.0, |_| {
            // One whole-plate evaluation per output (and the membrane's forces there).
            (steps / solver.output_every.max(1) as f64).ceil()
                * (crate::model::stress::field::work_mode_steps(
                    inputs.modes_per_direction,
                    inputs.plate.laminate.angles_deg.len(),
                ) + inputs.large_deflection.map_or(0.0, |_| {
                    crate::model::membrane::work_mode_steps_of_odd_modes(inputs.modes_per_direction)
                }))
        })
}

mod csv;
mod point;
mod validity;

pub use csv::{
    CSV_APPROACH_COLUMNS, CSV_AUTO_STEP_COLUMN, CSV_FAILURE_COLUMNS, CSV_HEADER,
    CSV_HEADER_LARGE_DEFLECTION, CSV_STRESS_COLUMNS, to_csv,
};
pub use validity::InvalidReason;

#[cfg(test)]
mod tests;
