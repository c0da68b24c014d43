//! Command-line interface: `validate`, `list`, `run`, `simulate`, `bench`, `sweep`, `modes`. Part
//! of the binary only: the library does the work and knows nothing of the command line.
//!
//! Every write to standard output is checked: a closed pipe (`| head`) ends the command quietly,
//! any other write error (a full disk, `> /dev/full`) is an error with exit status 2.

use anyhow::Context;
use clap::{Parser, Subcommand};
use std::io::{IsTerminal, Write};
use std::path::PathBuf;
use undex_daa::export::CsvRows;
use undex_daa::files::output_file::{OutputFile, Ownership};
use undex_daa::files::owned_folder;
use undex_daa::harness::{self, CaseOutput};
use undex_daa::model::plate::mode_frequencies;
use undex_daa::numfmt::sig;
use undex_daa::reference::ReferenceStore;
use undex_daa::report;
use undex_daa::scenario::{Scenario, SetupFor};
use undex_daa::simulate::{self, RunControl};

const EXAMPLES: &str = "Examples:
  undex-daa validate                      run every paper case, write report/
  undex-daa validate --out /tmp/report    write the report elsewhere
  undex-daa list                          the cases (--checks: and their checks)
  undex-daa run table3                    one case, its checks on stdout
  undex-daa modes examples/scenarios/steel_step.toml
  undex-daa simulate examples/scenarios/cfrp_exponential.toml --out cfrp.csv
  undex-daa bench --out report            time the schemes, refresh report/TIMING.md

Exit status: 0 done (validate, run: every check met its expected outcome), 1 some check did not,
2 usage, input or output error, or a run refused or stopped (the message says why), 130 interrupted.";

#[derive(Debug, Parser)]
#[command(name = "undex-daa", version, about = "Closed-form DAA1 model of plates under far-field UNDEX, and its validation against the paper", after_help = EXAMPLES)]
pub struct Cli {
    #[command(subcommand)]
    pub command: Command,
}

#[derive(Debug, Subcommand)]
pub enum Command {
    /// Run every paper case; write VALIDATION.md, checks.csv and figures/ into --out.
    Validate {
        /// Report folder: new, empty, or a report folder written by undex-daa (marked by
        /// .undex-daa-report). Only the report's own files are replaced, atomically; anything
        /// else in the folder is kept.
        #[arg(long, default_value = "report")]
        out: PathBuf,
        /// Reference folder (default: ./reference, else the bundled one).
        #[arg(long)]
        reference: Option<PathBuf>,
        /// Run only this case, as `list` names it (repeatable; default: every case). The
        /// report then holds only these cases.
        #[arg(long = "case", value_name = "NAME")]
        cases: Vec<String>,
    },
    /// List the cases (with --checks: run them and list their checks).
    List {
        /// Also run every case and list its checks.
        #[arg(long)]
        checks: bool,
        #[arg(long)]
        reference: Option<PathBuf>,
    },
    /// Run one case and print its checks as a table.
    Run {
        /// Case name, as `list` prints it.
        case: String,
        #[arg(long)]
        reference: Option<PathBuf>,
    },
    /// Integrate a scenario; CSV t_s,w_m,v_m_per_s,a_m_per_s2,p_total_pa at the plate centre.
    Simulate {
        /// Scenario TOML with [load], [structure] and [solver].
        scenario: PathBuf,
        /// Write the CSV to this file instead of stdout: a new file or an earlier output of
        /// `simulate` (a symlink is followed); it appears only when complete.
        #[arg(long)]
        out: Option<PathBuf>,
    },
    /// Time the schemes on the Table 5 workloads; Markdown (or --csv) on stdout.
    Bench {
        /// Print the CSV table (workload,scheme,time_step_s,...) instead of Markdown.
        #[arg(long)]
        csv: bool,
        /// Also write TIMING.md and timing_work_precision.svg into this folder (new, empty, or
        /// written by undex-daa); nothing is written without it.
        #[arg(long)]
        out: Option<PathBuf>,
        /// Repeats per timing (median and interquartile range are quoted).
        #[arg(long, default_value_t = 5)]
        repeats: usize,
    },
    /// Map a plate's threat space: run every charge–standoff point of the scenario's [sweep]
    /// (TNT loads, Eq. (2)) and write sweep.csv and sweep.svg into --out.
    Sweep {
        /// Scenario TOML with a TNT [load], a [structure] of kind "plate", [solver] and [sweep].
        scenario: PathBuf,
        /// Output folder: new, empty, or written by `sweep` (marked by .undex-daa-sweep); only
        /// sweep.csv and sweep.svg are replaced.
        #[arg(long, default_value = "sweep")]
        out: PathBuf,
    },
    /// In-air and in-water frequencies of the plate of a scenario file (CSV on stdout).
    Modes {
        /// Scenario TOML with a [structure] of kind "plate".
        scenario: PathBuf,
        /// The coupled wet modes of the exact added-mass matrix instead: CSV
        /// mode,f_water_hz,dominant_m,dominant_n,participation, sorted by frequency.
        #[arg(long)]
        coupled: bool,
    },
}

