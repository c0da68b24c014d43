//! Command-line interface: `validate`, `list`, `run`, `modes`, `simulate`.

use crate::cases::{self, CaseOutput};
use crate::error::HarnessError;
use crate::numfmt::sig;
use crate::plate::mode_frequencies;
use crate::reference::ReferenceStore;
use crate::report;
use crate::scenario::Scenario;
use clap::{Parser, Subcommand};
use std::path::PathBuf;

const EXAMPLES: &str = "Examples:
  undex-daa validate                      run every paper case, write report/
  undex-daa validate --out /tmp/report    write the report elsewhere
  undex-daa list                          cases and their checks
  undex-daa run table3                    one case, its checks on stdout
  undex-daa modes examples/scenarios/steel_step.toml
  undex-daa simulate examples/scenarios/cfrp_exponential.toml --out cfrp.csv

Exit status: 0 every check met its expected outcome, 1 some did not, 2 usage or input error.";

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
        /// Report folder (replaced atomically).
        #[arg(long, default_value = "report")]
        out: PathBuf,
        /// Reference folder (default: ./reference, else the bundled one).
        #[arg(long)]
        reference: Option<PathBuf>,
    },
    /// List the cases and their checks.
    List {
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
        /// Write the CSV here (atomically) instead of stdout.
        #[arg(long)]
        out: Option<PathBuf>,
    },
    /// Time the schemes on the Table 5 workloads; write TIMING.md and its figure into --out.
    Bench {
        /// Print the CSV table (workload,scheme,time_step_s,...) instead of Markdown.
        #[arg(long)]
        csv: bool,
        /// Folder for TIMING.md and timing_work_precision.svg.
        #[arg(long, default_value = "report")]
        out: PathBuf,
        /// Repeats per timing (median and interquartile range are quoted).
        #[arg(long, default_value_t = 5)]
        repeats: usize,
    },
    /// In-air and in-water frequencies of the plate of a scenario file (CSV on stdout).
    Modes {
        /// Scenario TOML with a [structure] of kind "plate".
        scenario: PathBuf,
    },
}

/// Write to stdout; a closed pipe (`| head`) ends the output quietly instead of panicking.
macro_rules! out {
    ($($arg:tt)*) => {{
        use std::io::Write;
        let mut lock = std::io::stdout().lock();
        if let Err(e) = write!(lock, $($arg)*) {
            if e.kind() == std::io::ErrorKind::BrokenPipe {
                std::process::exit(0);
            }
        }
    }};
}

/// Outcome of a command: the exit code it asks for.
pub type ExitCode = i32;

fn store(reference: Option<PathBuf>) -> ReferenceStore {
    reference.map_or_else(ReferenceStore::bundled, ReferenceStore::new)
}

/// Run every registered case, independent cases in parallel on the available cores; the
/// `timing` case runs alone afterwards so its step-cost comparison is not disturbed. Outputs are
/// in registry order whatever the scheduling.
pub fn run_all(store: &ReferenceStore) -> Result<Vec<CaseOutput>, HarnessError> {
    let registry = cases::registry();
    let threads = std::thread::available_parallelism().map_or(1, |n| n.get());
    let next = std::sync::atomic::AtomicUsize::new(0);
    let parallel: Vec<usize> = (0..registry.len())
        .filter(|&i| registry[i].name != cases::timing::NAME)
        .collect();
    let mut results: Vec<Option<Result<CaseOutput, HarnessError>>> =
        (0..registry.len()).map(|_| None).collect();
    std::thread::scope(|scope| {
        let workers: Vec<_> = (0..threads.min(parallel.len()).max(1))
            .map(|_| {
                scope.spawn(|| {
                    let mut done = Vec::new();
                    loop {
                        let k = next.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
                        let Some(&i) = parallel.get(k) else { break };
                        done.push((i, (registry[i].run)(store)));
                    }
                    done
                })
            })
            .collect();
        for w in workers {
            for (i, r) in w.join().expect("a case panicked") {
                results[i] = Some(r);
            }
        }
    });
    for (i, case) in registry.iter().enumerate() {
        if results[i].is_none() {
            results[i] = Some((case.run)(store));
        }
    }
    results
        .into_iter()
        .map(|r| r.expect("every case ran"))
        .collect()
}

fn all_as_expected(outputs: &[CaseOutput]) -> bool {
    outputs
        .iter()
        .all(|o| o.checks.iter().all(|r| r.status.as_expected()))
}

