//! The paper's two-step loads through the user path: `solver.approach` as `simulate` answers it
//! ([`crate::simulate::answer::Answer`]), checked against the cases' own evaluations. The
//! two-step's stage II run by the exact integrator must give the closed-form (C1)–(C2) peak,
//! `by_region` must answer with the model of the load's region (Sec. 5.2.2), and in the band
//! between the regions the two models' spread is measured against the ±15 % the paper states
//! for DAA1 against LS-DYNA/USA in its region.

use crate::harness::HarnessError;
use crate::harness::compare::{Check, CheckList, Expected, Kind, Relation, Tolerance};
use crate::model::daa1::ModalSystem;
use crate::model::fluid::Fluid;
use crate::model::fluid::added_mass::AddedMassModel;
use crate::model::load::incident::IncidentWave;
use crate::model::plate::{Mode, Plate};
use crate::model::two_step::{Approach, Region, TwoStepPeaks};
use crate::numfmt::sig;
use crate::schemes::Scheme;
use crate::simulate::answer::Answer;
use crate::simulate::{Solver, simulate, solver};

/// Modes per direction of the cases' two-step and DAA1 runs (36 modes, Sec. 5).
const PER_DIRECTION: u32 = 6;

/// The paper's statement of DAA1's accuracy in its region (Sec. 5.2.2: "the discrepancy is
/// found to be within ±15%"; Sec. 6: "discrepancy < ±15%").
const PAPER_DAA1_DISCREPANCY: f64 = 0.15;

/// One load of a case: its label in check ids, the wave, the case's own closed-form two-step
/// peaks and its own DAA1 peak |w| \[m\] (improved added mass, `daa1_solver`).
pub struct Load<'a> {
    /// Its part of the check ids ("case_1") and its name in the check names ("case 1").
    pub id: String,
    pub label: String,
    pub wave: IncidentWave,
    pub closed_form: &'a TwoStepPeaks,
    pub daa1_peak_m: f64,
}