/// Outcome of a command: the exit code it asks for.
pub type ExitCode = i32;

/// The buffer of the CSV writers (standard output and `simulate --out`): 16 kB. On the
/// thin-CFRP `simulate` (53 kB of CSV) it takes 11–18 fewer page faults than 64 kB, at the same
/// whole-process time (300-run interleaved A/B of two binaries copied at the same moment): the
/// fewer fresh pages and the few more write calls weigh the same.
const WRITE_BUFFER_BYTES: usize = 1 << 14;

/// A line on standard error. A write error there (a closed or full stderr) is ignored, not a
/// panic as in `eprintln!`: there is nowhere left to report it, and the exit status still tells.
macro_rules! say {
    ($($arg:tt)*) => {{
        use std::io::Write as _;
        let _ = writeln!(std::io::stderr(), $($arg)*);
    }};
}
pub(crate) use say;

/// Buffered standard output whose every error is reported.
struct Stdout {
    out: std::io::BufWriter<std::io::Stdout>,
    checked: bool,
}

/// An error unless standard output is open for writing. Rust's standard output takes writes that
/// fail with EBADF as done, so a command with its output opened for reading only
/// (`1</dev/null`) would exit 0 having written nothing. A closed standard output (`>&-`) is
/// reopened by Rust's start-up code on `/dev/null` for reading and writing (`O_RDWR`), which a
/// shell's `> /dev/null` never does (`O_WRONLY`): that pair is taken as closed.
pub fn check_stdout_writable() -> anyhow::Result<()> {
    #[cfg(unix)]
    {
        use rustix::fs::{OFlags, fcntl_getfl, fstat, stat};
        let closed = || {
            anyhow::anyhow!(
                "standard output is closed (`>&-`): nothing could be written (redirect it to a file, or use --out where the command has it)"
            )
        };
        let mode = fcntl_getfl(std::io::stdout()).map_err(|_| closed())? & OFlags::RWMODE;
        if mode == OFlags::RDWR
            && let (Ok(out), Ok(null)) = (fstat(std::io::stdout()), stat("/dev/null"))
            && (out.st_rdev, out.st_mode & 0o170000) == (null.st_rdev, null.st_mode & 0o170000)
        {
            return Err(closed());
        }
        if mode != OFlags::WRONLY && mode != OFlags::RDWR {
            anyhow::bail!(
                "standard output is not open for writing (e.g. `1</dev/null`): nothing could be written (redirect it to a file, or use --out where the command has it)"
            );
        }
    }
    Ok(())
}

impl Stdout {
    fn new() -> Stdout {
        Stdout {
            out: std::io::BufWriter::with_capacity(WRITE_BUFFER_BYTES, std::io::stdout()),
            checked: false,
        }
    }
    /// The writer, once standard output is known to be writable.
    fn writer(&mut self) -> anyhow::Result<&mut std::io::BufWriter<std::io::Stdout>> {
        if !self.checked {
            check_stdout_writable()?;
            self.checked = true;
        }
        Ok(&mut self.out)
    }
    fn print(&mut self, text: &str) -> anyhow::Result<()> {
        self.writer()?
            .write_all(text.as_bytes())
            .context("writing to standard output")
    }
    fn finish(mut self) -> anyhow::Result<()> {
        self.out.flush().context("writing to standard output")
    }
}

