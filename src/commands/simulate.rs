//! `simulate`: integrate a scenario and stream the CSV `t_s,w_m,v_m_per_s,a_m_per_s2,p_total_pa`
//! at the plate centre to standard output or a file; with `fluid.model = "retarded"`, the exact
//! acoustics (retarded Rayleigh integral) instead. The summary (peak, its time, w_max/h, the TNT
//! load's P0, τ and ψ) and every validity warning go to the console. With `--stresses` the CSV
//! gains the stresses at the plate centre: on an isotropic plate the plane stresses on the
//! air-backed face and their von Mises equivalent; on a laminate the ply stresses of the
//! critical ply face and its failure index ([`crate::model::stress::failure`]). The summary gives the
//! peak over the whole plate (a grid, every ply face, the transverse shear), where and when, and
//! the first yield or ply failure ([`super::stress_output`]).

use super::Console;
use super::InContext;
use crate::export::CsvRows;
use crate::files::output_file::{OutputFile, Ownership};
use crate::numfmt::sig;
use crate::scenario::{Scenario, SetupFor};
use crate::simulate::{self, RunControl};
use std::io::Write;
use std::path::Path;

/// `simulate`: rows are streamed to the file (through its temporary sibling) or to stdout as
/// they are computed; a summary and any warnings go to stderr.
pub fn simulate(
    out: &mut dyn Write,
    scenario: &Path,
    file: Option<&Path>,
    stresses: bool,
    console: &dyn Console,
) -> super::CommandResult<()> {
    let s = Scenario::load(scenario)?;
    if s.fluid_model == crate::scenario::FluidModel::Retarded {
        if stresses {
            return Err(super::CommandError::Refused(format!(
                "{}: --stresses is for the DAA1 model (fluid.model = \"daa1\"); the exact acoustics writes deflection and pressure only",
                s.file.display()
            )));
        }
        return retarded(out, &s, file, console);
    }
    let (wave, structure, solver) = s.simulation()?;
    if stresses {
        super::stress_output::StressOutput::check(&s, structure)?;
    }
    s.check_setup_work(SetupFor::Run)?;
    super::say_warnings(console, &s.warnings());
    let named = |e: simulate::SimulationError| super::CommandError::In {
        context: scenario.display().to_string(),
        source: Box::new(e),
    };
    let plate = match structure {
        crate::model::daa1::Structure::Plate { plate, .. } => Some(plate),
        crate::model::daa1::Structure::Rigid(_) => None,
    };
    let answer =
        simulate::answer::Answer::of(s.approach, plate, s.system(wave, structure)?, &solver)
            .map_err(named)?;
    let system = &answer.system;
    // solver.time_step = "auto": the step chosen for solver.tolerance before anything is
    // written (simulate::auto_step), on the peak |w| and with --stresses the peak stress too.
    let (solver, auto_line) = if solver.time_step_auto {
        let cancel = Some(crate::files::interrupt::flag());
        let chosen = simulate::auto_step::choose(system, &solver, |trial| {
            if !stresses {
                return simulate::auto_step::peak_deflection(system, trial, cancel);
            }
            let mut judge = super::stress_output::StressOutput::of(&s, structure, system)
                .map_err(|e| simulate::SimulationError::StressSetup(e.to_string()))?;
            // The judged peak so far, the second compared peak.
            let mut judged = |t_s: f64, w_m: &[f64]| {
                judge.observe(t_s, w_m, None);
                judge.peaks.judged.map_or(0.0, |p| p.value)
            };
            Ok(simulate::auto_step::trial_run(system, trial, cancel, Some(&mut judged))?.0)
        })
        .map_err(named)?;
        let line = chosen.summary_line(solver.tolerance);
        (chosen.solver(&solver), Some(line))
    } else {
        (solver, None)
    };
    let mut stress_output = if stresses {
        Some(super::stress_output::StressOutput::of(
            &s, structure, system,
        )?)
    } else {
        None
    };
    // With --stresses every step's state is judged over the plate (the peak stress and the first
    // failure are results on the Δt grid, as the peak |w| is), and every output_every-th is a
    // CSV row.
    let every = solver.output_every.max(1);
    let run_solver = if stresses {
        simulate::Solver {
            output_every: 1,
            ..solver
        }
    } else {
        solver
    };
    // Stability, work (the stresses' included) and accuracy are all known before the first row
    // is written.
    let (checked, accuracy) = simulate::accuracy::checked_run(
        system,
        &run_solver,
        stress_output.as_ref().map(|o| o.work()),
        Some(crate::files::interrupt::flag()),
    )
    .map_err(named)?;
    let steps = checked.steps();
    // The paper's own step rule, Sec. 2.1, quoted as the paper's (on stderr: stdout is the CSV);
    // the run's accuracy is its own estimate, in the summary.
    console.say(&format!(
        "{}: {} modes, {} steps of {} s with {} (the paper's own rule for its NSFD, Sec. 2.1, is Δt ≤ π/(200ω) = {} s for the fundamental mode; this run's accuracy is its own estimate, below)",
        scenario.display(),
        system.modes.len(),
        steps,
        sig(solver.time_step_s, 4),
        solver.scheme.name(),
        sig(system.paper_step_rule_s(), 4),
    ));
    let bar = console.progress(steps, "simulate");
    let progress = |done: u64, _total: u64| bar.set(done);
    let control = RunControl {
        progress: Some(&progress),
        cancel: Some(crate::files::interrupt::flag()),
        states: stresses,
        // The output-to-output stepping runs on one thread, so the core count (cgroup reads:
        // 50–80 µs of a 2–3 ms run here) is asked only for the step loops that use it.
        threads: if simulate::at_output_interval(&run_solver) {
            1
        } else {
            std::thread::available_parallelism().map_or(1, |n| n.get())
        },
    };
    let header = stress_output
        .as_ref()
        .map_or(simulate::CSV_HEADER, |o| o.header());
    // The CSV row of the run's sample `k` (t = 0 is sample 0), if it is one.
    let mut sample_index = 0u64;
    let mut row_numbers = |row: &simulate::Sample, w_m: &[f64]| -> Option<Vec<f64>> {
        let k = sample_index;
        sample_index += 1;
        match stress_output.as_mut() {
            Some(o) => {
                let is_row = k.is_multiple_of(every);
                let mut numbers = is_row.then(|| simulate::csv_numbers(row).to_vec());
                o.observe(row.t_s, w_m, numbers.as_mut());
                numbers
            }
            None => Some(simulate::csv_numbers(row).to_vec()),
        }
    };
    let summary = match file {
        Some(path) => {
            let mut f = OutputFile::create(
                path,
                Ownership::FirstLineOf {
                    header,
                    family: &simulate::CSV_HEADERS,
                },
            )?;
            let mut csv = CsvRows::numbers_after_header(&mut f, header)
                .with_integer_columns(header, &simulate::CSV_INTEGER_COLUMNS);
            let summary = checked
                .run(&[], control, |row, _, w_m| match row_numbers(row, w_m) {
                    Some(numbers) => csv.numbers(&numbers),
                    None => Ok(()),
                })
                .map_err(named)?;
            // The bar is cleared before any line is said, so none is left on the terminal.
            bar.finish();
            csv.into_inner()
                .and_then(|w| w.flush())
                .with_context(|| format!("{}: cannot write", path.display()))?;
            let target = f.commit()?;
            console.say(&format!("written to {}", target.display()));
            summary
        }
        None => {
            let mut csv = CsvRows::numbers_with_header(&mut *out, header)
                .context("writing to standard output")?
                .with_integer_columns(header, &simulate::CSV_INTEGER_COLUMNS);
            let summary = checked
                .run(&[], control, |row, _, w_m| match row_numbers(row, w_m) {
                    Some(numbers) => csv.numbers(&numbers),
                    None => Ok(()),
                })
                .map_err(named)?;
            bar.finish();
            csv.flush().context("writing to standard output")?;
            summary
        }
    };
    let peak = Peak {
        deflection_m: summary.peak_abs_deflection_m,
        time_s: summary.peak_time_s,
        steps: summary.steps,
        first_cavitation_s: summary.first_cavitation_s,
        at_end: summary.peak_at_end(&run_solver),
        slope_rad: summary.peak_slope_rad,
        pressure: summary.pressure,
        rows_per_period: rows_per_period(system.fundamental_omega_rad_per_s(), &solver),
        output_every: solver.output_every,
    };
    let notes = answer::notes(&answer);
    for line in summary_lines(&s, &wave, system.areal_mass_kg_per_m2, plate, &peak, &notes) {
        console.say(&line);
    }
    match &auto_line {
        Some(line) => console.say(line),
        // The exact scheme's linear part has no step error, but the membrane's splitting has.
        None if system.membrane.is_some() => console.say(&format!(
            "accuracy: the linear part is exact at any step, the membrane's splitting (Strang, second order in Δt) is not: its error at solver.time_step = {} s is not estimated; solver.time_step = \"auto\" chooses the step for solver.tolerance = {}",
            sig(solver.time_step_s, 4),
            simulate::accuracy::percent(solver.tolerance)
        )),
        None => console.say(&accuracy.summary_line(solver.tolerance)),
    }
    if let Some(o) = &stress_output {
        for line in o.summary_lines() {
            console.say(&line);
        }
    }
    Ok(())
}

