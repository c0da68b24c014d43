//! `undex-daa bench`: cost per step and per mode-step of the three schemes on the Table 5
//! workloads, and a work-precision comparison (error against the independent eigen-decomposition
//! solution versus wall time). Timings depend on the machine: they go to `report/TIMING.md`,
//! never into the deterministic validation report.

use crate::error::InputError;
use crate::model::daa1::ModalSystem;
use crate::paper::{self, Paper, Table5Workload};
use crate::schemes::Scheme;
use crate::schemes::eigen::EigenSolution;
use crate::schemes::{ModalStates, Stepper, stability};
use crate::simulate::SimulationError;
use crate::simulate::Solver;
use crate::simulate::{History, simulate_with};
use std::time::Instant;

/// One timed configuration.
#[derive(Debug, Clone, PartialEq)]
pub struct TimingRow {
    pub workload: String,
    pub scheme: Scheme,
    pub time_step_s: f64,
    pub steps: u64,
    pub modes: usize,
    /// Median wall time over the repeats \[s\], and the interquartile range.
    pub wall_s: f64,
    pub wall_iqr_s: f64,
    /// The fastest repeat \[s\]: on a shared machine, the one least slowed by other work.
    pub wall_fastest_s: f64,
    pub repeats: usize,
    pub ns_per_mode_step: f64,
    /// Max |w − w_ref| over the centre history / max |w_ref| (∞ if the run blew up).
    pub max_rel_err: f64,
    /// |peak − peak_ref| / peak_ref, peaks refined by a parabola through the discrete maximum.
    pub peak_rel_err: f64,
    /// The duration simulated (shorter than the workload's for runs that would take minutes).
    pub duration_s: f64,
    /// Spectral radius of one step when the scheme is unstable at this step (then only the step
    /// loop is timed and no error is measured: the output would be meaningless).
    pub unstable_spectral_radius: Option<f64>,
    /// Threads the run used.
    pub threads: usize,
    /// "every step", or "output interval" when the exact scheme stepped from output to output
    /// (then `ns_per_mode_step` is the wall time over the Δt grid's mode-steps).
    pub stepping: &'static str,
}

impl TimingRow {
    /// [`TimingRow::ns_per_mode_step`] of the fastest repeat.
    pub fn ns_per_mode_step_fastest(&self) -> f64 {
        self.wall_fastest_s * 1e9 / (self.steps as f64 * self.modes as f64)
    }
}

/// The peak of the centre deflection, refined by a parabola through the discrete maximum.
pub fn refined_peak(h: &History) -> f64 {
    let s = &h.samples;
    let (i, _) = s
        .iter()
        .enumerate()
        .fold((0, f64::NEG_INFINITY), |(bi, bw), (i, x)| {
            if x.w_m > bw { (i, x.w_m) } else { (bi, bw) }
        });
    if i == 0 || i + 1 >= s.len() {
        return s[i].w_m;
    }
    let (a, b, c) = (s[i - 1].w_m, s[i].w_m, s[i + 1].w_m);
    let den = a - 2.0 * b + c;
    if den == 0.0 {
        b
    } else {
        b - 0.125 * (c - a) * (c - a) / den
    }
}

/// The exact peak of the reference solution (golden-section search around the sampled maximum).
pub fn reference_peak(eig: &EigenSolution, duration_s: f64) -> f64 {
    let n = 20_000;
    let (mut best_t, mut best) = (0.0, f64::NEG_INFINITY);
    for k in 0..=n {
        let t = duration_s * k as f64 / n as f64;
        let w = eig.deflection_m(t);
        if w > best {
            best = w;
            best_t = t;
        }
    }
    let (mut lo, mut hi) = (
        best_t - duration_s / n as f64,
        best_t + duration_s / n as f64,
    );
    let g = 0.5 * (5f64.sqrt() - 1.0);
    for _ in 0..80 {
        let (x1, x2) = (hi - g * (hi - lo), lo + g * (hi - lo));
        if eig.deflection_m(x1) > eig.deflection_m(x2) {
            hi = x2;
        } else {
            lo = x1;
        }
    }
    eig.deflection_m(0.5 * (lo + hi)).max(best)
}

/// Output interval of the bench runs: 1 µs (the histories' resolution), or every step when the
/// step is longer.
pub const OUTPUT_INTERVAL_S: f64 = 1e-6;

pub fn output_every(time_step_s: f64) -> u64 {
    ((OUTPUT_INTERVAL_S / time_step_s).round() as u64).max(1)
}