/// Longest line of an error message printed whole: a value echoed from the input (a 500 kB
/// TOML string) is cut in its middle, so that the line's start (the file and field) and its end
/// (what was expected) stay, with the count of what was left out.
const MAX_MESSAGE_LINE_CHARS: usize = 1200;

/// `text` with every line longer than [`MAX_MESSAGE_LINE_CHARS`] cut in its middle.
pub fn cut_long_lines(text: &str) -> String {
    let (head, tail) = (400, 600);
    text.lines()
        .map(|line| {
            let chars: Vec<char> = line.chars().collect();
            if chars.len() <= MAX_MESSAGE_LINE_CHARS {
                line.to_string()
            } else {
                format!(
                    "{} … ({} characters not shown) … {}",
                    chars[..head].iter().collect::<String>(),
                    chars.len() - head - tail,
                    chars[chars.len() - tail..].iter().collect::<String>()
                )
            }
        })
        .collect::<Vec<_>>()
        .join("\n")
}

/// What a failed parse prints, and the exit status: `--help` and `--version` go to standard
/// output (exit 0, or 2 with a message if it cannot be written: closed, read-only or full), a
/// usage error to standard error (exit 2).
pub fn usage(e: clap::Error) -> ExitCode {
    if e.use_stderr() {
        let _ = e.print();
        return e.exit_code();
    }
    let text = e.render().to_string();
    let written = check_stdout_writable().and_then(|()| {
        let mut out = std::io::stdout().lock();
        out.write_all(text.as_bytes())
            .and_then(|()| out.flush())
            .context("writing to standard output")
    });
    match written {
        Ok(()) => 0,
        Err(e) if is_closed_pipe(&e) => 0,
        Err(e) => {
            say!("error: {e:#}");
            2
        }
    }
}

/// Whether an error is a closed pipe on the way out (`| head`), which ends a command quietly.
pub fn is_closed_pipe(e: &anyhow::Error) -> bool {
    e.chain().any(|c| {
        c.downcast_ref::<std::io::Error>()
            .is_some_and(|io| io.kind() == std::io::ErrorKind::BrokenPipe)
            || c.downcast_ref::<simulate::SimulationError>()
                .is_some_and(|s| matches!(s, simulate::SimulationError::Output(io) if io.kind() == std::io::ErrorKind::BrokenPipe))
    })
}

fn store(reference: Option<PathBuf>) -> ReferenceStore {
    reference.map_or_else(ReferenceStore::bundled, ReferenceStore::new)
}

fn all_as_expected(outputs: &[CaseOutput]) -> bool {
    outputs
        .iter()
        .all(|o| o.checks.iter().all(|r| r.status.as_expected()))
}

fn checks_table(o: &CaseOutput) -> String {
    let mut t = format!("{}: {}\n", o.name, o.title);
    t.push_str(&format!(
        "{:<70} {:>14} {:>14} {:>12}  status\n",
        "check", "reference", "ours", "allowance"
    ));
    for r in &o.checks {
        t.push_str(&format!(
            "{:<70} {:>14} {:>14} {:>12}  {}\n",
            r.check.name,
            sig(r.check.reference, 6),
            sig(r.check.computed, 6),
            sig(r.allowance, 3),
            r.status.label()
        ));
    }
    t
}

/// A progress bar on stderr when stderr is a terminal; hidden otherwise.
fn progress_bar(len: u64, what: &str) -> indicatif::ProgressBar {
    if !std::io::stderr().is_terminal() {
        return indicatif::ProgressBar::hidden();
    }
    let bar = indicatif::ProgressBar::new(len);
    bar.set_style(
        indicatif::ProgressStyle::with_template("{msg} [{bar:40}] {percent:>3}% {eta} left")
            .unwrap_or_else(|_| indicatif::ProgressStyle::default_bar()),
    );
    bar.set_message(what.to_string());
    bar
}

