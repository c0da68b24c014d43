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
use crate::model::load::similitude::{SimilitudeConstants, shock_factor};
use crate::model::plate::{MIN_DECAY_OVER_T0, Plate, SMALL_DEFLECTION_LIMIT};
use crate::model::stress::field::{StressField, StressPeaks, Verdict};
use crate::model::two_step::{self, Approach, Region, TWO_STEP_MAX_DECAY_OVER_T0};
use crate::simulate::{MAX_MODE_STEPS, RunControl, SimulationError, Solver};
use std::sync::atomic::{AtomicUsize, Ordering};

/// Why a point is outside the model's validity: each bound it fails.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct InvalidReason {
    /// w_max/h > [`SMALL_DEFLECTION_LIMIT`] (Sec. 5.1), or in large deflection the slope above
    /// the moderate-rotation bound.
    pub deflection: bool,
    /// τ/T0 outside the answering model's region (Sec. 5.2.2, Fig. 10): below
    /// [`MIN_DECAY_OVER_T0`] for DAA1, at or above [`TWO_STEP_MAX_DECAY_OVER_T0`] for the
    /// two-step; never in the band, where both run.
    pub cavitation: bool,
    /// The standoff is too close for a plane wave over the plate
    /// ([`crate::model::load::far_field::FarField::near_field`]; Sec. 2).
    pub near_field: bool,
    /// The standoff is closer than the similitude bound of Eq. (2)
    /// ([`crate::model::load::far_field::FarField::outside_similitude`]).
    pub similitude: bool,
}

impl InvalidReason {
    /// The reason from the two validity bounds of the linear model (None: valid).
    pub fn of(w_max_over_h: f64, tau_over_t0: f64) -> Option<InvalidReason> {
        InvalidReason::of_bounds(
            w_max_over_h > SMALL_DEFLECTION_LIMIT,
            tau_over_t0 < MIN_DECAY_OVER_T0,
        )
    }

    /// The reason from whether the deflection bound (w_max/h for the linear model, the slope
    /// for large deflection) and the cavitation bound fail.
    pub fn of_bounds(deflection_fails: bool, cavitation_fails: bool) -> Option<InvalidReason> {
        InvalidReason {
            deflection: deflection_fails,
            cavitation: cavitation_fails,
            ..InvalidReason::default()
        }
        .some()
    }

    /// The reason with the far-field bounds of `far` added.
    pub fn with_far_field(
        reason: Option<InvalidReason>,
        far: &crate::model::load::far_field::FarField,
    ) -> Option<InvalidReason> {
        InvalidReason {
            near_field: far.near_field(),
            similitude: far.outside_similitude(),
            ..reason.unwrap_or_default()
        }
        .some()
    }

    /// `Some(self)` when a bound fails.
    fn some(self) -> Option<InvalidReason> {
        (self.deflection || self.cavitation || self.near_field || self.similitude).then_some(self)
    }

    /// The `invalid_reason` cell of `sweep.csv`: the bounds failed, joined by "+", in the order
    /// deflection ("large_deflection", or "large_rotation" for `large_rotation`), "cavitation",
    /// "near_field", "similitude_range".
    pub fn label(self, large_rotation: bool) -> String {
        [
            (
                self.deflection,
                if large_rotation {
                    "large_rotation"
                } else {
                    "large_deflection"
                },
            ),
            (self.cavitation, "cavitation"),
            (self.near_field, "near_field"),
            (self.similitude, "similitude_range"),
        ]
        .iter()
        .filter(|(fails, _)| *fails)
        .map(|(_, name)| *name)
        .collect::<Vec<_>>()
        .join("+")
    }

    pub fn large_deflection(self) -> bool {
        self.deflection
    }

    pub fn cavitation(self) -> bool {
        self.cavitation
    }

