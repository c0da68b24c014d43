//! One grid point: its load, the model that answers it ([`Approach::region`]), its run and
//! its verdict.

use super::{InvalidReason, PointStress, SweepInputs, SweepPoint};
use crate::model::load::similitude::shock_factor;
use crate::model::plate::SMALL_DEFLECTION_LIMIT;
use crate::model::stress::field::{StressField, StressPeaks};
use crate::model::two_step::{self, Approach, Region};
use crate::simulate::{RunControl, SimulationError};

/// The point of `inputs` at (`charge_mass_kg`, `standoff_m`); `exact` is the plate's exact
/// added mass when computed once for the sweep, `field` its stress field when judged.
pub(super) fn point_with(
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
    let two_step_system = || two_step::two_step_of(&daa1).map(|(_, free)| free);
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
                by_daa1.0.peak_abs_deflection_m,
                by_two_step.0.peak_abs_deflection_m,
            );
            let spread = Some(two_step::model_spread(w_d, w_t));
            if w_t > w_d {
                (by_two_step, other, spread)
            } else {
                (by_daa1, peaks, spread)
            }
        }
    };
    let (summary, time_step_s) = summary;
    let stress = field.and_then(|field| {
        let max_judged = peaks.judged?.value;
        Some(PointStress {
            max_judged,
            failure_ratio: field.failure_ratio(max_judged),
            fails: peaks.fails(),
        })
    });
    let w_max_over_h = summary.peak_abs_deflection_m / inputs.plate.thickness_m();
    let deflection_fails = match summary.peak_slope_rad {
        Some(slope) => slope > crate::model::membrane::MODERATE_ROTATION_LIMIT_RAD,
        None => w_max_over_h > SMALL_DEFLECTION_LIMIT,
    };
    let invalid_reason = InvalidReason::of_answer(deflection_fails, region, tau_over_t0);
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
            .fsi_parameter(decay_time_s, daa1.areal_mass_kg_per_m2),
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
        time_step_s,
    })
}

/// One run of a point's system, its stresses judged into `peaks` where `field` is given; with
/// `time_step = "auto"` the step chosen for it.
fn run_point(
    inputs: &SweepInputs,
    system: &crate::model::daa1::ModalSystem,
    field: Option<&StressField>,
    peaks: &mut StressPeaks,
) -> Result<(crate::simulate::RunSummary, Option<f64>), SimulationError> {
    // solver.time_step = "auto": the point's step chosen on its peak |w| (simulate's
    // choice, crate::simulate::auto_step), then the sweep's fastest stepping of that step.
    let resolved;
    let mut chosen_step_s = None;
    let inputs = if inputs.solver.time_step_auto {
        let cancel = Some(crate::files::interrupt::flag());
        let mut last = None;
        let chosen = crate::simulate::auto_step::choose(system, &inputs.solver, |s| {
            let (trial, summary) =
                crate::simulate::auto_step::peak_deflection_run(system, s, cancel)?;
            last = Some(summary);
            Ok(trial)
        })?;
        // Without stresses the accepted trial (the last run) is the point's run.
        if field.is_none() {
            let summary = last.expect("choose ran the accepted trial");
            return Ok((summary, Some(chosen.time_step_s)));
        }
        chosen_step_s = Some(chosen.time_step_s);
        resolved = super::with_fastest_stepping(&SweepInputs {
            solver: chosen.solver(&inputs.solver),
            ..inputs.clone()
        });
        &resolved
    } else {
        inputs
    };
    // NSFD and RK4 points are refused where the scheme's error in the peak passes
    // solver.tolerance, as in `simulate` (the exact scheme passes without a run).
    let (checked, _) = crate::simulate::accuracy::checked_run(
        system,
        &inputs.solver,
        None,
        Some(crate::files::interrupt::flag()),
    )?;
    checked
        .run(
            &[],
            RunControl {
                cancel: Some(crate::files::interrupt::flag()),
                states: field.is_some(),
                ..RunControl::default()
            },
            |sample, _, w_m| {
                // A state whose bound cannot raise the point's largest judged value is
                // skipped: the point keeps only that value and whether it fails.
                if let Some(field) = field
                    && peaks.may_rise(field, w_m)
                {
                    peaks.observe(field, sample.t_s, &field.stresses(w_m));
                }
                Ok(())
            },
        )
        .map(|summary| (summary, chosen_step_s))
}