fn print_warnings(warnings: &[String]) {
    for w in warnings {
        say!("warning: {w}");
    }
}

pub fn execute(cli: Cli) -> anyhow::Result<ExitCode> {
    let mut out = Stdout::new();
    let code = match cli.command {
        Command::Validate {
            out: dir,
            reference,
            cases,
        } => {
            owned_folder::check_folder(&dir, owned_folder::REPORT_MARKER)?;
            let outputs = harness::run_named(&store(reference), &cases)?;
            let written = owned_folder::write_report(&dir, &report::render(&outputs))?;
            print_warnings(&written.warnings);
            for o in &outputs {
                for r in o.checks.iter().filter(|r| !r.status.as_expected()) {
                    say!(
                        "{}: {} / {}: ours {} vs reference {}; reproduce: `undex-daa run {}` or `cargo test {}`",
                        r.status.label(),
                        o.name,
                        r.check.name,
                        sig(r.check.computed, 6),
                        sig(r.check.reference, 6),
                        o.name,
                        o.name
                    );
                }
            }
            let total: usize = outputs.iter().map(|o| o.checks.len()).sum();
            let bad: usize = outputs
                .iter()
                .map(|o| o.checks.iter().filter(|r| !r.status.as_expected()).count())
                .sum();
            say!(
                "{total} checks in {} cases; {bad} not as expected; report written to {}",
                outputs.len(),
                written.folder.display()
            );
            if all_as_expected(&outputs) { 0 } else { 1 }
        }
        Command::List { checks, reference } => {
            if checks {
                for o in harness::run_all(&store(reference))? {
                    let line = format!("{} — {} ({} checks)\n", o.name, o.title, o.checks.len());
                    out.print(&line)?;
                    for r in &o.checks {
                        out.print(&format!("  {}\n", r.check.name))?;
                    }
                }
            } else {
                for c in harness::registry() {
                    out.print(&format!("{} — {}\n", c.name, c.title))?;
                }
            }
            0
        }
        Command::Run { case, reference } => {
            let c = harness::find(&case)?;
            let o = c.run_checked(&store(reference))?;
            out.print(&checks_table(&o))?;
            if all_as_expected(std::slice::from_ref(&o)) {
                0
            } else {
                1
            }
        }
        Command::Simulate {
            scenario,
            out: file,
        } => {
            simulate_command(&scenario, file, &mut out)?;
            0
        }
        Command::Bench {
            csv,
            out: dir,
            repeats,
        } => {
            if let Some(dir) = &dir {
                owned_folder::check_folder(dir, owned_folder::BENCH_MARKER)?;
            }
            let bar = progress_bar(undex_daa::bench::MEASUREMENTS as u64, "bench");
            let paper = undex_daa::paper::Paper::bundled()?;
            let results =
                undex_daa::bench::run(&paper, repeats, &|done| bar.set_position(done as u64))?;
            bar.finish_and_clear();
            let md = undex_daa::report::timing::timing_markdown(&results);
            if let Some(dir) = dir {
                let files = vec![
                    (PathBuf::from("TIMING.md"), md.clone().into_bytes()),
                    (
                        PathBuf::from("timing_work_precision.svg"),
                        undex_daa::report::timing::work_precision_svg(&results).into_bytes(),
                    ),
                ];
                let w =
                    owned_folder::write_folder(&dir, owned_folder::BENCH_MARKER, "bench", &files)?;
                say!("timing written to {}", w.folder.display());
            }
            if csv {
                let mut rows = results.table5.clone();
                rows.extend(results.work_precision.iter().cloned());
                out.print(&undex_daa::report::timing::to_csv(&rows))?;
            } else {
                out.print(&md)?;
            }
            0
        }
        Command::Sweep { scenario, out: dir } => {
            sweep_command(&scenario, &dir)?;
            0
        }
        Command::Modes { scenario, coupled } => {
            let s = Scenario::load(&scenario)?;
            print_warnings(&s.warnings());
            let (plate, modes) = s.plate_for_modes()?;
            s.check_setup_work(if coupled {
                SetupFor::ModesCoupled
            } else {
                SetupFor::Modes
            })?;
            let not_finite = |what: String| {
                anyhow::anyhow!(
                    "{}: {what} is not a finite positive number: the inputs are outside what double precision can represent for this model",
                    scenario.display()
                )
            };
            if coupled {
                let wet = undex_daa::model::wet_modes::coupled_wet_modes(plate, &s.fluid, modes)
                    .ok_or_else(|| not_finite("the total mass matrix".into()))?;
                if let Some(w) = wet
                    .iter()
                    .find(|w| !(w.frequency_hz.is_finite() && w.frequency_hz > 0.0))
                {
                    return Err(not_finite(format!("the wet frequency {}", w.frequency_hz)));
                }
                out.print(&undex_daa::export::to_string(
                    "mode,f_water_hz,dominant_m,dominant_n,participation",
                    wet.iter().enumerate().map(|(k, w)| {
                        vec![
                            (k + 1).to_string(),
                            sig(w.frequency_hz, 10),
                            w.dominant.m.to_string(),
                            w.dominant.n.to_string(),
                            sig(w.participation, 6),
                        ]
                    }),
                ))?;
            } else {
                let rows = mode_frequencies(plate, &s.fluid, modes);
                if let Some(r) = rows.iter().find(|r| {
                    ![
                        r.f_air_hz,
                        r.f_water_greenspon_hz,
                        r.f_water_improved_hz,
                        r.f_water_rayleigh_hz,
                    ]
                    .iter()
                    .all(|f| f.is_finite() && *f > 0.0)
                }) {
                    return Err(not_finite(format!(
                        "a frequency of mode ({},{}) ({} / {} / {} / {} Hz)",
                        r.mode.m,
                        r.mode.n,
                        r.f_air_hz,
                        r.f_water_greenspon_hz,
                        r.f_water_improved_hz,
                        r.f_water_rayleigh_hz
                    )));
                }
                out.print(&undex_daa::export::to_string(
                    "m,n,f_air_hz,f_water_greenspon_hz,f_water_improved_hz,f_water_rayleigh_hz",
                    rows.iter().map(|row| {
                        vec![
                            row.mode.m.to_string(),
                            row.mode.n.to_string(),
                            sig(row.f_air_hz, 10),
                            sig(row.f_water_greenspon_hz, 10),
                            sig(row.f_water_improved_hz, 10),
                            sig(row.f_water_rayleigh_hz, 10),
                        ]
                    }),
                ))?;
            }
            0
        }
    };
    out.finish()?;
    Ok(code)
}