    /// Either far-field bound (the load is not the model's plane wave of Eq. (2)).
    pub fn far_field(self) -> bool {
        self.near_field || self.similitude
    }
}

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
    /// The plate set in an infinite rigid baffle ([`ModalSystem::baffled`]).
    pub baffle: bool,
    /// The von Kármán membrane with these in-plane edges ([`ModalSystem::with_membrane`]);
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
    point_with(inputs, None, field.as_ref(), charge_mass_kg, standoff_m).map_err(|source| {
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
                &crate::model::plate::basis::odd_modes(inputs.modes_per_direction),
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
    let slowest = crate::model::plate::basis::odd_modes(inputs.modes_per_direction)
        .iter()
        .map(|&m| {
            (inputs.plate.modal_stiffness_n_per_m3(m) / inputs.plate.areal_mass_kg_per_m2()).sqrt()
        })
        .fold(f64::INFINITY, f64::min);
    let period_s = 2.0 * std::f64::consts::PI / slowest;
    let every = (period_s / INTERVALS_PER_PERIOD / solver.time_step_s).floor();
    if every.is_finite() { every as u64 } else { 1 }.clamp(1, steps)
}

fn point_with(
    inputs: &SweepInputs,
    exact: Option<&crate::model::fluid::rayleigh::ModalAddedMass>,
    field: Option<&StressField>,
    charge_mass_kg: f64,
    standoff_m: f64,
) -> Result<SweepPoint, SimulationError> {
    let wave = inputs.constants.wave(charge_mass_kg, standoff_m);
    let daa1 = inputs.system_spec().build(wave, exact)?;
    let decay_time_s = wave.decay_time_s();
    let tau_over_t0 = decay_time_s / inputs.plate.reference_period_t0_s();
    let region = inputs.approach.region(tau_over_t0);
    let two_step_system = || -> Result<_, SimulationError> {
        let stage = two_step::stage_one(&inputs.fluid, &wave, daa1.areal_mass_kg_per_m2)
            .ok_or(two_step::TwoStepError::NeedsExponentialWave)?;
        Ok(two_step::free_response(&daa1, &stage)?)
    };
    let mut peaks = StressPeaks::default();
    let (summary, peaks, model_spread) = match region {
        Region::Daa1 => {
            let summary = run_point(inputs, &daa1, field, &mut peaks)?;
            (summary, peaks, None)
        }
        Region::TwoStep => {
            let summary = run_point(inputs, &two_step_system()?, field, &mut peaks)?;
            (summary, peaks, None)
        }
        Region::Band => {
            // Both run; the larger peak answers (its stresses with it).
            let mut other = StressPeaks::default();
            let by_daa1 = run_point(inputs, &daa1, field, &mut peaks)?;
            let by_two_step = run_point(inputs, &two_step_system()?, field, &mut other)?;
            let (w_d, w_t) = (
                by_daa1.peak_abs_deflection_m,
                by_two_step.peak_abs_deflection_m,
            );
            let spread = Some((w_d - w_t).abs() / w_d.max(w_t));
            if w_t > w_d {
                (by_two_step, other, spread)
            } else {
                (by_daa1, peaks, spread)
            }
        }
    };
    let system = &daa1;
    let stress = field.and_then(|field| {
        let max_judged = peaks.judged?.value;
        Some(PointStress {
            max_judged,
            failure_ratio: field.failure_ratio(max_judged),
            fails: peaks.fails(),
        })
    });
    let w_max_over_h = summary.peak_abs_deflection_m / inputs.plate.thickness_m();
    // The τ/T0 bound of the model that answered (Sec. 5.2.2).
    let outside_region = match region {
        Region::Daa1 => tau_over_t0 < MIN_DECAY_OVER_T0,
        Region::TwoStep => tau_over_t0 >= TWO_STEP_MAX_DECAY_OVER_T0,
        Region::Band => false,
    };
    let invalid_reason = match summary.peak_slope_rad {
        Some(slope) => InvalidReason::of_bounds(
            slope > crate::model::membrane::MODERATE_ROTATION_LIMIT_RAD,
            outside_region,
        ),
        None => InvalidReason::of_bounds(w_max_over_h > SMALL_DEFLECTION_LIMIT, outside_region),
    };
    let far = crate::model::load::far_field::FarField::of(
        &inputs.constants,
        charge_mass_kg,
        standoff_m,
        Some((inputs.plate.length_x_m, inputs.plate.length_y_m)),
        inputs.fluid.sound_speed_m_per_s,
    );
    let invalid_reason = InvalidReason::with_far_field(invalid_reason, &far);
    Ok(SweepPoint {
        charge_mass_kg,
        standoff_m,
        peak_pressure_pa: wave.peak_pressure_pa(),
        decay_time_s,
        shock_factor: shock_factor(charge_mass_kg, standoff_m),
        psi: inputs
            .fluid
            .fsi_parameter(decay_time_s, system.areal_mass_kg_per_m2),
        w_max_m: summary.peak_abs_deflection_m,
        t_max_s: summary.peak_time_s,
        w_max_over_h,
        tau_over_t0,
        min_p_total_pa: summary.pressure.min_pa,
        largest_slope_rad: summary.peak_slope_rad,
        invalid_reason,
        stress,
        answered_by: (inputs.approach != Approach::Daa1).then_some(region),
        model_spread,
    })
}

/// One run of a point's system, its stresses judged into `peaks` where `field` is given.
fn run_point(
    inputs: &SweepInputs,
    system: &crate::model::daa1::ModalSystem,
    field: Option<&StressField>,
    peaks: &mut StressPeaks,
) -> Result<crate::simulate::RunSummary, SimulationError> {
    // NSFD and RK4 points are refused where the scheme's error in the peak passes
    // solver.tolerance, as in `simulate` (the exact scheme passes without a run).
    let (checked, _) = crate::simulate::accuracy::checked_run(
        system,
        &inputs.solver,
        None,
        Some(crate::files::interrupt::flag()),
    )?;
    checked.run(
        &[],
        RunControl {
            cancel: Some(crate::files::interrupt::flag()),
            states: field.is_some(),
            ..RunControl::default()
        },
        |sample, _, w_m| {
            if let Some(field) = field {
                peaks.observe(field, sample.t_s, &field.stresses(w_m));
            }
            Ok(())
        },
    )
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
            &crate::model::plate::basis::odd_modes(inputs.modes_per_direction),
        )
    };
    let needs_exact = matches!(
        inputs.added_mass,
        AddedMassModel::Rayleigh | AddedMassModel::RayleighCoupled
    );
    let stepping = with_fastest_stepping(inputs);
    let per_point = point_work_mode_steps(&stepping);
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
            point_with(inputs, exact.as_ref(), field.as_ref(), c, r)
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