fn print_checks(o: &CaseOutput) {
    out!("{}: {}\n", o.name, o.title);
    out!(
        "{:<70} {:>14} {:>14} {:>12}  status\n",
        "check",
        "reference",
        "ours",
        "allowance"
    );
    for r in &o.checks {
        out!(
            "{:<70} {:>14} {:>14} {:>12}  {}\n",
            r.check.name,
            sig(r.check.reference, 6),
            sig(r.check.computed, 6),
            sig(r.allowance, 3),
            r.status.label()
        );
    }
}

pub fn execute(cli: Cli) -> anyhow::Result<ExitCode> {
    match cli.command {
        Command::Validate { out, reference } => {
            let outputs = run_all(&store(reference))?;
            report::write_atomic(&out, &report::render(&outputs))?;
            let total: usize = outputs.iter().map(|o| o.checks.len()).sum();
            let bad: usize = outputs
                .iter()
                .map(|o| o.checks.iter().filter(|r| !r.status.as_expected()).count())
                .sum();
            eprintln!(
                "{total} checks in {} cases; {bad} not as expected; report written to {}",
                outputs.len(),
                out.display()
            );
            Ok(if all_as_expected(&outputs) { 0 } else { 1 })
        }
        Command::List { reference } => {
            let store = store(reference);
            for c in cases::registry() {
                let o = (c.run)(&store)?;
                out!("{} — {} ({} checks)\n", c.name, c.title, o.checks.len());
                for r in &o.checks {
                    out!("  {}\n", r.check.name);
                }
            }
            Ok(0)
        }
        Command::Run { case, reference } => {
            let c = cases::find(&case)?;
            let o = (c.run)(&store(reference))?;
            print_checks(&o);
            Ok(if all_as_expected(std::slice::from_ref(&o)) {
                0
            } else {
                1
            })
        }
        Command::Simulate { scenario, out } => {
            let s = Scenario::load(&scenario)?;
            let (wave, structure, solver) = s.simulation()?;
            let system = crate::simulate::system_for(s.fluid, wave, structure);
            // The paper's step rule, Sec. 2.1, for this case (on stderr: stdout is the CSV).
            let rule = system.paper_step_rule_s();
            eprintln!(
                "{}: {} modes; time_step = {} s; the paper's rule Δt ≤ π/(200ω) = {} s for the fundamental mode{}",
                scenario.display(),
                system.modes.len(),
                sig(solver.time_step_s, 4),
                sig(rule, 4),
                if solver.time_step_s <= rule {
                    ""
                } else {
                    " (this time step exceeds it)"
                }
            );
            let history = crate::simulate::simulate(&system, &solver, &[])
                .map_err(|e| anyhow::anyhow!("{}: {e}", scenario.display()))?;
            let csv = crate::simulate::to_csv(&history);
            match out {
                Some(path) => report::write_file_atomic(&path, csv.as_bytes())?,
                None => out!("{csv}"),
            }
            Ok(0)
        }
        Command::Bench { csv, out, repeats } => {
            let results = crate::bench::run(repeats);
            std::fs::create_dir_all(&out)
                .map_err(|e| anyhow::anyhow!("{}: cannot create: {e}", out.display()))?;
            let md = crate::bench::timing_markdown(&results);
            report::write_file_atomic(&out.join("TIMING.md"), md.as_bytes())?;
            report::write_file_atomic(
                &out.join("timing_work_precision.svg"),
                crate::bench::work_precision_svg(&results).as_bytes(),
            )?;
            if csv {
                let mut rows = results.table5.clone();
                rows.extend(results.work_precision.iter().cloned());
                out!("{}", crate::bench::to_csv(&rows));
            } else {
                out!("{md}");
            }
            Ok(0)
        }
        Command::Modes { scenario } => {
            let s = Scenario::load(&scenario)?;
            let (plate, modes) = s.plate_for_modes()?;
            out!("m,n,f_air_hz,f_water_greenspon_hz,f_water_improved_hz\n");
            for row in mode_frequencies(plate, &s.fluid, modes, &Default::default()) {
                out!(
                    "{},{},{},{},{}\n",
                    row.mode.m,
                    row.mode.n,
                    sig(row.f_air_hz, 10),
                    sig(row.f_water_greenspon_hz, 10),
                    sig(row.f_water_improved_hz, 10)
                );
            }
            Ok(0)
        }
    }
}
