use super::*;
use crate::model::fluid::added_mass::AddedMassModel;
use crate::paper::{self, Paper};

fn steel(added_mass: AddedMassModel) -> ModalSystem {
    let paper = Paper::bundled().unwrap();
    ModalSystem::plate(
        paper::RIGID_PLATE_WATER,
        paper::steel_step_wave(),
        &paper.steel_plate(paper::THICK_SIDE_M),
        3,
        added_mass,
    )
}

fn request(scheme: Scheme, output_every: u64, cavitation: bool, extra: bool) -> PlanRequest {
    PlanRequest {
        scheme,
        time_step_s: 1e-7,
        output_every,
        cavitation,
        extra_probes: extra,
        exact_output_interval: true,
    }
}

fn name(plan: &RunPlan) -> &'static str {
    match plan {
        RunPlan::Blocked(_) => "blocked",
        RunPlan::BlockedAtOutputInterval { .. } => "blocked at output interval",
        RunPlan::AtOutputInterval { fine, .. } => match fine {
            Stepper::Exact(_) => "at output interval (per mode)",
            Stepper::ExactCoupled(_) => "at output interval (coupled)",
            _ => "at output interval (other)",
        },
        RunPlan::EveryStep(s) => match s {
            Stepper::Nsfd(_) => "every step (nsfd)",
            Stepper::Rk4(_) => "every step (rk4)",
            Stepper::Exact(_) => "every step (exact)",
            Stepper::ExactCoupled(_) => "every step (coupled)",
            Stepper::ExactRotary(_) => "every step (rotary)",
            Stepper::ExactMembrane(_) => "every step (membrane)",
        },
    }
}

/// The plan of each kind of run: the blocked loops wherever they apply, output-interval
/// stepping for the exact scheme without cavitation, every step otherwise.
#[test]
fn each_run_gets_its_plan() {
    let plain = steel(AddedMassModel::PAPER_IMPROVED);
    let coupled = steel(AddedMassModel::RayleighCoupled);
    let paper = Paper::bundled().unwrap();
    let membrane = steel(AddedMassModel::PAPER_IMPROVED)
        .with_membrane(
            &paper.steel_plate(paper::THICK_SIDE_M),
            crate::model::membrane::InplaneEdges::Immovable,
        )
        .unwrap();
    // The blocked loops' acceleration has no damping term: a damped plate steps per mode.
    let damped = ModalSystem::plate(
        paper::RIGID_PLATE_WATER,
        paper::steel_step_wave(),
        &paper
            .steel_plate(paper::THICK_SIDE_M)
            .with_structural_damping(0.02),
        3,
        AddedMassModel::PAPER_IMPROVED,
    );
    let cases = [
        (
            &damped,
            request(Scheme::Exact, 1, false, false),
            "every step (exact)",
        ),
        (
            &damped,
            request(Scheme::Exact, 10, false, false),
            "at output interval (per mode)",
        ),
        (&plain, request(Scheme::Nsfd, 1, false, false), "blocked"),
        (&plain, request(Scheme::Nsfd, 10, false, false), "blocked"),
        (
            &plain,
            request(Scheme::Nsfd, 1, true, false),
            "every step (nsfd)",
        ),
        (
            &plain,
            request(Scheme::Nsfd, 1, false, true),
            "every step (nsfd)",
        ),
        (
            &plain,
            request(Scheme::Rk4, 1, false, false),
            "every step (rk4)",
        ),
        (&plain, request(Scheme::Exact, 1, false, false), "blocked"),
        (
            &plain,
            request(Scheme::Exact, 10, false, false),
            "blocked at output interval",
        ),
        (
            &plain,
            request(Scheme::Exact, 10, false, true),
            "at output interval (per mode)",
        ),
        (
            &plain,
            request(Scheme::Exact, 10, true, false),
            "every step (exact)",
        ),
        (
            &coupled,
            request(Scheme::Exact, 1, false, false),
            "every step (coupled)",
        ),
        (
            &coupled,
            request(Scheme::Exact, 10, false, false),
            "at output interval (coupled)",
        ),
        (
            &membrane,
            request(Scheme::Exact, 1, false, false),
            "every step (membrane)",
        ),
        (
            &membrane,
            request(Scheme::Exact, 10, false, false),
            "every step (membrane)",
        ),
    ];
    for (system, req, expected) in cases {
        let got = name(&plan(system, &req).unwrap());
        assert_eq!(got, expected, "{req:?}");
    }
    let off = PlanRequest {
        exact_output_interval: false,
        ..request(Scheme::Exact, 10, false, false)
    };
    assert_eq!(name(&plan(&plain, &off).unwrap()), "blocked");
}