/// Most steps of a `fluid.model = "retarded"` run: its history is kept in memory (the output
/// is written after the run), 40 bytes a step.
const MAX_RETARDED_STEPS: u64 = 2_000_000;
/// Most multiply–adds of a `fluid.model = "retarded"` run's convolution (about 10⁹ a second
/// on one core: a minute and a half).
const MAX_RETARDED_WORK: u64 = 100_000_000_000;

fn retarded(
    out: &mut dyn Write,
    s: &Scenario,
    file: Option<&Path>,
    console: &dyn Console,
) -> super::CommandResult<()> {
    let (wave, structure, solver) = s.retarded()?;
    super::say_warnings(console, &s.warnings());
    let steps = simulate::step_count(solver.time_step_s, solver.duration_s);
    if steps > MAX_RETARDED_STEPS {
        return Err(super::CommandError::Refused(format!(
            "{}: solver.duration / solver.time_step = {steps} steps, more than the {MAX_RETARDED_STEPS} the exact acoustics keeps in memory: raise solver.time_step or shorten solver.duration",
            s.file.display()
        )));
    }
    let system = structure.system(&s.fluid, solver.time_step_s);
    let work = system.work(steps);
    if work > MAX_RETARDED_WORK {
        return Err(super::CommandError::Refused(format!(
            "{}: the exact acoustics would take {work:.3e} multiply–adds ({steps} steps × {} kernel points × {} mode pairs), more than {MAX_RETARDED_WORK:.0e}: lower structure.modes, raise solver.time_step or shorten solver.duration",
            s.file.display(),
            system.kernel.len(),
            system.probe.len().pow(2)
        )));
    }
    let bar = console.progress(steps, "exact acoustics");
    let history = system.response_with(&wave, steps as usize, solver.cavitation, &|done| {
        bar.set(done as u64)
    });
    bar.finish();
    let every = solver.output_every.max(1) as usize;
    let rows = history.iter().step_by(every).map(|x| simulate::Sample {
        t_s: x.t_s,
        w_m: x.w_m,
        v_m_per_s: x.v_m_per_s,
        a_m_per_s2: x.a_m_per_s2,
        p_total_pa: x.p_total_pa,
        p_scattered_pa: x.p_total_pa - 2.0 * wave.pressure_pa(x.t_s),
    });
    let mut csv = CsvRows::numbers_after_header(
        Vec::with_capacity(64 * (history.len() / every + 2)),
        simulate::CSV_HEADER,
    );
    for r in rows {
        csv.numbers(&simulate::csv_numbers(&r))
            .expect("writing to memory");
    }
    let text = csv.into_string();
    match file {
        Some(path) => {
            // The output file writes the header line itself.
            let mut f = OutputFile::create(
                path,
                Ownership::FirstLineOf {
                    header: simulate::CSV_HEADER,
                    family: &simulate::CSV_HEADERS,
                },
            )?;
            f.write_all(text.as_bytes())
                .with_context(|| format!("{}: cannot write", path.display()))?;
            let target = f.commit()?;
            console.say(&format!("written to {}", target.display()));
        }
        None => {
            super::print(out, &format!("{}\n{text}", simulate::CSV_HEADER))?;
        }
    }
    let (w, t) = history.iter().fold((0.0f64, 0.0), |(w, t), x| {
        if x.w_m.abs() > w {
            (x.w_m.abs(), x.t_s)
        } else {
            (w, t)
        }
    });
    let what = match &structure {
        crate::scenario::RetardedStructure::Rigid { size_m, .. } => format!(
            "the baffled rigid plate ({} m × {} m, plate average)",
            sig(size_m.0, 4),
            sig(size_m.1, 4)
        ),
        crate::scenario::RetardedStructure::Plate {
            plate,
            modes_per_direction,
        } => format!(
            "the baffled plate ({} m × {} m, {} modes, centre)",
            sig(plate.length_x_m, 4),
            sig(plate.length_y_m, 4),
            modes_per_direction.pow(2)
        ),
    };
    console.say(&format!(
        "{}: exact acoustics of {what} (retarded Rayleigh integral), {steps} steps of {} s",
        s.file.display(),
        sig(solver.time_step_s, 4)
    ));
    let (ms, plate) = match &structure {
        crate::scenario::RetardedStructure::Rigid { rigid, .. } => {
            (rigid.areal_mass_kg_per_m2, None)
        }
        crate::scenario::RetardedStructure::Plate { plate, .. } => {
            (plate.areal_mass_kg_per_m2(), Some(plate))
        }
    };
    let mut pressure = simulate::PressureRecord::default();
    for x in history.iter().step_by(every) {
        pressure.observe(x.t_s, x.p_total_pa);
    }
    let omega_air = match &structure {
        crate::scenario::RetardedStructure::Rigid { rigid, .. } => {
            (rigid.areal_stiffness_n_per_m3 / rigid.areal_mass_kg_per_m2).sqrt()
        }
        crate::scenario::RetardedStructure::Plate { plate, .. } => {
            2.0 * std::f64::consts::PI
                * plate.frequency_in_air_hz(crate::model::plate::Mode { m: 1, n: 1 })
        }
    };
    let peak = Peak {
        deflection_m: w,
        time_s: t,
        steps,
        first_cavitation_s: history.iter().find(|x| x.cavitating).map(|x| x.t_s),
        at_end: w > 0.0 && t >= (steps as f64 - 0.5) * solver.time_step_s,
        slope_rad: None,
        pressure,
        rows_per_period: rows_per_period(omega_air, &solver),
        output_every: solver.output_every,
    };
    let notes =
        answer::Notes::of_stage(crate::model::two_step::stage_one(&s.fluid, &wave, ms).as_ref());
    for line in summary_lines(s, &wave, ms, plate, &peak, &notes) {
        console.say(&line);
    }
    Ok(())
}

