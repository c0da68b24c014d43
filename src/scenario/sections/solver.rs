//! `[solver]`: the scheme, its step and duration, cavitation, outputs and tolerance.

use super::*;

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub(in crate::scenario) struct RawSolver {
    pub(in crate::scenario) scheme: Option<String>,
    time_step: f64,
    duration: f64,
    cavitation: Option<bool>,
    output_every: Option<i64>,
    tolerance: Option<f64>,
    pub(in crate::scenario) approach: Option<String>,
}

pub(super) fn parse_solver(
    v: &Validator,
    s: RawSolver,
    model: FluidModel,
) -> Result<Solver, InputError> {
    let scheme = match (s.scheme.as_deref(), model) {
        (Some("nsfd"), _) => Scheme::Nsfd,
        (Some("rk4"), _) => Scheme::Rk4,
        (Some("exact"), _) => Scheme::Exact,
        // The default: the exact propagator has no error from the scheme at any step (the
        // exact acoustics has its own integrator, and the field may be omitted there too).
        (None, _) => Scheme::Exact,
        (Some(other), _) => {
            return Err(v.err("solver.scheme", other, "\"nsfd\", \"rk4\" or \"exact\""));
        }
    };
    let time_step_s = v.within("solver.time_step", s.time_step, TIME_STEP_S)?;
    let tolerance = match s.tolerance {
        Some(t) => v.within("solver.tolerance", t, TOLERANCE)?,
        None => crate::simulate::accuracy::DEFAULT_TOLERANCE,
    };
    let duration_s = v.within("solver.duration", s.duration, DURATION_S)?;
    if !crate::simulate::time_step_fits(time_step_s, duration_s) {
        return Err(v.err(
            "solver.time_step",
            time_step_s,
            &format!("a time step below solver.duration = {duration_s}"),
        ));
    }
    let output_every = s.output_every.unwrap_or(1);
    if output_every < 1 {
        return Err(v.err(
            "solver.output_every",
            output_every,
            "an integer ≥ 1 (steps)",
        ));
    }
    let rows = duration_s / time_step_s / output_every as f64;
    if rows > MAX_OUTPUT_ROWS {
        return Err(v.err(
            "solver.time_step",
            time_step_s,
            &format!("at most {MAX_OUTPUT_ROWS:e} output rows (duration/time_step/output_every = {rows:e}); raise time_step or output_every"),
        ));
    }
    Ok(Solver {
        scheme,
        time_step_s,
        duration_s,
        cavitation: s.cavitation.unwrap_or(false),
        output_every: output_every as u64,
        exact_output_interval: true,
        tolerance,
    })
}

/// `solver.approach`: "daa1" (default), "two_step" or "by_region" ([`Approach`]).
pub(super) fn parse_approach(v: &Validator, s: Option<&RawSolver>) -> Result<Approach, InputError> {
    match s.and_then(|s| s.approach.as_deref()) {
        None | Some("daa1") => Ok(Approach::Daa1),
        Some("two_step") => Ok(Approach::TwoStep),
        Some("by_region") => Ok(Approach::ByRegion),
        Some(other) => Err(v.err(
            "solver.approach",
            other,
            "\"daa1\" (the paper's model, default), \"two_step\" (Appendix C) or \"by_region\" (the model of the load's region, Sec. 5.2.2)",
        )),
    }
}

/// The scenario's parts a two-step run (`approach` other than "daa1") cannot carry, refused by
/// their fields: Appendix C is written for a plate under an exponential wave (stage I is
/// Taylor's free plate, stage II the linear free vibration mode by mode), and its stage II starts
/// in motion, which only the per-mode exact integrator carries.
pub(super) fn check_approach(
    v: &Validator,
    approach: Approach,
    scenario: &Scenario,
) -> Result<(), InputError> {
    if approach == Approach::Daa1 {
        return Ok(());
    }
    let expected = |why: &str| {
        format!(
            "{why} with solver.approach = \"{}\" (the two-step approach of Appendix C); or approach = \"daa1\"",
            approach.name()
        )
    };
    if scenario.fluid_model == FluidModel::Retarded {
        return Err(v.err("fluid.model", "retarded", &expected("\"daa1\"")));
    }
    if let Some(IncidentWave::Step { .. }) = scenario.load {
        return Err(v.err(
            "load.kind",
            "step",
            &expected("\"exponential\" or \"tnt\" (Taylor's stage I needs a decay time)"),
        ));
    }
    match &scenario.structure {
        Some(Structure::Rigid(_)) => {
            return Err(v.err("structure.kind", "rigid", &expected("\"plate\"")));
        }
        Some(Structure::Plate {
            plate, added_mass, ..
        }) => {
            if added_mass.is_coupled() {
                return Err(v.err(
                    "structure.added_mass",
                    "rayleigh_coupled",
                    &expected("a diagonal added mass (\"greenspon\", Appendix C's, \"improved\" or \"rayleigh\"), as stage II is written mode by mode (Eq. (C2))"),
                ));
            }
            if plate.rotary_inertia {
                return Err(v.err(
                    "structure.rotary_inertia",
                    "true",
                    &expected("false (Eq. (C2) is the paper's FSDT without rotatory inertia)"),
                ));
            }
        }
        None => {}
    }
    if scenario.baffle {
        return Err(v.err(
            "structure.baffle",
            "true",
            &expected("false (stage I is Taylor's free plate in the plane wave)"),
        ));
    }
    if scenario.large_deflection.is_some() {
        return Err(v.err(
            "structure.large_deflection",
            "true",
            &expected("false (stage II is the linear free vibration of Eq. (C2))"),
        ));
    }
    if let Some(solver) = scenario.solver
        && solver.scheme != Scheme::Exact
    {
        return Err(v.err(
            "solver.scheme",
            solver.scheme.name(),
            &expected("\"exact\" (stage II starts in motion, from the Taylor velocity, which the NSFD and RK4 steppers here do not carry)"),
        ));
    }
    Ok(())
}