/// Wall times of the bare step loop, for a scheme that is unstable at this step (its cost per
/// step is still a fact worth timing; its output is not a result and is discarded).
fn time_unstable_steps(
    system: &ModalSystem,
    solver: &Solver,
    repeats: usize,
) -> Result<Vec<f64>, SimulationError> {
    let steps = crate::simulate::step_count(solver.time_step_s, solver.duration_s);
    (0..repeats.max(1))
        .map(|_| {
            let mut stepper = Stepper::new(solver.scheme, system, solver.time_step_s);
            let mut st = ModalStates::initial(system);
            let t0 = Instant::now();
            for n in 0..steps {
                stepper.step(system, &mut st, n as f64 * solver.time_step_s);
                if n % 4096 == 4095 && crate::files::interrupt::requested() {
                    return Err(SimulationError::Interrupted {
                        t_s: n as f64 * solver.time_step_s,
                    });
                }
            }
            std::hint::black_box(&st);
            Ok(t0.elapsed().as_secs_f64())
        })
        .collect()
}

fn time_runs(
    system: &ModalSystem,
    solver: &Solver,
    repeats: usize,
    threads: usize,
) -> Result<(History, Vec<f64>), SimulationError> {
    let mut walls = Vec::with_capacity(repeats);
    let mut last = None;
    let control = crate::simulate::RunControl {
        threads,
        cancel: Some(crate::files::interrupt::flag()),
        ..Default::default()
    };
    for _ in 0..repeats.max(1) {
        let t0 = Instant::now();
        // Checked stable before; an interrupt (Ctrl-C) ends the bench with an error.
        let h = simulate_with(system, solver, &[], control)?;
        walls.push(t0.elapsed().as_secs_f64());
        last = Some(h);
    }
    Ok((last.expect("at least one run"), walls))
}

/// The problem a timing runs and the reference it is measured against.
#[derive(Debug, Clone, Copy)]
pub struct Problem<'a> {
    pub workload: &'a Table5Workload,
    pub system: &'a ModalSystem,
    /// The eigen-decomposition solution of `system`.
    pub eigen: &'a EigenSolution,
    /// The reference peak deflection over the run \[m\].
    pub reference_peak_m: f64,
}

/// Which outputs a timed run writes, and so how it is stepped.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Outputs {
    /// Every step (the work-precision runs: the error on every sample).
    EveryStep,
    /// One every [`output_every`] steps, the Δt step loop itself timed.
    Sparse,
    /// One every [`output_every`] steps, the exact scheme stepping from output to output as
    /// `simulate` runs it.
    SparseAtOutputInterval,
}

/// One timed configuration.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Configuration {
    pub scheme: Scheme,
    pub time_step_s: f64,
    pub duration_s: f64,
    /// Runs timed (the median and interquartile range are quoted).
    pub repeats: usize,
    pub outputs: Outputs,
    pub threads: usize,
}

/// Time one configuration and measure its error against the eigen-decomposition solution.
pub fn measure(problem: &Problem, c: Configuration) -> Result<TimingRow, SimulationError> {
    let Problem {
        workload,
        system,
        eigen: eig,
        reference_peak_m: ref_peak,
    } = *problem;
    let Configuration {
        scheme,
        time_step_s,
        duration_s,
        repeats,
        outputs,
        threads,
    } = c;
    let solver = Solver {
        exact_output_interval: outputs == Outputs::SparseAtOutputInterval,
        tolerance: crate::simulate::accuracy::DEFAULT_TOLERANCE,
        time_step_auto: false,
        scheme,
        time_step_s,
        duration_s,
        cavitation: false,
        output_every: if outputs == Outputs::EveryStep {
            1
        } else {
            output_every(time_step_s)
        },
    };
    let unstable = stability::check(scheme, system, time_step_s).err();
    let (h, walls) = match unstable {
        Some(_) => (None, time_unstable_steps(system, &solver, repeats)?),
        None => {
            let (h, w) = time_runs(system, &solver, repeats, threads)?;
            (Some(h), w)
        }
    };
    let wall = median(&walls);
    let iqr = if walls.len() >= 4 {
        interquartile_range(&walls)
    } else {
        0.0
    };
    let steps = crate::simulate::step_count(time_step_s, duration_s);
    let row = TimingRow {
        workload: workload.name.clone(),
        scheme,
        time_step_s,
        steps,
        modes: system.modes.len(),
        wall_s: wall,
        wall_iqr_s: iqr,
        wall_fastest_s: walls.iter().copied().fold(f64::INFINITY, f64::min),
        repeats: walls.len(),
        ns_per_mode_step: wall * 1e9 / (steps as f64 * system.modes.len() as f64),
        max_rel_err: f64::INFINITY,
        peak_rel_err: f64::INFINITY,
        duration_s,
        unstable_spectral_radius: unstable.map(|u| u.spectral_radius),
        threads,
        stepping: if crate::simulate::at_output_interval(&solver) {
            "output interval"
        } else {
            "every step"
        },
    };
    let Some(h) = h else {
        return Ok(row);
    };
    // The history error on at most ~5000 evenly spaced samples (the reference is costly).
    let stride = (h.samples.len() / 5000).max(1);
    let scale = h
        .samples
        .iter()
        .step_by(stride)
        .map(|s| eig.deflection_m(s.t_s).abs())
        .fold(0.0, f64::max);
    let max_err = h
        .samples
        .iter()
        .step_by(stride)
        .map(|s| {
            if s.w_m.is_finite() {
                (s.w_m - eig.deflection_m(s.t_s)).abs()
            } else {
                f64::INFINITY
            }
        })
        .fold(0.0, f64::max)
        / scale;
    let peak = refined_peak(&h);
    Ok(TimingRow {
        max_rel_err: if max_err.is_finite() {
            max_err
        } else {
            f64::INFINITY
        },
        peak_rel_err: if peak.is_finite() {
            ((peak - ref_peak) / ref_peak).abs()
        } else {
            f64::INFINITY
        },
        ..row
    })
}