/// The peak of a run, as its summary reports it.
struct Peak {
    deflection_m: f64,
    time_s: f64,
    steps: u64,
    first_cavitation_s: Option<f64>,
    /// Whether the peak is at the run's last step (the run may have stopped before it).
    at_end: bool,
    /// The largest slope |∇w| over the plate and the outputs of a large-deflection run.
    slope_rad: Option<f64>,
    /// The total pressure at the probe over the output rows.
    pressure: simulate::PressureRecord,
    /// Output rows per in-air fundamental period (None without one: a rigid plate on no spring).
    rows_per_period: Option<f64>,
    output_every: u64,
}

/// Output rows per in-air fundamental period 2π/ω of a run of `solver`.
fn rows_per_period(omega_rad_per_s: f64, solver: &simulate::Solver) -> Option<f64> {
    (omega_rad_per_s > 0.0).then(|| {
        2.0 * std::f64::consts::PI
            / omega_rad_per_s
            / (solver.time_step_s * solver.output_every.max(1) as f64)
    })
}

/// Output rows per in-air fundamental period below which the summary says that the total
/// pressure, read at the rows only, may dip below zero between them unseen: the sampling of
/// `sweep` ([`crate::sweep::INTERVALS_PER_PERIOD`]).
const ROWS_PER_PERIOD_FOR_PRESSURE: f64 = crate::sweep::INTERVALS_PER_PERIOD;