/// `simulate`: rows are streamed to the file (through its temporary sibling) or to stdout as
/// they are computed; a summary and any warnings go to stderr.
fn simulate_command(
    scenario: &std::path::Path,
    file: Option<PathBuf>,
    out: &mut Stdout,
) -> anyhow::Result<()> {
    let s = Scenario::load(scenario)?;
    if s.fluid_model == undex_daa::scenario::FluidModel::Retarded {
        return retarded_command(&s, file, out);
    }
    let (wave, structure, solver) = s.simulation()?;
    s.check_setup_work(SetupFor::Run)?;
    print_warnings(&s.warnings());
    let system = undex_daa::model::daa1::ModalSystem::of_structure(s.fluid, wave, structure);
    let system = if s.baffle { system.baffled() } else { system };
    let named = |e: simulate::SimulationError| {
        anyhow::Error::new(e).context(scenario.display().to_string())
    };
    let checked = simulate::check_run(&system, &solver).map_err(named)?;
    let steps = checked.steps();
    // The paper's step rule, Sec. 2.1, for this case (on stderr: stdout is the CSV).
    let rule = system.paper_step_rule_s();
    say!(
        "{}: {} modes, {} steps of {} s with {}; the paper's rule Δt ≤ π/(200ω) = {} s for the fundamental mode{}",
        scenario.display(),
        system.modes.len(),
        steps,
        sig(solver.time_step_s, 4),
        solver.scheme.name(),
        sig(rule, 4),
        if solver.time_step_s <= rule {
            ""
        } else {
            " (this step exceeds it: stable, but coarser than the paper's accuracy rule)"
        }
    );
    let bar = progress_bar(steps, "simulate");
    let progress = |done: u64, _total: u64| bar.set_position(done);
    let control = RunControl {
        progress: Some(&progress),
        cancel: Some(undex_daa::files::interrupt::flag()),
        // The output-to-output stepping runs on one thread, so the core count (cgroup reads:
        // 50–80 µs of a 2–3 ms run here) is asked only for the step loops that use it.
        threads: if simulate::at_output_interval(&solver) {
            1
        } else {
            std::thread::available_parallelism().map_or(1, |n| n.get())
        },
    };
    let summary = match file {
        Some(path) => {
            let mut f = OutputFile::create(&path, Ownership::FirstLine(simulate::CSV_HEADER))?;
            let mut csv = CsvRows::numbers_after_header(&mut f, simulate::CSV_HEADER);
            let summary = checked
                .run(&[], control, |row, _| {
                    csv.numbers(&simulate::csv_numbers(row))
                })
                .map_err(named)?;
            csv.into_inner()
                .and_then(|w| w.flush())
                .with_context(|| format!("{}: cannot write", path.display()))?;
            let target = f.commit()?;
            say!("written to {}", target.display());
            summary
        }
        None => {
            let mut csv = CsvRows::numbers_with_header(out.writer()?, simulate::CSV_HEADER)
                .context("writing to standard output")?;
            let summary = checked
                .run(&[], control, |row, _| {
                    csv.numbers(&simulate::csv_numbers(row))
                })
                .map_err(named)?;
            csv.flush().context("writing to standard output")?;
            summary
        }
    };
    bar.finish_and_clear();
    for line in summary_lines(&s, &system, &solver, &summary) {
        say!("{line}");
    }
    Ok(())
}

