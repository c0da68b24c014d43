//! Benches of the inner loops: 1000 steps of each scheme over the 144 modes of the thick CFRP
//! Table 5 workload, the blocked step loops `simulate` runs, a whole short run with output, the
//! 144-mode exact added-mass matrix, the exact-acoustics memory sum (blocked FFT against
//! direct), and the two-step's stage II against DAA1 on the same plate. `cargo bench` (optionally `cargo bench -- NAME` to run the benches whose name
//! contains NAME).
//!
//! A small harness of its own (no benchmarking crate: the gate's `cargo test` builds every
//! dev-dependency, and this is all it needs): each bench is run once to warm up, then repeated
//! until it has taken a second (at least 5, at most 1000 times); the median and the spread
//! (min–max) of one iteration are printed. The set-up of each iteration is not timed.
use std::hint::black_box;
use std::time::{Duration, Instant};
use undex_daa::schemes::Scheme;
use undex_daa::schemes::{ModalStates, Stepper};
use undex_daa::simulate::Solver;

/// The benches to run: the command line's first free argument filters by name.
struct Harness {
    filter: Option<String>,
}

impl Harness {
    fn from_args() -> Harness {
        // `cargo bench` passes `--bench`; anything else not starting with `-` is a filter.
        let filter = std::env::args().skip(1).find(|a| !a.starts_with('-'));
        Harness { filter }
    }

    /// Time `routine` on a fresh `setup()` each iteration.
    fn bench<S, T>(
        &self,
        name: &str,
        mut setup: impl FnMut() -> S,
        mut routine: impl FnMut(S) -> T,
    ) {
        if self
            .filter
            .as_ref()
            .is_some_and(|f| !name.contains(f.as_str()))
        {
            return;
        }
        black_box(routine(setup()));
        let mut times = Vec::new();
        let started = Instant::now();
        while times.len() < 5 || (started.elapsed() < Duration::from_secs(1) && times.len() < 1000)
        {
            let input = setup();
            let t = Instant::now();
            black_box(routine(input));
            times.push(t.elapsed().as_secs_f64());
        }
        times.sort_by(f64::total_cmp);
        let median = times[times.len() / 2];
        println!(
            "{name:<45} {:>12} per iteration (min {}, max {}, {} runs)",
            seconds(median),
            seconds(times[0]),
            seconds(times[times.len() - 1]),
            times.len()
        );
    }
}

fn seconds(s: f64) -> String {
    if s < 1e-3 {
        format!("{:.2} µs", s * 1e6)
    } else if s < 1.0 {
        format!("{:.3} ms", s * 1e3)
    } else {
        format!("{s:.3} s")
    }
}

fn steps(h: &Harness) {
    let paper = undex_daa::paper::Paper::bundled().unwrap();
    let sys = paper.table5_system(paper.table5_workload("thick_cfrp").unwrap());
    // 1000 steps (0.1 ms) from the initial state per iteration: RK4 is unstable at 0.1 µs and
    // would overflow over longer runs, and a long-decayed state would turn subnormal.
    for scheme in [Scheme::Nsfd, Scheme::Exact, Scheme::Rk4] {
        h.bench(
            &format!("{}_1000_steps_144_modes", scheme.name()),
            || (Stepper::new(scheme, &sys, 1e-7), ModalStates::initial(&sys)),
            |(mut stepper, mut st)| {
                for n in 0..1000 {
                    stepper.step(black_box(&sys), &mut st, n as f64 * 1e-7);
                }
                st
            },
        );
    }
    // The blocked loops `simulate` runs (src/schemes/blocked.rs): 1000 steps of all 144 modes,
    // output terms every 10 steps, on one thread.
    for scheme in [Scheme::Nsfd, Scheme::Exact] {
        let load = undex_daa::schemes::blocked::BlockLoad {
            pressure_pa: (0..=1000)
                .map(|n| sys.wave.pressure_pa(n as f64 * 1e-7))
                .collect(),
            rate_pa_per_s: (0..1000)
                .map(|n| undex_daa::schemes::Incident::at(&sys, n as f64 * 1e-7).rate_pa_per_s)
                .collect(),
        };
        let stepper = Stepper::new(scheme, &sys, 1e-7);
        let blocked = match &stepper {
            Stepper::Nsfd(s) => undex_daa::schemes::blocked::Blocked::from_nsfd(&sys, s),
            Stepper::Exact(s) => undex_daa::schemes::blocked::Blocked::from_exact(&sys, s),
            _ => unreachable!(),
        };
        h.bench(
            &format!("{}_blocked_1000_steps_144_modes", scheme.name()),
            || blocked.clone(),
            |mut blocked| {
                let out = blocked.advance(black_box(&load), 10, 10);
                (blocked, out)
            },
        );
    }
    let solver = Solver {
        scheme: Scheme::Nsfd,
        time_step_s: 1e-7,
        duration_s: 0.5e-3,
        cavitation: false,
        output_every: 10,
        exact_output_interval: true,
        tolerance: undex_daa::simulate::accuracy::DEFAULT_TOLERANCE,
        time_step_auto: false,
    };
    h.bench(
        "nsfd_run_0.5ms_144_modes",
        || (),
        |()| undex_daa::simulate::simulate(black_box(&sys), &solver, &[]).unwrap(),
    );
}