/// The median wall time \[s\] of `repeats` (at least one) calls of `f`.
fn median_wall_s(repeats: usize, f: &mut dyn FnMut()) -> f64 {
    let times: Vec<f64> = (0..repeats.max(1))
        .map(|_| {
            let t = Instant::now();
            f();
            t.elapsed().as_secs_f64()
        })
        .collect();
    median(&times)
}

/// One timed part of a workload: a step of the exact added mass (issue 10) on the thick CFRP
/// plate's 144 modes, or of large deflection (issue 46) on the thin one's.
#[derive(Debug, Clone, PartialEq)]
pub struct PartTiming {
    pub what: &'static str,
    /// Median wall time \[s\].
    pub wall_s: f64,
}

/// The exact added mass of the thick CFRP plate (144 modes): the modal matrix, the coupled wet
/// modes, and the coupled integrator's matrix exponential at Δt = 1 µs with its cost per step.
fn time_exact_added_mass(paper: &Paper, repeats: usize) -> Vec<PartTiming> {
    use crate::model::fluid::added_mass::AddedMassModel;
    use crate::model::fluid::rayleigh::modal_added_mass;
    use crate::model::fluid::wet_modes::wet_modes_with;
    use crate::model::plate::basis::odd_modes;
    let plate = paper.cfrp_plate(
        paper::THICK_SIDE_M,
        crate::model::readings::CfrpStacking::default(),
    );
    let fluid = crate::model::fluid::Fluid::SEA_WATER;
    let modes = odd_modes(paper::CFRP_MODES_PER_DIRECTION);
    let median = |f: &mut dyn FnMut()| median_wall_s(repeats, f);
    let exact = modal_added_mass(&fluid, &plate.basis(), &modes);
    let matrix_s = median(&mut || {
        // Not `modal_added_mass`, which keeps the matrices it computed.
        std::hint::black_box(crate::model::fluid::rayleigh::modal_added_mass_on(
            &fluid,
            &plate.basis(),
            &modes,
            crate::model::fluid::rayleigh::cells_for(&modes),
        ));
    });
    let wet_s = median(&mut || {
        std::hint::black_box(wet_modes_with(&plate, &exact));
    });
    let system = ModalSystem::plate_with_exact_added_mass(
        fluid,
        paper::cfrp_exponential_wave(),
        &plate,
        AddedMassModel::RayleighCoupled,
        &exact,
    );
    let dt = 1e-6;
    let setup_s = median(&mut || {
        std::hint::black_box(Stepper::new(Scheme::Exact, &system, dt));
    });
    let steps = 2000;
    let step_s = median(&mut || {
        let mut stepper = Stepper::new(Scheme::Exact, &system, dt);
        let mut st = ModalStates::initial(&system);
        for n in 0..steps {
            stepper.step(&system, &mut st, n as f64 * dt);
        }
        std::hint::black_box(st);
    }) - setup_s;
    vec![
        PartTiming {
            what: "modal added-mass matrix, 144 modes (three grids, Richardson)",
            wall_s: matrix_s,
        },
        PartTiming {
            what: "coupled wet modes, 144 modes (generalized symmetric eigenproblem)",
            wall_s: wet_s,
        },
        PartTiming {
            what: "coupled exact integrator: matrix exponential, 433 × 433, Δt = 1 µs",
            wall_s: setup_s,
        },
        PartTiming {
            what: "coupled exact integrator: one step (dense 432 × 433 product)",
            wall_s: step_s / steps as f64,
        },
    ]
}