/// Most steps of a `fluid.model = "retarded"` run: its history is kept in memory (the output
/// is written after the run), 40 bytes a step.
const MAX_RETARDED_STEPS: u64 = 2_000_000;
/// Most multiply–adds of a `fluid.model = "retarded"` run's convolution (about 10⁹ a second
/// on one core: a minute and a half).
const MAX_RETARDED_WORK: u64 = 100_000_000_000;

fn retarded_command(s: &Scenario, file: Option<PathBuf>, out: &mut Stdout) -> anyhow::Result<()> {
    let (wave, structure, solver) = s.retarded()?;
    print_warnings(&s.warnings());
    let steps = simulate::step_count(solver.time_step_s, solver.duration_s);
    if steps > MAX_RETARDED_STEPS {
        anyhow::bail!(
            "{}: solver.duration / solver.time_step = {steps} steps, more than the {MAX_RETARDED_STEPS} the exact acoustics keeps in memory: raise solver.time_step or shorten solver.duration",
            s.file.display()
        );
    }
    let system = structure.system(&s.fluid, solver.time_step_s);
    let work = system.work(steps);
    if work > MAX_RETARDED_WORK {
        anyhow::bail!(
            "{}: the exact acoustics would take {work:.3e} multiply–adds ({steps} steps × {} kernel points × {} mode pairs), more than {MAX_RETARDED_WORK:.0e}: lower structure.modes, raise solver.time_step or shorten solver.duration",
            s.file.display(),
            system.kernel.len(),
            system.probe.len().pow(2)
        );
    }
    let bar = progress_bar(steps, "exact acoustics");
    let history = system.response_with(&wave, steps as usize, solver.cavitation, &|done| {
        bar.set_position(done as u64)
    });
    bar.finish_and_clear();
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
            let mut f = OutputFile::create(&path, Ownership::FirstLine(simulate::CSV_HEADER))?;
            f.write_all(text.as_bytes())
                .with_context(|| format!("{}: cannot write", path.display()))?;
            let target = f.commit()?;
            say!("written to {}", target.display());
        }
        None => {
            out.print(&format!("{}\n", simulate::CSV_HEADER))?;
            out.print(&text)?;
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
        undex_daa::scenario::RetardedStructure::Rigid { size_m, .. } => format!(
            "the baffled rigid plate ({} m × {} m, plate average)",
            sig(size_m.0, 4),
            sig(size_m.1, 4)
        ),
        undex_daa::scenario::RetardedStructure::Plate {
            plate,
            modes_per_direction,
        } => format!(
            "the baffled plate ({} m × {} m, {} modes, centre)",
            sig(plate.length_x_m, 4),
            sig(plate.length_y_m, 4),
            modes_per_direction.pow(2)
        ),
    };
    say!(
        "{}: exact acoustics of {what} (retarded Rayleigh integral), {steps} steps of {} s",
        s.file.display(),
        sig(solver.time_step_s, 4)
    );
    say!(
        "peak |w| = {} m at t = {} s (over all {steps} time steps)",
        sig(w, 4),
        sig(t, 4)
    );
    if let Some(first) = history.iter().find(|x| x.cavitating) {
        say!(
            "cavitation first clamped the pressure at t = {} s",
            sig(first.t_s, 4)
        );
    }
    if w > 0.0 && t >= (steps as f64 - 0.5) * solver.time_step_s {
        say!("warning: {}", simulate::peak_at_end_warning(t));
    }
    if let undex_daa::scenario::RetardedStructure::Plate { plate, .. } = &structure {
        if let Some(w) = simulate::decay_warning(plate, wave.decay_time_s()) {
            say!("warning: {w}");
        }
        let ratio = w / plate.thickness_m();
        say!("w_max/h = {}", sig(ratio, 4));
        if ratio > undex_daa::model::plate::SMALL_DEFLECTION_LIMIT {
            say!(
                "warning: w_max/h = {} exceeds {}, the limit of the linear small-deflection theory (Sec. 5.1: results are valid only up to w_max/h ≤ 0.5; beyond it geometric nonlinearity, not modelled, takes over)",
                sig(ratio, 3),
                undex_daa::model::plate::SMALL_DEFLECTION_LIMIT
            );
        }
    }
    Ok(())
}

