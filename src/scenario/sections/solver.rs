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