/// Header of `sweep.csv`.
pub const CSV_HEADER: &str = "charge_mass_kg,standoff_m,peak_pressure_pa,decay_time_s,shock_factor,psi,w_max_m,t_max_s,w_max_over_h,tau_over_t0,min_p_total_pa,valid,invalid_reason";

/// Header of the `sweep.csv` of a large-deflection sweep: the largest slope after w_max/h.
pub const CSV_HEADER_LARGE_DEFLECTION: &str = "charge_mass_kg,standoff_m,peak_pressure_pa,decay_time_s,shock_factor,psi,w_max_m,t_max_s,w_max_over_h,largest_slope_rad,tau_over_t0,min_p_total_pa,valid,invalid_reason";

/// The columns a sweep with stresses appends to its header: an isotropic plate's von Mises
/// stress and its fraction of yield_stress, or a laminate's failure index; then `fails`.
pub const CSV_STRESS_COLUMNS: &str = "max_stress_pa,stress_over_yield,fails";
pub const CSV_FAILURE_COLUMNS: &str = "max_failure_index,fails";

/// The columns a sweep with `solver.approach` other than "daa1" appends after `invalid_reason`:
/// the model that answered ("daa1", "two_step" or "band") and, in the band, the spread between
/// the two models' peaks (|Δw|/the larger; empty elsewhere).
pub const CSV_APPROACH_COLUMNS: &str = "approach,model_spread";

impl SweepPoint {
    /// The `invalid_reason` cell ([`InvalidReason::label`]; "large_rotation" in place of
    /// "large_deflection" for a large-deflection point), empty when valid.
    pub fn invalid_label(&self) -> String {
        self.invalid_reason
            .map_or(String::new(), |r| r.label(self.largest_slope_rad.is_some()))
    }
}