fn sweep_command(scenario: &std::path::Path, dir: &std::path::Path) -> anyhow::Result<()> {
    let s = Scenario::load(scenario)?;
    let (inputs, grid) = s.sweep_inputs()?;
    s.check_setup_work(SetupFor::Run)?;
    print_warnings(&s.warnings());
    owned_folder::check_folder(dir, owned_folder::SWEEP_MARKER)?;
    let (charges, standoffs) = (grid.charge_mass_kg.values(), grid.standoff_m.values());
    let total = charges.len() * standoffs.len();
    let threads = std::thread::available_parallelism().map_or(1, |n| n.get());
    let started = std::time::Instant::now();
    let bar = progress_bar(total as u64, "sweep");
    let points = undex_daa::sweep::run(&inputs, &grid, threads, &|done| {
        bar.set_position(done as u64)
    })
    .with_context(|| scenario.display().to_string())?;
    bar.finish_and_clear();
    let title = format!(
        "w_max/h of {} over TNT charge and standoff",
        scenario
            .file_stem()
            .map_or_else(|| "the plate".into(), |n| n.to_string_lossy().into_owned())
    );
    let files = vec![
        (
            PathBuf::from("sweep.csv"),
            undex_daa::sweep::to_csv(&points).into_bytes(),
        ),
        (
            PathBuf::from("sweep.svg"),
            undex_daa::report::sweep_map::sweep_svg(&points, &charges, &standoffs, &title)
                .into_bytes(),
        ),
    ];
    let w = owned_folder::write_folder(dir, owned_folder::SWEEP_MARKER, "sweep", &files)?;
    let count = |f: &dyn Fn(undex_daa::sweep::InvalidReason) -> bool| {
        points
            .iter()
            .filter(|p| p.invalid_reason.is_some_and(f))
            .count()
    };
    let invalid = count(&|_| true);
    let large = count(&|r| r.large_deflection());
    let cavitation = count(&|r| r.cavitation());
    say!(
        "{}: {total} points ({} charges × {} standoffs) on {threads} threads in {} s; {invalid} outside the model's validity ({large} with w_max/h > {}, {cavitation} with τ/T0 < {}, T0 = 1/(4 f0)); written to {}",
        scenario.display(),
        charges.len(),
        standoffs.len(),
        sig(started.elapsed().as_secs_f64(), 3),
        undex_daa::model::plate::SMALL_DEFLECTION_LIMIT,
        undex_daa::model::plate::MIN_DECAY_OVER_T0,
        w.folder.display()
    );
    Ok(())
}