/// Large deflection (issue 46) on the thin CFRP plate of Table 5 (144 modes, immovable edges,
/// the Table 5 load for 8 ms): one evaluation of the membrane's restoring pressure (at the state
/// of the run's peak), one step at Δt = 1 µs (the linear exact step, the kicks, the slope and
/// stiffening checks, no output), and the whole `time_step = "auto"` choice with its run.
fn time_large_deflection(paper: &Paper, repeats: usize) -> Result<Vec<PartTiming>, BenchError> {
    use crate::model::membrane::InplaneEdges;
    let plate = paper.cfrp_plate(
        paper::THIN_SIDE_M,
        crate::model::readings::CfrpStacking::default(),
    );
    let w = paper.table5_workload("thin_cfrp")?;
    let system = paper
        .table5_system(w)
        .with_membrane(&plate, InplaneEdges::Immovable)
        .map_err(SimulationError::from)?;
    let membrane = system.membrane.clone().expect("just built");
    let median = |f: &mut dyn FnMut()| median_wall_s(repeats, f);
    // The state of the peak, from a run to it.
    let mut stepper = Stepper::new(Scheme::Exact, &system, 1e-6);
    let mut st = ModalStates::initial(&system);
    for n in 0..2458 {
        stepper.step(&system, &mut st, n as f64 * 1e-6);
    }
    let mut work = membrane.workspace();
    let mut g = vec![0.0; st.w_m.len()];
    let evaluations = 200;
    let evaluation_s = median(&mut || {
        for _ in 0..evaluations {
            membrane.restoring_pressure_into(std::hint::black_box(&st.w_m), &mut work, &mut g);
        }
    }) / evaluations as f64;
    let steps = 1000;
    let step_s = median(&mut || {
        let mut stepper = Stepper::new(Scheme::Exact, &system, 1e-6);
        let mut st = st.clone();
        for n in 0..steps {
            stepper.step(&system, &mut st, n as f64 * 1e-6);
        }
        std::hint::black_box(st);
    }) / steps as f64;
    let template = Solver {
        time_step_s: w.termination_s / 1000.0,
        time_step_auto: true,
        ..crate::simulate::solver(Scheme::Exact, 1e-6, w.termination_s)
    };
    let mut chosen = None;
    let auto_s = median(&mut || {
        let choice = crate::simulate::auto_step::choose(&system, &template, |s| {
            crate::simulate::auto_step::peak_deflection(&system, s, None)
        })
        .expect("the thin CFRP plate has a step within 1 %");
        let solver = choice.solver(&template);
        std::hint::black_box(crate::simulate::simulate(&system, &solver, &[]).expect("runs"));
        chosen = Some(choice);
    });
    let chosen = chosen.expect("timed at least once");
    let auto_what: &'static str = Box::leak(
        format!(
            "thin CFRP, 8 ms, time_step = \"auto\": the choice ({} runs, Δt = {} s) and the run with output every 8 µs",
            chosen.runs,
            crate::numfmt::sig(chosen.time_step_s, 3)
        )
        .into_boxed_str(),
    );
    Ok(vec![
        PartTiming {
            what: "membrane restoring pressure g(W), 144 modes (25 × 25 grid points evaluated)",
            wall_s: evaluation_s,
        },
        PartTiming {
            what: "one large-deflection step at Δt = 1 µs, 144 modes (linear exact step, kicks, slope and stiffening checks)",
            wall_s: step_s,
        },
        PartTiming {
            what: auto_what,
            wall_s: auto_s,
        },
    ])
}