/// The exact added mass of the thick CFRP plate: the 144-mode matrix (issue 10's target: well
/// under a second). `modal_added_mass_on`, not `modal_added_mass`, which keeps what it computed.
fn added_mass(h: &Harness) {
    use undex_daa::model::fluid::Fluid;
    use undex_daa::model::fluid::rayleigh::{cells_for, modal_added_mass_on};
    use undex_daa::model::plate::basis::odd_modes;
    let paper = undex_daa::paper::Paper::bundled().unwrap();
    let plate = paper.cfrp_plate(
        undex_daa::paper::THICK_SIDE_M,
        undex_daa::model::readings::CfrpStacking::default(),
    );
    let modes = odd_modes(undex_daa::paper::CFRP_MODES_PER_DIRECTION);
    h.bench(
        "exact_added_mass_matrix_144_modes",
        || (),
        |()| {
            modal_added_mass_on(
                &Fluid::SEA_WATER,
                black_box(&plate.basis()),
                &modes,
                cells_for(&modes),
            )
        },
    );
}

/// The exact-acoustics memory sum of `daa1_accuracy`'s steel plate (9 modes, 0.1 µs, 10⁴
/// steps): the blocked FFT sum (the default) against the direct one (src/model/fluid/memory_sum.rs).
fn memory_sum(h: &Harness) {
    use undex_daa::model::fluid::Fluid;
    use undex_daa::model::fluid::memory_sum::Convolution;
    use undex_daa::model::fluid::retarded_plate::baffled_plate_system;
    use undex_daa::model::plate::basis::odd_modes;
    let paper = undex_daa::paper::Paper::bundled().unwrap();
    let plate = paper.steel_plate(undex_daa::paper::THICK_SIDE_M);
    let sys = baffled_plate_system(&Fluid::SEA_WATER, &plate, &odd_modes(3), 1e-7);
    let wave = undex_daa::paper::steel_step_wave();
    for (name, convolution) in [
        (
            "exact_acoustics_9_modes_10000_steps_blocked",
            Convolution::Blocked,
        ),
        (
            "exact_acoustics_9_modes_10000_steps_direct",
            Convolution::Direct,
        ),
    ] {
        h.bench(
            name,
            || (),
            |()| sys.response_using(&wave, 10_000, false, convolution, &|_| {}),
        );
    }
}

