//! `[solver]`: the scheme, its step and duration, cavitation, outputs and tolerance.

use super::*;

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub(in crate::scenario) struct RawSolver {
    pub(in crate::scenario) scheme: Option<String>,
    time_step: toml::Value,
    duration: f64,
    cavitation: Option<bool>,
    output_every: Option<i64>,
    output_interval: Option<f64>,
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
    let tolerance = match s.tolerance {
        Some(t) => v.within("solver.tolerance", t, TOLERANCE)?,
        None => crate::simulate::accuracy::DEFAULT_TOLERANCE,
    };
    let duration_s = v.within("solver.duration", s.duration, DURATION_S)?;
    let auto = match &s.time_step {
        toml::Value::String(word) if word == "auto" => true,
        toml::Value::Float(_) | toml::Value::Integer(_) => false,
        other => {
            return Err(v.err(
                "solver.time_step",
                other,
                "a step in seconds, or \"auto\" (the exact scheme's step chosen for solver.tolerance)",
            ));
        }
    };
    if auto && model == FluidModel::Retarded {
        return Err(v.err(
            "solver.time_step",
            "auto",
            "a step in seconds with fluid.model = \"retarded\" (the exact acoustics' own integrator, whose accuracy check is its own)",
        ));
    }
    let (time_step_s, output_every) = if auto {
        if scheme != Scheme::Exact {
            return Err(v.err(
                "solver.scheme",
                scheme.name(),
                "\"exact\" with solver.time_step = \"auto\" (nsfd and rk4 take a step in seconds, refused with the largest accurate one when too coarse)",
            ));
        }
        if let Some(every) = s.output_every {
            return Err(v.err(
                "solver.output_every",
                every,
                "no output_every with solver.time_step = \"auto\" (the step is not known before the run): give solver.output_interval in seconds",
            ));
        }
        let interval = match s.output_interval {
            Some(t) => v.within("solver.output_interval", t, TIME_STEP_S)?,
            None => duration_s / DEFAULT_AUTO_OUTPUTS,
        };
        if interval > duration_s {
            return Err(v.err(
                "solver.output_interval",
                interval,
                &format!("at most solver.duration = {duration_s} s"),
            ));
        }
        // The largest candidate step; the run's step is chosen from it by halving
        // (crate::simulate::auto_step).
        (interval, 1)
    } else {
        if let Some(t) = s.output_interval {
            return Err(v.err(
                "solver.output_interval",
                t,
                "no output_interval with a step in seconds (it is for solver.time_step = \"auto\"): give solver.output_every in steps",
            ));
        }
        let number = s
            .time_step
            .as_float()
            .or(s.time_step.as_integer().map(|i| i as f64));
        let time_step_s = v.within(
            "solver.time_step",
            number.expect("a number, matched above"),
            TIME_STEP_S,
        )?;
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
        (time_step_s, output_every)
    };
    Ok(Solver {
        scheme,
        time_step_s,
        duration_s,
        cavitation: s.cavitation.unwrap_or(false),
        output_every: output_every as u64,
        exact_output_interval: true,
        tolerance,
        time_step_auto: auto,
    })
}

/// Output samples of a `time_step = "auto"` run without `solver.output_interval`: the interval
/// is solver.duration / 1000 (1001 rows, t = 0 included).
pub const DEFAULT_AUTO_OUTPUTS: f64 = 1000.0;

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
    if scenario.solver.is_some_and(|s| s.time_step_auto) {
        return Err(v.err("solver.time_step", "auto", &expected("a step in seconds")));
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