/// Everything `bench` measures.
#[derive(Debug, Clone)]
pub struct BenchResults {
    /// Table 5 workloads at Δt = 0.1 µs.
    pub table5: Vec<TimingRow>,
    /// Work-precision runs on the thick plate up to 0.5 ms (past the peak at 0.33 ms).
    /// Output at every step, so the peak is resolved at the scheme's own step.
    pub work_precision: Vec<TimingRow>,
    /// The exact added mass of the thick CFRP plate.
    pub added_mass: Vec<PartTiming>,
    /// Large deflection on the thin CFRP plate ([`time_large_deflection`]).
    pub large_deflection: Vec<PartTiming>,
    /// The machine's CPU ([`cpu_name`]).
    pub cpu: String,
    /// The clock the timings ran at \[Hz\], measured after them ([`effective_clock_hz`]);
    /// None off x86-64.
    pub clock_hz: Option<f64>,
    /// The workloads of Table 5 with the paper's own times.
    pub workloads: Vec<Table5Workload>,
}

/// RK4's largest stable step on these workloads is set by the stiffest mode,
/// Δt ≲ 2.8/(Df + ρc/ms) ≈ 0.2 ns; RK4 at the paper's step is timed over this many steps only.
pub const RK4_UNSTABLE_STEPS: u64 = 2000;
pub const WORK_PRECISION_DURATION_S: f64 = 0.5e-3;

/// The CPU's model name (Linux: `/proc/cpuinfo`), for the timing report.
pub fn cpu_name() -> String {
    std::fs::read_to_string("/proc/cpuinfo")
        .ok()
        .and_then(|t| {
            t.lines()
                .find(|l| l.starts_with("model name"))
                .and_then(|l| l.split_once(':'))
                .map(|(_, v)| v.trim().to_string())
        })
        .unwrap_or_else(|| "unknown CPU".into())
}

/// The clock one core runs at now \[Hz\], as this process sees it: the fastest of a few timings
/// of a chain of 10⁷ dependent register adds, of which an x86-64 core completes one per cycle. On a
/// shared machine it also shows time lost to other work, as the timings do; None off x86-64.
pub fn effective_clock_hz() -> Option<f64> {
    #[cfg(target_arch = "x86_64")]
    {
        let chain = || {
            let mut x: u64 = 0;
            let one = std::hint::black_box(1u64);
            for _ in 0..10_000 {
                // SAFETY: register arithmetic only: no memory, stack or flags the compiler
                // relies on.
                unsafe {
                    std::arch::asm!(".rept 1000", "add {x}, {one}", ".endr", x = inout(reg) x, one = in(reg) one, options(nomem, nostack));
                }
            }
            std::hint::black_box(x)
        };
        let fastest = (0..5)
            .map(|_| {
                let t = Instant::now();
                chain();
                t.elapsed().as_secs_f64()
            })
            .fold(f64::INFINITY, f64::min);
        Some(1e7 / fastest)
    }
    #[cfg(not(target_arch = "x86_64"))]
    {
        None
    }
}