/// Issue 43's cost target: the two-step's stage II is no slower than DAA1 on the same plate.
/// The thick CFRP plate (144 modes, Greenspon) under Table 4 case 1's load, 5 ms at 0.1 µs with
/// the exact scheme stepping from output to output (every 100 steps), as `simulate` runs
/// `examples/scenarios/cfrp_sweep.toml`, once with DAA1 and once with `approach = "two_step"`.
fn two_step_against_daa1(h: &Harness) {
    use undex_daa::model::daa1::ModalSystem;
    use undex_daa::model::fluid::Fluid;
    use undex_daa::model::fluid::added_mass::AddedMassModel;
    use undex_daa::model::load::incident::IncidentWave;
    use undex_daa::model::two_step::{free_response, stage_one};
    let paper = undex_daa::paper::Paper::bundled().unwrap();
    let plate = paper.cfrp_plate(
        undex_daa::paper::THICK_SIDE_M,
        undex_daa::model::readings::CfrpStacking::default(),
    );
    let wave = IncidentWave::Exponential {
        peak_pressure_pa: 2.3e6,
        decay_time_s: 0.024e-3,
    };
    let daa1 = ModalSystem::plate(
        Fluid::SEA_WATER,
        wave,
        &plate,
        12,
        AddedMassModel::Greenspon,
    );
    let stage = stage_one(&Fluid::SEA_WATER, &wave, plate.areal_mass_kg_per_m2()).unwrap();
    let two = free_response(&daa1, &stage).unwrap();
    let solver = Solver {
        output_every: 100,
        ..undex_daa::simulate::solver(Scheme::Exact, 1e-7, 5e-3)
    };
    for (name, sys) in [
        ("daa1_exact_run_5ms_144_modes", &daa1),
        ("two_step_exact_run_5ms_144_modes", &two),
    ] {
        h.bench(
            name,
            || (),
            |()| undex_daa::simulate::simulate(black_box(sys), &solver, &[]).unwrap(),
        );
    }
}

/// Issue 46's membrane targets: one evaluation of the von Kármán restoring pressure g(W)
/// (src/model/membrane) on the thin CFRP plate of Table 5 at 36 and 144 modes (grids of 13² and
/// 25² points evaluated), at a deflection of every mode (W_k = 1 mm/(m·n)², no zero to skip),
/// and 1000 large-deflection steps at 1 µs from rest (the linear exact step and its two kicks,
/// which share one evaluation, the slope and the stiffening checks; the run's set-up included).
fn membrane(h: &Harness) {
    use undex_daa::model::daa1::ModalSystem;
    use undex_daa::model::fluid::Fluid;
    use undex_daa::model::fluid::added_mass::AddedMassModel;
    use undex_daa::model::membrane::InplaneEdges;
    let paper = undex_daa::paper::Paper::bundled().unwrap();
    let plate = paper.cfrp_plate(
        undex_daa::paper::THIN_SIDE_M,
        undex_daa::model::readings::CfrpStacking::default(),
    );
    for per_direction in [6, 12] {
        let sys = ModalSystem::plate(
            Fluid::SEA_WATER,
            undex_daa::paper::cfrp_exponential_wave(),
            &plate,
            per_direction,
            AddedMassModel::Greenspon,
        )
        .with_membrane(&plate, InplaneEdges::Immovable)
        .unwrap();
        let membrane = sys.membrane.clone().unwrap();
        let w: Vec<f64> = membrane
            .modes()
            .iter()
            .map(|k| 1e-3 / ((k.m * k.n) as f64).powi(2))
            .collect();
        let modes = per_direction * per_direction;
        let mut work = membrane.workspace();
        let mut g = vec![0.0; w.len()];
        h.bench(
            &format!("membrane_restoring_pressure_{modes}_modes"),
            || (),
            |()| membrane.restoring_pressure_into(black_box(&w), &mut work, &mut g),
        );
        let solver = undex_daa::simulate::solver(Scheme::Exact, 1e-6, 1e-3);
        h.bench(
            &format!("membrane_run_1000_steps_{modes}_modes"),
            || (),
            |()| undex_daa::simulate::simulate(black_box(&sys), &solver, &[]).unwrap(),
        );
    }
}

fn main() {
    let h = Harness::from_args();
    two_step_against_daa1(&h);
    membrane(&h);
    steps(&h);
    added_mass(&h);
    memory_sum(&h);
}