/// The checks of `load` on `plate` through the user path, into `checks` under `group`:
/// - `two_step`: Answer::of(two_step) (Greenspon's added mass, as Appendix C and the case's
///   closed form), run by the exact integrator at Δt = `time_step_s` over the closed form's
///   window of 1.5 wet fundamental periods, against the closed-form peak deflection and strain
///   energy;
/// - `by_region` (the improved added mass of the case's DAA1): the answering model is the
///   region's, and its peak that model's own: DAA1's is the case's DAA1 run (the same system and
///   solver, equal to the last bit), the two-step's its own run of the same plate; in the band
///   the larger of the two (the exact scheme for both), and the spread between them against the
///   paper's ±15 %.
pub fn checks(
    checks: &mut CheckList,
    group: &str,
    water: &Fluid,
    plate: &Plate,
    load: &Load,
    daa1_solver: &Solver,
    time_step_s: f64,
) -> Result<(), HarnessError> {
    let wet_period_s =
        1.0 / plate.frequency_in_water_hz(water, Mode { m: 1, n: 1 }, AddedMassModel::Greenspon);
    let exact = solver(Scheme::Exact, time_step_s, 1.5 * wet_period_s);
    let greenspon = ModalSystem::plate(
        *water,
        load.wave,
        plate,
        PER_DIRECTION,
        AddedMassModel::Greenspon,
    );
    let two = Answer::of(Approach::TwoStep, Some(plate), greenspon, &exact)?;
    let run = simulate(&two.system, &exact, &[])?;
    let sampling = "both sample the same sum (C2): the closed form on 20 000 points over 1.5 wet periods, the run on its Δt grid; a sampled maximum is low by ½|w''|(δ/2)², 1e-7 of the peak at these steps, so 1e-6 leaves a tenfold margin";
    let source = |what: &str| {
        format!(
            "Appendix C, (C1)–(C2) evaluated in closed form (model::two_step::two_step) against `solver.approach = \"two_step\"` as simulate answers it (simulate::answer), {what}"
        )
    };
    for (what, computed, reference, unit) in [
        (
            "peak deflection",
            run.peak_deflection().0,
            load.closed_form.peak_deflection_m,
            "m",
        ),
        (
            "peak strain energy",
            run.peak_strain_energy,
            load.closed_form.peak_strain_energy_j,
            "J",
        ),
    ] {
        checks.add(
            Kind::Verification,
            format!(
                "{group}/user_path/two_step/{}/{}",
                what.replace(' ', "_"),
                load.id
            ),
            Check {
                name: format!("{}: two-step {what} through simulate", load.label),
                source: source(what),
                computed,
                reference,
                unit: unit.into(),
                tolerance: Tolerance::relative(1e-6, sampling),
                ..Check::default()
            },
        );
    }
    // by_region, with the case's own DAA1 system and solver where DAA1 answers alone; where
    // the two-step runs (its region, the band) the exact scheme, which alone carries it.
    let improved = ModalSystem::plate(
        *water,
        load.wave,
        plate,
        PER_DIRECTION,
        AddedMassModel::PAPER_IMPROVED,
    );
    let run_solver = match Region::of(load.wave.decay_time_s() / plate.reference_period_t0_s()) {
        Region::Daa1 => *daa1_solver,
        _ => solver(Scheme::Exact, time_step_s, daa1_solver.duration_s),
    };
    let a = Answer::of(
        Approach::ByRegion,
        Some(plate),
        improved.clone(),
        &run_solver,
    )?;
    let answer = simulate(&a.system, &run_solver, &[])?.peak_deflection().0;
    let (reference, how) = match (a.region, a.band, a.model_spread()) {
        (Region::Band, Some((w_daa1, w_two)), Some(spread)) => {
            band_spread_check(checks, group, load, a.tau_over_t0, spread);
            (
                w_daa1.max(w_two),
                "the larger of DAA1's and the two-step's peaks, each run on its own (the band)",
            )
        }
        (Region::TwoStep, ..) => {
            let (_, free) = crate::model::two_step::two_step_of(&improved)
                .map_err(crate::simulate::SimulationError::from)?;
            (
                simulate(&free, &run_solver, &[])?.peak_deflection().0,
                "the two-step's own run of the same plate",
            )
        }
        _ => (
            load.daa1_peak_m,
            "DAA1, the case's own run (the same system and solver)",
        ),
    };
    checks.add(
        Kind::Verification,
        format!("{group}/user_path/by_region/{}", load.id),
        Check {
            name: format!("{}: by_region answers with the model of its region", load.label),
            source: format!("Sec. 5.2.2's regions (τ/T0 ≥ 2.1 DAA1, < 0.57 the two-step, the band between) as `solver.approach = \"by_region\"` answers them, against {how}"),
            computed: answer,
            reference,
            unit: "m".into(),
            tolerance: Tolerance::absolute(0.0, "the same runs: equal to the last bit"),
            ..Check::default()
        },
    );
    Ok(())
}

/// In the band, the spread of the two models against the paper's ±15 % for DAA1 in its region.
fn band_spread_check(
    checks: &mut CheckList,
    group: &str,
    load: &Load,
    tau_over_t0: Option<f64>,
    spread: f64,
) {
    checks.add(
        Kind::BeyondThePaper,
        format!("{group}/user_path/band_spread/{}", load.id),
        Check {
            name: format!(
                "{}: DAA1 and two-step spread in the band (τ/T0 = {})",
                load.label,
                tau_over_t0.map_or("?".into(), |r| sig(r, 3))
            ),
            source: "Sec. 5.2.2 and Sec. 6: DAA1's \"discrepancy < ±15%\" against LS-DYNA/USA in its region; in the band between the regions `by_region` answers with the larger peak and states the spread |Δw|/the larger".into(),
            computed: spread,
            reference: PAPER_DAA1_DISCREPANCY,
            unit: "1".into(),
            relation: Relation::AtMost,
            tolerance: Tolerance::absolute(0.0, "one-sided: the spread the answer states stays within the paper's own accuracy of DAA1"),
            expected: Expected::Pass,
            ..Check::default()
        },
    );
}