/// The run's summary for stderr: peak deflection and its time, w_max/h for a plate, the TNT
/// load's P0, τ and ψ, and a warning where the result is outside the model's validity.
fn summary_lines(
    s: &Scenario,
    system: &undex_daa::model::daa1::ModalSystem,
    solver: &simulate::Solver,
    summary: &simulate::RunSummary,
) -> Vec<String> {
    use undex_daa::model::daa1::Structure;
    let over = format!("over all {} time steps", summary.steps);
    let mut lines = vec![format!(
        "peak |w| = {} m at t = {} s ({over})",
        sig(summary.peak_abs_deflection_m, 4),
        sig(summary.peak_time_s, 4),
    )];
    if let Some(t) = summary.first_cavitation_s {
        lines.push(format!(
            "cavitation first clamped the pressure at t = {} s",
            sig(t, 4)
        ));
    }
    if let Some(tnt) = s.tnt {
        let w = system.wave;
        lines.push(format!(
            "TNT {} kg at {} m (Eq. (2), Reid 1996): P0 = {} MPa, τ = {} s, ψ = ρw·cw·τ/ms = {}",
            sig(tnt.charge_mass_kg, 4),
            sig(tnt.standoff_m, 4),
            sig(w.peak_pressure_pa() / 1e6, 4),
            sig(-1.0 / w.exponent_per_s(), 4),
            sig(
                s.fluid
                    .fsi_parameter(-1.0 / w.exponent_per_s(), system.areal_mass_kg_per_m2),
                4
            )
        ));
    }
    match &s.structure {
        Some(Structure::Plate { plate, .. }) => {
            let ratio = summary.peak_abs_deflection_m / plate.thickness_m();
            lines.push(format!("w_max/h = {}", sig(ratio, 4)));
            if ratio > undex_daa::model::plate::SMALL_DEFLECTION_LIMIT {
                lines.push(format!(
                    "warning: w_max/h = {} exceeds {}, the limit of the linear small-deflection theory (Sec. 5.1: results are valid only up to w_max/h ≤ 0.5; beyond it geometric nonlinearity, not modelled, takes over)",
                    sig(ratio, 3),
                    undex_daa::model::plate::SMALL_DEFLECTION_LIMIT
                ));
            }
            if let Some(w) = simulate::decay_warning(plate, system.wave.decay_time_s()) {
                lines.push(format!("warning: {w}"));
            }
        }
        _ => lines.push("rigid plate: no thickness is given, so w_max/h is not computed".into()),
    }
    if summary.peak_at_end(solver) {
        lines.push(format!(
            "warning: {}",
            simulate::peak_at_end_warning(summary.peak_time_s)
        ));
    }
    lines
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bench_writes_no_file_unless_asked() {
        // Once `bench` wrote into the committed report/ by default and left git dirty.
        match Cli::try_parse_from(["undex-daa", "bench"]).unwrap().command {
            Command::Bench { out, .. } => assert_eq!(out, None),
            other => panic!("{other:?}"),
        }
        match Cli::try_parse_from(["undex-daa", "bench", "--out", "report"])
            .unwrap()
            .command
        {
            Command::Bench { out, .. } => assert_eq!(out, Some(PathBuf::from("report"))),
            other => panic!("{other:?}"),
        }
    }
}