/// The run's summary for stderr, for DAA1 and the exact acoustics alike: the peak deflection
/// and its time, the first cavitation, the TNT load's P0, τ and ψ, w_max/h for a plate, and a
/// warning where the result is outside the model's validity.
fn summary_lines(
    s: &Scenario,
    wave: &crate::model::load::incident::IncidentWave,
    areal_mass_kg_per_m2: f64,
    plate: Option<&crate::model::plate::Plate>,
    peak: &Peak,
    notes: &answer::Notes,
) -> Vec<String> {
    let mut lines = vec![format!(
        "peak |w| = {} m at t = {} s (over all {} time steps)",
        sig(peak.deflection_m, 4),
        sig(peak.time_s, 4),
        peak.steps
    )];
    if let Some(t) = peak.first_cavitation_s {
        lines.push(format!(
            "cavitation first clamped the pressure at t = {} s",
            sig(t, 4)
        ));
    }
    if let Some(tnt) = s.tnt {
        let tau = -1.0 / wave.exponent_per_s();
        lines.push(format!(
            "TNT {} kg at {} m (Eq. (2), Reid 1996): P0 = {} MPa, τ = {} s, ψ = ρw·cw·τ/ms = {}",
            sig(tnt.charge_mass_kg, 4),
            sig(tnt.standoff_m, 4),
            sig(wave.peak_pressure_pa() / 1e6, 4),
            sig(tau, 4),
            sig(s.fluid.fsi_parameter(tau, areal_mass_kg_per_m2), 4)
        ));
        if let Some(far) = s.far_field() {
            lines.extend(far.warnings().into_iter().map(|w| format!("warning: {w}")));
        }
    }
    lines.extend(notes.lines.iter().cloned());
    match plate {
        Some(plate) => {
            let ratio = peak.deflection_m / plate.thickness_m();
            lines.push(format!("w_max/h = {}", sig(ratio, 4)));
            if let (Some(slope), Some(edges)) = (peak.slope_rad, s.large_deflection) {
                let limit = crate::model::membrane::MODERATE_ROTATION_LIMIT_RAD;
                lines.push(format!(
                    "large deflection (von Kármán membrane, {} in-plane edges): largest slope |∇w| = {} rad over the plate (at every step)",
                    edges.name(),
                    sig(slope, 4)
                ));
                if slope > limit {
                    lines.push(format!(
                        "warning: the largest slope |∇w| = {} rad exceeds {limit} rad, the moderate-rotation bound of the von Kármán model (its strains keep the rotations to first order); beyond it finite rotations, not modelled, matter",
                        sig(slope, 3)
                    ));
                }
            } else if ratio > crate::model::plate::SMALL_DEFLECTION_LIMIT {
                lines.push(format!(
                    "warning: w_max/h = {} exceeds {}, the limit of the linear small-deflection theory (Sec. 5.1: results are valid only up to w_max/h ≤ 0.5; beyond it geometric nonlinearity, not modelled, takes over)",
                    sig(ratio, 3),
                    crate::model::plate::SMALL_DEFLECTION_LIMIT
                ));
            }
            if notes.daa1_alone
                && let Some(w) = simulate::decay_warning(plate, wave.decay_time_s())
            {
                lines.push(format!("warning: {w}"));
            }
        }
        None => lines.push("rigid plate: no thickness is given, so w_max/h is not computed".into()),
    }
    if notes.pressure_modelled {
        let rows = match (peak.pressure.every_step, peak.pressure.samples) {
            (true, n) => format!("the {n} time steps (t = 0 included)"),
            (false, 1) => "the 1 output row".to_string(),
            (false, n) => format!("the {n} output rows"),
        };
        let probe = if plate.is_some() {
            "at the plate centre"
        } else {
            "on the rigid plate"
        };
        match peak.pressure.negative_warning(wave.peak_pressure_pa(), probe, &rows) {
            Some(w) => lines.push(format!(
                "warning: {w}{}",
                if plate.is_none() {
                    " (solver.cavitation = true clamps it at zero, as the paper does for the rigid plate, Sec. 2.1)"
                } else {
                    ""
                }
            )),
            None => {
                if let Some(r) = peak
                    .rows_per_period
                    .filter(|&r| r < ROWS_PER_PERIOD_FOR_PRESSURE && !peak.pressure.every_step)
                {
                    let every = (peak.output_every as f64 * r / ROWS_PER_PERIOD_FOR_PRESSURE)
                        .floor()
                        .max(1.0);
                    lines.push(format!(
                        "warning: the total pressure {probe} stays at or above zero at {rows}, but they sample only {} per in-air fundamental period, too few to see a dip below zero between them (water cannot sustain one, Sec. 5.2.2): set solver.output_every to at most {every} for {ROWS_PER_PERIOD_FOR_PRESSURE}",
                        sig(r, 3)
                    ));
                }
            }
        }
    }
    if peak.at_end {
        lines.push(format!(
            "warning: {}",
            simulate::peak_at_end_warning(peak.time_s)
        ));
    }
    lines
}

mod answer;
#[cfg(test)]
mod tests;