/// `sweep.csv`: the header and one row per point (ten significant digits); with `stresses`,
/// the verdict's columns last.
pub fn to_csv(points: &[SweepPoint], stresses: Option<Verdict>) -> String {
    use crate::numfmt::sig10;
    let large = points.iter().any(|p| p.largest_slope_rad.is_some());
    let answered = points.iter().any(|p| p.answered_by.is_some());
    let base = match (large, answered) {
        (false, false) => CSV_HEADER.to_string(),
        (true, false) => CSV_HEADER_LARGE_DEFLECTION.to_string(),
        (false, true) => format!("{CSV_HEADER},{CSV_APPROACH_COLUMNS}"),
        (true, true) => format!("{CSV_HEADER_LARGE_DEFLECTION},{CSV_APPROACH_COLUMNS}"),
    };
    let header = match stresses {
        None => base.to_string(),
        Some(Verdict::VonMises { .. }) => format!("{base},{CSV_STRESS_COLUMNS}"),
        Some(Verdict::Lamina { .. }) => format!("{base},{CSV_FAILURE_COLUMNS}"),
    };
    crate::export::to_string(
        &header,
        points.iter().map(|p| {
            let mut numbers = vec![
                p.charge_mass_kg,
                p.standoff_m,
                p.peak_pressure_pa,
                p.decay_time_s,
                p.shock_factor,
                p.psi,
                p.w_max_m,
                p.t_max_s,
                p.w_max_over_h,
            ];
            if large {
                numbers.push(p.largest_slope_rad.unwrap_or(f64::NAN));
            }
            numbers.push(p.tau_over_t0);
            numbers.push(p.min_p_total_pa);
            let mut cells: Vec<String> = numbers.into_iter().map(sig10).collect();
            cells.push(p.valid().to_string());
            cells.push(p.invalid_label());
            if answered {
                cells.push(p.answered_by.map_or("daa1", Region::name).to_string());
                cells.push(p.model_spread.map_or(String::new(), sig10));
            }
            if let (Some(verdict), Some(st)) = (stresses, p.stress) {
                cells.push(sig10(st.max_judged));
                if matches!(verdict, Verdict::VonMises { .. }) {
                    cells.push(sig10(st.failure_ratio));
                }
                cells.push(st.fails.to_string());
            }
            cells
        }),
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn axes_include_both_ends() {
        let log = SweepAxis {
            from: 0.5,
            to: 500.0,
            points: 4,
            spacing: Spacing::Log,
        };
        let v = log.values();
        assert_eq!(v.len(), 4);
        assert!((v[0] - 0.5).abs() < 1e-15 && (v[3] - 500.0).abs() < 1e-12);
        assert!((v[1] - 5.0).abs() < 1e-12 && (v[2] - 50.0).abs() < 1e-12);
        let lin = SweepAxis {
            spacing: Spacing::Linear,
            from: 5.0,
            to: 150.0,
            points: 3,
        };
        assert_eq!(lin.values(), vec![5.0, 77.5, 150.0]);
        let one = SweepAxis { points: 1, ..lin };
        assert_eq!(one.values(), vec![5.0]);
    }

    #[test]
    fn invalid_reason_names_the_failed_bound() {
        let label = |r: Option<InvalidReason>| r.map(|r| r.label(false));
        assert_eq!(InvalidReason::of(0.5, 2.1), None);
        assert_eq!(
            label(InvalidReason::of(0.51, 2.1)).as_deref(),
            Some("large_deflection")
        );
        assert_eq!(
            label(InvalidReason::of(0.5, 2.09)).as_deref(),
            Some("cavitation")
        );
        assert_eq!(
            label(InvalidReason::of(3.0, 0.1)).as_deref(),
            Some("large_deflection+cavitation")
        );
        assert_eq!(
            InvalidReason::of(3.0, 0.1)
                .map(|r| r.label(true))
                .as_deref(),
            Some("large_rotation+cavitation")
        );
        // The far-field bounds join the others (10 kg at 0.2 m from a 0.5 m plate: both).
        let near = crate::model::load::far_field::FarField::of(
            &SimilitudeConstants::REID_1996,
            10.0,
            0.2,
            Some((0.5, 0.5)),
            1500.0,
        );
        assert_eq!(
            label(InvalidReason::with_far_field(None, &near)).as_deref(),
            Some("near_field+similitude_range")
        );
        assert_eq!(
            label(InvalidReason::with_far_field(
                InvalidReason::of(0.1, 1.0),
                &near
            ))
            .as_deref(),
            Some("cavitation+near_field+similitude_range")
        );
    }
}