/// Why `bench` stopped: its inputs, or a run that was stopped (an interrupt).
#[derive(Debug, thiserror::Error)]
pub enum BenchError {
    #[error(transparent)]
    Input(#[from] InputError),
    #[error(transparent)]
    Run(#[from] SimulationError),
}

/// Timings in all: 4 per Table 5 workload, 13 work-precision runs, the exact added mass and
/// large deflection.
pub const MEASUREMENTS: usize = 2 * 4 + 13 + 1 + 1;

/// Run every timing; `progress(done)` is called after each of the [`MEASUREMENTS`].
pub fn run(
    paper: &Paper,
    repeats: usize,
    progress: &dyn Fn(usize),
) -> Result<BenchResults, BenchError> {
    let done = std::cell::Cell::new(0);
    let tick = || {
        done.set(done.get() + 1);
        progress(done.get());
    };
    let mut table5 = Vec::new();
    for w in &paper.table5 {
        let sys = paper.table5_system(w);
        let eig = EigenSolution::new(&sys).expect("non-degenerate");
        let peak = reference_peak(&eig, w.termination_s);
        let problem = Problem {
            workload: w,
            system: &sys,
            eigen: &eig,
            reference_peak_m: peak,
        };
        // One thread, then all of them when there are several (the blocked loops split the
        // mode groups between threads).
        let all = std::thread::available_parallelism().map_or(1, |n| n.get());
        for scheme in [Scheme::Nsfd, Scheme::Exact] {
            for threads in std::iter::once(1).chain((all > 1).then_some(all)) {
                table5.push(measure(
                    &problem,
                    Configuration {
                        scheme,
                        time_step_s: paper::TIME_STEP_S,
                        duration_s: w.termination_s,
                        repeats,
                        outputs: Outputs::Sparse,
                        threads,
                    },
                )?);
            }
            tick();
        }
        // The exact scheme as `simulate` runs it: from output to output (every 1 µs).
        table5.push(measure(
            &problem,
            Configuration {
                scheme: Scheme::Exact,
                time_step_s: paper::TIME_STEP_S,
                duration_s: w.termination_s,
                repeats,
                outputs: Outputs::SparseAtOutputInterval,
                threads: 1,
            },
        )?);
        tick();
        let short = RK4_UNSTABLE_STEPS as f64 * paper::TIME_STEP_S;
        table5.push(measure(
            &problem,
            Configuration {
                scheme: Scheme::Rk4,
                time_step_s: paper::TIME_STEP_S,
                duration_s: short,
                repeats,
                outputs: Outputs::Sparse,
                threads: 1,
            },
        )?);
        tick();
    }
    // The work-precision sweep runs on the thick plate (past its peak at 0.33 ms).
    let w = paper.table5_workload("thick_cfrp")?;
    let sys = paper.table5_system(w);
    let eig = EigenSolution::new(&sys).expect("non-degenerate");
    let peak = reference_peak(&eig, WORK_PRECISION_DURATION_S);
    let problem = Problem {
        workload: w,
        system: &sys,
        eigen: &eig,
        reference_peak_m: peak,
    };
    let mut wp = Vec::new();
    for dt in [8e-7, 4e-7, 2e-7, 1e-7, 5e-8, 2.5e-8] {
        wp.push(measure(
            &problem,
            Configuration {
                scheme: Scheme::Nsfd,
                time_step_s: dt,
                duration_s: WORK_PRECISION_DURATION_S,
                repeats,
                outputs: Outputs::EveryStep,
                threads: 1,
            },
        )?);
        tick();
    }
    for dt in [2e-6, 1e-6, 5e-7, 2e-7, 1e-7] {
        wp.push(measure(
            &problem,
            Configuration {
                scheme: Scheme::Exact,
                time_step_s: dt,
                duration_s: WORK_PRECISION_DURATION_S,
                repeats,
                outputs: Outputs::EveryStep,
                threads: 1,
            },
        )?);
        tick();
    }
    for dt in [2e-10, 1e-10] {
        wp.push(measure(
            &problem,
            Configuration {
                scheme: Scheme::Rk4,
                time_step_s: dt,
                duration_s: WORK_PRECISION_DURATION_S,
                repeats: 1,
                outputs: Outputs::EveryStep,
                threads: 1,
            },
        )?);
        tick();
    }
    let added_mass = time_exact_added_mass(paper, repeats);
    tick();
    let large_deflection = time_large_deflection(paper, repeats)?;
    tick();
    Ok(BenchResults {
        table5,
        work_precision: wp,
        added_mass,
        large_deflection,
        cpu: cpu_name(),
        clock_hz: effective_clock_hz(),
        workloads: paper.table5.clone(),
    })
}

/// The median of repeated timings (the mean of the two middle values for an even count); NaN
/// for none.
pub fn median(values: &[f64]) -> f64 {
    let sorted = sorted(values);
    let n = sorted.len();
    match n {
        0 => f64::NAN,
        _ if n % 2 == 1 => sorted[n / 2],
        _ => (sorted[n / 2 - 1] + sorted[n / 2]) / 2.0,
    }
}

/// The interquartile range Q(0.75) − Q(0.25), with the quantile of Hyndman & Fan's
/// definition 8 (median-unbiased: h = (n + 1/3)·τ + 1/3, linear between order statistics,
/// clamped to the extremes), the one `statrs` used here before.
pub fn interquartile_range(values: &[f64]) -> f64 {
    let sorted = sorted(values);
    quantile(&sorted, 0.75) - quantile(&sorted, 0.25)
}

fn sorted(values: &[f64]) -> Vec<f64> {
    let mut v = values.to_vec();
    v.sort_by(f64::total_cmp);
    v
}

/// Quantile τ of sorted values (definition 8 of Hyndman & Fan 1996).
fn quantile(sorted: &[f64], tau: f64) -> f64 {
    let n = sorted.len();
    if n == 0 {
        return f64::NAN;
    }
    let h = (n as f64 + 1.0 / 3.0) * tau + 1.0 / 3.0;
    let k = h.floor() as usize;
    if k == 0 {
        return sorted[0];
    }
    if k >= n {
        return sorted[n - 1];
    }
    sorted[k - 1] + (h - k as f64) * (sorted[k] - sorted[k - 1])
}

#[cfg(test)]
mod tests;
