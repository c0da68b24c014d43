//! `solver.time_step = "auto"` (issue 46) against converged runs: the step chosen for the
//! default tolerance gives a peak within it, and in fact within 1e-3, of the converged peak, on
//! the paper's plates in the linear model and on the thin steel and CFRP plates in large
//! deflection; its error is at most twice its estimate (beyond the reference's own);
//! a tight tolerance halves for accuracy and still holds.
//!
//! The converged peak: Richardson over the two finest of halving steps (second order), far
//! below the step chosen.
use undex_daa::model::daa1::ModalSystem;
use undex_daa::model::fluid::Fluid;
use undex_daa::model::fluid::added_mass::AddedMassModel;
use undex_daa::model::load::incident::IncidentWave;
use undex_daa::model::membrane::InplaneEdges;
use undex_daa::paper::{self, Paper};
use undex_daa::schemes::Scheme;
use undex_daa::simulate::auto_step::{StepBound, choose, peak_deflection};
use undex_daa::simulate::{Solver, solver};

/// The peak |w| over the Δt grid at `dt`.
fn peak_at(system: &ModalSystem, duration_s: f64, dt: f64) -> f64 {
    peak_deflection(system, &solver(Scheme::Exact, dt, duration_s), None)
        .unwrap()
        .peaks[0]
}

/// Richardson's converged peak from the steps `dt` and `dt/2`.
fn converged(system: &ModalSystem, duration_s: f64, dt: f64) -> f64 {
    let (coarse, fine) = (
        peak_at(system, duration_s, dt),
        peak_at(system, duration_s, dt / 2.0),
    );
    fine + (fine - coarse) / 3.0
}

fn auto(output_interval_s: f64, duration_s: f64, tolerance: f64) -> Solver {
    Solver {
        time_step_s: output_interval_s,
        tolerance,
        time_step_auto: true,
        ..solver(Scheme::Exact, output_interval_s, duration_s)
    }
}

/// The chosen run's peak against the converged one: within the tolerance and 1e-3, and its
/// error at most twice the estimate (beyond the reference's own error, `floor`).
fn check(name: &str, system: &ModalSystem, template: &Solver, fine_dt: f64, floor: f64) -> f64 {
    let chosen = choose(system, template, |s| peak_deflection(system, s, None)).unwrap();
    let reference = converged(system, template.duration_s, fine_dt);
    let error = (chosen.fine_peaks[0] - reference).abs() / reference;
    assert!(
        error <= template.tolerance.min(1e-3),
        "{name}: the chosen {} s gives {} m against the converged {reference} m ({error:e})",
        chosen.time_step_s,
        chosen.fine_peaks[0]
    );
    assert!(
        error <= 2.0 * chosen.estimated_error + floor,
        "{name}: the estimate {:e} is below the error {error:e}",
        chosen.estimated_error
    );
    assert!(chosen.time_step_s > 4.0 * fine_dt, "{name}: {chosen:?}");
    chosen.time_step_s
}

/// The paper's steel plate under its step load (Sec. 3.2, Fig. 5) and the CFRP plate under its
/// exponential load (Sec. 3.3, Fig. 6), linear: the step is set by the peak's sampling alone.
#[test]
fn the_chosen_step_of_the_paper_plates_meets_its_tolerance() {
    let p = Paper::bundled().unwrap();
    let steel = p.steel_plate(paper::THICK_SIDE_M);
    let step = ModalSystem::plate(
        Fluid::SEA_WATER,
        paper::steel_step_wave(),
        &steel,
        6,
        AddedMassModel::PAPER_IMPROVED,
    );
    check("steel step", &step, &auto(2e-5, 2e-3, 0.01), 1e-8, 1e-9);
    let cfrp = p.cfrp_plate(paper::THICK_SIDE_M, Default::default());
    let exponential = ModalSystem::plate(
        Fluid::SEA_WATER,
        paper::cfrp_exponential_wave(),
        &cfrp,
        12,
        AddedMassModel::Greenspon,
    );
    check(
        "CFRP exponential",
        &exponential,
        &auto(5e-6, 5e-3, 0.01),
        1e-8,
        1e-9,
    );
    // A tolerance of 1e-7 halves for accuracy, and holds.
    let tight = auto(2e-5, 2e-3, 1e-7);
    let chosen = choose(&step, &tight, |s| peak_deflection(&step, s, None)).unwrap();
    assert_eq!(chosen.bound, StepBound::Accuracy, "{chosen:?}");
    check("steel step at 1e-7", &step, &tight, 1e-8, 1e-9);
}

/// The thin steel plate under the step load of `examples/scenarios/thin_steel_large_deflection.toml`
/// (w/h ≈ 3) and the thin CFRP plate of Table 5 under its exponential load (w/h ≈ 3), both in
/// large deflection with immovable edges: the step is set by the membrane's stability, and the
/// splitting's error is within the tolerance.
#[test]
fn the_chosen_step_in_large_deflection_meets_its_tolerance() {
    let p = Paper::bundled().unwrap();
    let steel = p.steel_plate(paper::THIN_SIDE_M);
    let step = ModalSystem::plate(
        Fluid::SEA_WATER,
        IncidentWave::Step {
            peak_pressure_pa: 1e5,
        },
        &steel,
        4,
        AddedMassModel::PAPER_IMPROVED,
    )
    .with_membrane(&steel, InplaneEdges::Immovable)
    .unwrap();
    // The peak is at 4.7 ms (the example's 36 modes; 16 here).
    let dt = check("thin steel", &step, &auto(1e-5, 6e-3, 0.01), 2.5e-7, 1e-8);
    assert!(dt >= 1e-6, "{dt}");
    let cfrp = p.cfrp_plate(paper::THIN_SIDE_M, Default::default());
    let exponential = ModalSystem::plate(
        Fluid::SEA_WATER,
        paper::cfrp_exponential_wave(),
        &cfrp,
        4,
        AddedMassModel::Greenspon,
    )
    .with_membrane(&cfrp, InplaneEdges::Immovable)
    .unwrap();
    // The peak is at 2.46 ms (Table 5's 144 modes; 16 here).
    let template = auto(1e-4, 3e-3, 0.01);
    let chosen = choose(&exponential, &template, |s| {
        peak_deflection(&exponential, s, None)
    })
    .unwrap();
    assert_eq!(chosen.bound, StepBound::LinearPhase, "{chosen:?}");
    check("thin CFRP", &exponential, &template, 2.5e-7, 1e-8);
}
