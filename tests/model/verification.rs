//! Verification of the three time schemes against exact solutions (not the paper):
//! the exact exponential integrator against the independent eigen-decomposition solution,
//! the measured convergence orders of NSFD and RK4, linearity in P0, energy conservation, the
//! one-mode plate against its rigid-plate analogue, the paper's step rules, and cavitation.
use undex_daa::model::daa1::ModalSystem;
use undex_daa::model::fluid::Fluid;
use undex_daa::model::fluid::added_mass::AddedMassModel;
use undex_daa::model::load::incident::IncidentWave;
use undex_daa::model::readings::CfrpStacking;
use undex_daa::paper::{self, Paper};
use undex_daa::schemes::Scheme;
use undex_daa::schemes::eigen::EigenSolution;
use undex_daa::schemes::plan::Refusal;
use undex_daa::schemes::{ModalStates, Stepper, stability};
use undex_daa::simulate::{History, SimulationError, simulate, solver};

/// The rigid plate of Sec. 3.1 on its gated spring reading.
fn rigid_system() -> ModalSystem {
    paper::rigid_plate_system(paper::rigid_plate_spring_readings()[0].1)
}

fn paper_inputs() -> Paper {
    Paper::bundled().unwrap()
}

fn steel_step(modes: u32) -> ModalSystem {
    ModalSystem::plate(
        Fluid::SEA_WATER,
        paper::steel_step_wave(),
        &paper_inputs().steel_plate(paper::THICK_SIDE_M),
        modes,
        AddedMassModel::Greenspon,
    )
}

fn cfrp(modes: u32, added_mass: AddedMassModel) -> ModalSystem {
    ModalSystem::plate(
        Fluid::SEA_WATER,
        paper::cfrp_exponential_wave(),
        &paper_inputs().cfrp_plate(paper::THICK_SIDE_M, CfrpStacking::default()),
        modes,
        added_mass,
    )
}

/// Max |w − w_ref| over the history, relative to max |w_ref|.
fn max_rel_error(h: &History, reference: impl Fn(f64) -> f64) -> f64 {
    let scale = h
        .samples
        .iter()
        .map(|s| reference(s.t_s).abs())
        .fold(0.0, f64::max);
    h.samples
        .iter()
        .map(|s| (s.w_m - reference(s.t_s)).abs())
        .fold(0.0, f64::max)
        / scale
}

fn run(system: &ModalSystem, scheme: Scheme, dt: f64, duration: f64) -> History {
    simulate(system, &solver(scheme, dt, duration), &[]).unwrap()
}

#[test]
fn exact_scheme_agrees_with_eigen_decomposition_on_all_three_paper_cases() {
    // Tolerance 1e-11 relative: both are exact; the residual is rounding accumulated over the
    // steps. With e^{MΔt} computed on the balanced matrix it measured 6.8e-13 (rigid plate),
    // 3.0e-13 (steel) and 2.8e-13 (CFRP) at Δt = 0.1 µs; with the plain exponential it was
    // 1.0e-10, 5.3e-11 and 1.7e-11, which this bound rejects.
    let tol_rel = 1e-11;
    for (name, system, dt, duration) in [
        ("rigid plate", rigid_system(), 1e-7, 4e-3),
        ("steel step, 36 modes", steel_step(6), 1e-7, 1e-3),
        (
            "CFRP exponential, 144 modes",
            cfrp(12, AddedMassModel::Greenspon),
            1e-7,
            1e-3,
        ),
    ] {
        let eig = EigenSolution::new(&system).expect("non-degenerate modes");
        let err = max_rel_error(&run(&system, Scheme::Exact, dt, duration), |t| {
            eig.deflection_m(t)
        });
        assert!(
            err < tol_rel,
            "{name}: exact vs eigen-decomposition {err:e}"
        );
    }
}

/// Structural damping (`structure.damping_ratio`, beyond the paper): the exact scheme against
/// the eigen-decomposition solution with the damping term (which shares no step or matrix
/// exponential with it) on the paper's steel plate in water, isolated and baffled; stepping
/// from output to output equals stepping every Δt; the output acceleration is the derivative of
/// the output velocity (it carries −2ζω·V); a step load's late-time deflection in air is the
/// static one, reached sooner than undamped; and the integrators without a damping term refuse
/// it naming the field (the large-deflection splitting, whose linear part is the per-mode exact
/// step, runs it: `tests/model/large_deflection.rs`).
#[test]
fn structural_damping_is_exact_and_refused_where_it_is_not_integrated() {
    use undex_daa::simulate::{RunControl, run as run_streamed};
    let damped_plate = paper_inputs()
        .steel_plate(paper::THICK_SIDE_M)
        .with_structural_damping(0.05);
    let wave = paper::steel_step_wave();
    let damped =
        |fluid: Fluid| ModalSystem::plate(fluid, wave, &damped_plate, 6, AddedMassModel::Greenspon);
    let water = damped(Fluid::SEA_WATER);
    assert!(water.structurally_damped());
    assert!((water.structural_damping_ratio() - 0.05).abs() < 1e-15);
    for (name, system) in [
        ("isolated", water.clone()),
        ("baffled", water.clone().baffled()),
    ] {
        let eig = EigenSolution::new(&system).expect("non-degenerate modes");
        let err = max_rel_error(&run(&system, Scheme::Exact, 1e-7, 1e-3), |t| {
            eig.deflection_m(t)
        });
        assert!(err < 1e-11, "{name}: exact vs eigen-decomposition {err:e}");
    }
    // Every step against output to output, and the acceleration against dV/dt.
    let samples = |every: u64| {
        let mut sv = solver(Scheme::Exact, 1e-7, 1e-3);
        sv.output_every = every;
        let mut out = Vec::new();
        run_streamed(&water, &sv, &[], RunControl::default(), |s, _, _| {
            out.push(*s);
            Ok(())
        })
        .unwrap();
        out
    };
    let (fine, coarse) = (samples(1), samples(100));
    let scale = fine.iter().fold(0.0f64, |m, s| m.max(s.w_m.abs()));
    for c in &coarse {
        let f = fine
            .iter()
            .find(|f| (f.t_s - c.t_s).abs() < 1e-12)
            .expect("a fine sample at every coarse output");
        assert!(
            (f.w_m - c.w_m).abs() <= 1e-12 * scale,
            "t = {}: {} against {}",
            c.t_s,
            f.w_m,
            c.w_m
        );
    }
    let a_scale = fine.iter().fold(0.0f64, |m, s| m.max(s.a_m_per_s2.abs()));
    for k in (1000..fine.len() - 1).step_by(997) {
        let dv =
            (fine[k + 1].v_m_per_s - fine[k - 1].v_m_per_s) / (fine[k + 1].t_s - fine[k - 1].t_s);
        assert!(
            (dv - fine[k].a_m_per_s2).abs() <= 1e-3 * a_scale,
            "t = {}: dV/dt = {dv:e}, a = {:e}",
            fine[k].t_s,
            fine[k].a_m_per_s2
        );
    }
    // In air the static deflection Σ φ c P0 / K is reached once the damping has worked.
    let air = Fluid {
        density_kg_per_m3: 1.21,
        sound_speed_m_per_s: 343.0,
    };
    let in_air = damped(air);
    let static_w: f64 = in_air
        .plate_modes
        .iter()
        .zip(&in_air.probe)
        .zip(&in_air.modes)
        .map(|((mode, phi), m)| {
            phi * m.load_coefficient * wave.peak_pressure_pa()
                / damped_plate.modal_stiffness_n_per_m3(*mode)
        })
        .sum();
    let late = |system: &ModalSystem| {
        run(system, Scheme::Exact, 1e-5, 0.05)
            .samples
            .last()
            .unwrap()
            .w_m
    };
    let undamped = ModalSystem::plate(
        air,
        wave,
        &damped_plate.clone().with_structural_damping(0.0),
        6,
        AddedMassModel::Greenspon,
    );
    let (w_damped, w_undamped) = (late(&in_air), late(&undamped));
    assert!(
        (w_damped / static_w - 1.0).abs() < 1e-6,
        "damped {w_damped:e}, static {static_w:e}"
    );
    assert!(
        (w_undamped / static_w - 1.0).abs() > 1e-3,
        "undamped {w_undamped:e} already static"
    );
    // Refused by the integrators without a damping term, naming the field.
    let coupled = ModalSystem::plate(
        Fluid::SEA_WATER,
        wave,
        &damped_plate,
        2,
        AddedMassModel::RayleighCoupled,
    );
    let rotary = ModalSystem::plate(
        Fluid::SEA_WATER,
        wave,
        &damped_plate.clone().with_rotary_inertia(true),
        2,
        AddedMassModel::Greenspon,
    );
    for (system, scheme) in [
        (&water, Scheme::Nsfd),
        (&water, Scheme::Rk4),
        (&rotary, Scheme::Exact),
    ] {
        let e = simulate(system, &solver(scheme, 1e-7, 1e-5), &[]).unwrap_err();
        assert!(
            matches!(
                e,
                SimulationError::Refused(Refusal::DampingNeedsExactPerMode { .. })
            ) && e.to_string().contains("structure.damping_ratio"),
            "{scheme:?}: {e}"
        );
    }
    // The coupled integrator without rotary inertia carries the damping (its blocks are the
    // per-mode exact matrices): the run goes through.
    assert!(simulate(&coupled, &solver(Scheme::Exact, 1e-7, 1e-5), &[]).is_ok());
}

/// The exact scheme steps from output to output (one e^{M·kΔt} per output) and re-steps at Δt
/// only the intervals that can hold the peak: the outputs must equal fine stepping to rounding,
/// and the peak |w| and its time must be those of the fine grid, whatever the output interval
/// (100 divides the steps; 37 leaves a tail after the last output; 5000 re-steps an interval in
/// more than one block of steps).
#[test]
fn exact_output_interval_stepping_equals_fine_stepping_and_keeps_the_peak() {
    use undex_daa::simulate::{RunControl, run as run_streamed};
    let summary_and_samples = |system: &ModalSystem, dt: f64, duration: f64, every: u64| {
        let mut sv = solver(Scheme::Exact, dt, duration);
        sv.output_every = every;
        let mut samples = Vec::new();
        let summary = run_streamed(system, &sv, &[], RunControl::default(), |s, _, _| {
            samples.push(*s);
            Ok(())
        })
        .unwrap();
        (summary, samples)
    };
    for (name, system, dt, duration) in [
        ("rigid plate", rigid_system(), 1e-7, 4e-3),
        ("steel step, 36 modes", steel_step(6), 1e-7, 1e-3),
        (
            "CFRP exponential, 144 modes",
            cfrp(12, AddedMassModel::Greenspon),
            1e-7,
            5e-3,
        ),
    ] {
        let (fine, fine_samples) = summary_and_samples(&system, dt, duration, 1);
        // Stepped at Δt with fewer outputs (NSFD, RK4, or exact with the output-interval
        // stepping turned off as `bench` does), the peak is still every step's: the same value
        // and time as with an output at every step (it was the outputs' peak, and 0 with none
        // after t = 0).
        // (RK4 is stable at this Δt on the rigid plate only; its step loop is the same for all.)
        let rk4 = (name == "rigid plate").then_some((Scheme::Rk4, true));
        for (scheme, at_interval) in [(Scheme::Nsfd, true), (Scheme::Exact, false)]
            .into_iter()
            .chain(rk4)
        {
            // On two threads too: the per-step sums are added in part order, as the outputs.
            for threads in [1, 2] {
                let peak = |every: u64| {
                    let mut sv = solver(scheme, dt, 1e-4);
                    (sv.output_every, sv.exact_output_interval) = (every, at_interval);
                    let control = RunControl {
                        threads,
                        ..RunControl::default()
                    };
                    let s = run_streamed(&system, &sv, &[], control, |_, _, _| Ok(())).unwrap();
                    (s.peak_abs_deflection_m, s.peak_time_s)
                };
                let every_step = peak(1);
                assert!(every_step.0 > 0.0, "{name}");
                for every in [10, 7, 5000] {
                    // The same step; the value to the rounding of the order of the sum over
                    // the modes (the per-step sums pair the lanes first).
                    let (w, t) = peak(every);
                    let context = format!(
                        "{name}, {}, every {every}, {threads} threads",
                        scheme.name()
                    );
                    assert_eq!(t, every_step.1, "{context}");
                    let gap = (w / every_step.0 - 1.0).abs();
                    assert!(
                        gap < 1e-14,
                        "{context}: {w:e} vs {:e} ({gap:e})",
                        every_step.0
                    );
                }
            }
        }
        let scale = fine_samples.iter().map(|s| s.w_m.abs()).fold(0.0, f64::max);
        for every in [100, 37, 5000] {
            let (coarse, samples) = summary_and_samples(&system, dt, duration, every);
            assert_eq!(samples.len() as u64, fine.steps / every + 1, "{name}");
            let worst = samples
                .iter()
                .enumerate()
                .map(|(i, s)| {
                    let f = &fine_samples[i * every as usize];
                    assert!((s.t_s - f.t_s).abs() < 1e-15, "{name}: output times");
                    (s.w_m - f.w_m).abs() / scale
                })
                .fold(0.0, f64::max);
            eprintln!("{name}, every {every}: outputs off by {worst:e}");
            assert!(
                worst < 1e-11,
                "{name}, every {every}: outputs off by {worst:e}"
            );
            assert!(
                (coarse.peak_abs_deflection_m - fine.peak_abs_deflection_m).abs()
                    <= 1e-11 * fine.peak_abs_deflection_m,
                "{name}, every {every}: peak {} vs fine {}",
                coarse.peak_abs_deflection_m,
                fine.peak_abs_deflection_m
            );
            assert!(
                (coarse.peak_time_s - fine.peak_time_s).abs() < 0.5 * dt,
                "{name}, every {every}: peak at {} s vs fine {} s",
                coarse.peak_time_s,
                fine.peak_time_s
            );
            // With an extra probe the interval is stepped mode by mode (the blocked loops take
            // no extra probes): the same samples and peak, to the rounding of the sums' order.
            let mut sv = solver(Scheme::Exact, dt, duration);
            sv.output_every = every;
            let mut with_probe = Vec::new();
            let probed = run_streamed(
                &system,
                &sv,
                std::slice::from_ref(&system.probe),
                RunControl::default(),
                |s, extra, _| {
                    with_probe.push((*s, extra[0]));
                    Ok(())
                },
            )
            .unwrap();
            assert_eq!(with_probe.len(), samples.len(), "{name}");
            for ((s, extra), b) in with_probe.iter().zip(&samples) {
                assert!((s.w_m - b.w_m).abs() <= 1e-13 * scale, "{name}: w");
                assert!((extra - s.w_m).abs() <= 1e-13 * scale, "{name}: probe");
            }
            assert!(
                (probed.peak_abs_deflection_m - coarse.peak_abs_deflection_m).abs()
                    <= 1e-13 * scale,
                "{name}, every {every}: peak with a probe"
            );
            assert_eq!(probed.peak_time_s, coarse.peak_time_s, "{name}");
        }
    }
}

/// The output-interval propagator by binary powering, (e^{BΔt})^k on the balanced matrix, is
/// k fine steps: it equals the k-fold product of the fine propagator (what k steps at Δt
/// apply) entry by entry against each row's largest, and the exponential taken at kΔt
/// directly to within the exact scheme's verified accuracy.
#[test]
fn powered_exact_step_is_k_fine_steps() {
    use nalgebra::Matrix4;
    use undex_daa::schemes::exact::Exact;
    for (name, system) in [
        ("rigid plate", rigid_system()),
        ("steel step, 36 modes", steel_step(6)),
        (
            "CFRP exponential, 144 modes",
            cfrp(12, AddedMassModel::Greenspon),
        ),
    ] {
        let dt = 1e-7;
        let fine = Exact::new(&system, dt);
        let decay = (system.wave.exponent_per_s() * dt).exp();
        for k in [2, 37, 100] {
            let powered = fine.power(k);
            let direct = Exact::new(&system, k as f64 * dt);
            let (f, p, d) = (
                fine.coefficient_rows(),
                powered.coefficient_rows(),
                direct.coefficient_rows(),
            );
            let (mut vs_product, mut vs_direct) = (0.0f64, 0.0f64);
            for mode in 0..system.modes.len() {
                let one = Matrix4::from_fn(|r, c| match r {
                    3 => (c == 3) as u8 as f64 * decay,
                    _ => f[4 * r + c][mode],
                });
                let mut product = Matrix4::identity();
                for _ in 0..k {
                    product = one * product;
                }
                for r in 0..3 {
                    let scale = (0..4).map(|c| d[4 * r + c][mode].abs()).fold(0.0, f64::max);
                    for c in 0..4 {
                        let x = p[4 * r + c][mode];
                        vs_product = vs_product.max((x - product[(r, c)]).abs() / scale);
                        vs_direct = vs_direct.max((x - d[4 * r + c][mode]).abs() / scale);
                    }
                }
            }
            // Both gaps are rounding, and the bounds are rounding bounds with a margin for any
            // change of the physics (the added mass, the modes) that leaves the integrator
            // alone; a wrong term of the propagator differs by 1e-4 or more. The k-fold product
            // rounds k times (measured: 4.6e-13 at k = 100 on the CFRP plate, 1.8e-15 on the
            // rigid plate). The direct exponential at kΔt against k fine steps: 6.6e-12 (CFRP,
            // k = 100), 1.2e-11 after a 2 % change of Greenspon's prefactor, so the bound is
            // 1e-10.
            let product_bound = k as f64 * 1e-14;
            assert!(
                vs_product < product_bound,
                "{name}, k = {k}: k-fold product against the powered step {vs_product:e} of the row scale, bound {product_bound:e} (rounding)"
            );
            let direct_bound = 1e-10;
            assert!(
                vs_direct < direct_bound,
                "{name}, k = {k}: direct exponential at kΔt against the powered step {vs_direct:e} of the row scale, bound {direct_bound:e} (rounding)"
            );
        }
    }
}

fn observed_order(system: &ModalSystem, scheme: Scheme, dt: f64, duration: f64) -> f64 {
    let eig = EigenSolution::new(system).unwrap();
    let e1 = max_rel_error(&run(system, scheme, dt, duration), |t| eig.deflection_m(t));
    let e2 = max_rel_error(&run(system, scheme, dt / 2.0, duration), |t| {
        eig.deflection_m(t)
    });
    (e1 / e2).log2()
}

#[test]
fn nsfd_is_first_order_and_rk4_fourth_order() {
    // NSFD holds the forcing over each step (zero-order hold) and lags the pressure update by one
    // step: first order. RK4: fourth order where it is stable. Tolerance ±0.15 on the order:
    // asymptotic regime at these steps (checked at two step pairs when writing this test).
    let rigid = rigid_system();
    let p_nsfd = observed_order(&rigid, Scheme::Nsfd, 2e-7, 2e-3);
    assert!(
        (p_nsfd - 1.0).abs() < 0.15,
        "NSFD order on the rigid plate {p_nsfd}"
    );
    let p_rk4 = observed_order(&rigid, Scheme::Rk4, 2e-6, 2e-3);
    assert!(
        (p_rk4 - 4.0).abs() < 0.15,
        "RK4 order on the rigid plate {p_rk4}"
    );
    let steel = steel_step(6);
    let p_nsfd = observed_order(&steel, Scheme::Nsfd, 2e-7, 5e-4);
    assert!(
        (p_nsfd - 1.0).abs() < 0.15,
        "NSFD order on the steel plate {p_nsfd}"
    );
    let cfrp = cfrp(12, AddedMassModel::Greenspon);
    let p_nsfd = observed_order(&cfrp, Scheme::Nsfd, 2e-7, 5e-4);
    assert!(
        (p_nsfd - 1.0).abs() < 0.15,
        "NSFD order on the CFRP plate {p_nsfd}"
    );
}

#[test]
fn rk4_converges_on_the_steel_plate_below_its_stability_limit() {
    // The stiffest steel mode (11,11) has Df ≈ 7e8 1/s: RK4 needs Δt ≲ 4 ns. At 2 ns it agrees
    // with the exact solution to 1e-9 relative (RK4 truncation ≪ 1e-9 there).
    let steel = steel_step(6);
    let eig = EigenSolution::new(&steel).unwrap();
    let err = max_rel_error(&run(&steel, Scheme::Rk4, 2e-9, 2e-4), |t| {
        eig.deflection_m(t)
    });
    assert!(err < 1e-9, "RK4 at 2 ns: {err:e}");
    // …and at the paper's step of 0.1 µs it is unstable: `simulate` refuses to run it, naming
    // the stiffest mode and the largest stable step (about 4 ns).
    match simulate(&steel, &solver(Scheme::Rk4, 1e-7, 1e-4), &[]) {
        Err(SimulationError::Unstable { unstable, mode, .. }) => {
            assert_eq!(mode, "(11,11)", "{unstable:?}");
            assert!(
                (3e-9..5e-9).contains(&unstable.largest_stable_step_s),
                "{unstable:?}"
            );
        }
        other => panic!(
            "expected a refusal, got {:?}",
            other.map(|h| h.samples.len())
        ),
    }
}

/// Largest |w| at the centre over `steps` raw steps (no checks), or ∞ once it is not finite.
fn raw_growth(system: &ModalSystem, scheme: Scheme, dt: f64, steps: u64) -> f64 {
    let mut stepper = Stepper::new(scheme, system, dt);
    let mut st = ModalStates::initial(system);
    let mut worst = 0.0f64;
    for n in 0..steps {
        stepper.step(system, &mut st, n as f64 * dt);
        let w: f64 = st
            .w_m
            .iter()
            .zip(&system.probe)
            .map(|(w, phi)| w * phi)
            .sum();
        if !w.is_finite() {
            return f64::INFINITY;
        }
        worst = worst.max(w.abs());
    }
    worst
}

#[test]
fn computed_stability_limits_predict_the_blow_up_of_the_step_loop() {
    // RK4 on the steel plate (36 modes) and NSFD on a 0.3 × 0.5 m aluminium plate (144 modes),
    // the two unstable runs found by hand. At 0.9 of the computed limit the raw step loop of the
    // whole system stays bounded; at 1.5 times it, the limiting mode run alone grows per step by the
    // computed spectral radius (from the peaks of two windows half a run apart, within 1 % of ln ρ).
    let alu = ModalSystem::plate(
        Fluid::SEA_WATER,
        IncidentWave::Exponential {
            peak_pressure_pa: 1.5e6,
            decay_time_s: 1.3e-3,
        },
        &undex_daa::model::plate::Plate::new(
            0.3,
            0.5,
            2700.0,
            undex_daa::model::plate::laminate::Laminate::isotropic(70e9, 0.33, 5e-3),
            5.0 / 6.0,
        ),
        12,
        AddedMassModel::Greenspon,
    );
    for (name, system, scheme, dt) in [
        ("steel, rk4", steel_step(6), Scheme::Rk4, 1e-7),
        ("aluminium, nsfd", alu, Scheme::Nsfd, 5e-6),
    ] {
        let u = stability::check(scheme, &system, dt).expect_err(name);
        let limit = u.largest_stable_step_s;
        assert!(
            stability::check(scheme, &system, 0.9 * limit).is_ok(),
            "{name}: 0.9 × limit"
        );
        let below = raw_growth(&system, scheme, 0.9 * limit, 20_000);
        assert!(
            below.is_finite() && below < 1.0,
            "{name}: limit {limit:e} s, max |w| at 0.9 × limit = {below:e} m"
        );
        // The limiting mode alone, just above the limit.
        let dt_above = 1.5 * limit;
        let (ms, rc) = (
            system.areal_mass_kg_per_m2,
            system.fluid.impedance_pa_s_per_m(),
        );
        let (k, rho) = (0..system.modes.len())
            .map(|k| {
                let r = stability::spectral_radius(scheme, &system.modes[k], ms, rc, dt_above);
                (k, r)
            })
            .fold((0, 0.0), |a, b| if b.1 > a.1 { b } else { a });
        let mut alone = system.clone();
        alone.modes = vec![system.modes[k]];
        alone.plate_modes = vec![system.plate_modes[k]];
        alone.probe = vec![1.0];
        let steps = ((40.0 / rho.ln()).ceil() as u64).clamp(100, 2_000_000);
        let mut stepper = Stepper::new(scheme, &alone, dt_above);
        let mut st = ModalStates::initial(&alone);
        let mut norms = Vec::new();
        for n in 0..steps {
            stepper.step(&alone, &mut st, n as f64 * dt_above);
            norms.push(st.w_m[0].abs() + st.v_m_per_s[0].abs() * dt_above);
        }
        // Window peaks smooth the oscillation of a complex pair of eigenvalues.
        let n = steps as usize;
        let peak = |from: usize| {
            norms[from..from + n / 10]
                .iter()
                .fold(0.0f64, |m, x| m.max(*x))
        };
        let (a, b) = (peak(n / 2 - n / 10), peak(n - n / 10));
        let measured = (b / a).ln() / (n / 2) as f64;
        assert!(
            (measured / rho.ln() - 1.0).abs() < 0.01,
            "{name}: mode {k} at {dt_above:e} s: ln ρ = {} computed, {measured} measured over {steps} steps",
            rho.ln()
        );
    }
}

/// Rotatory inertia in the time domain (the rotations as states of the exact integrator): the
/// state does not depend on the step, the late-time deflection under a step load is the static
/// one c·P0/Kmn of the condensed plate (rotations carry no load at rest), the first peak comes
/// later than without rotatory inertia (lower frequencies), and NSFD/RK4 are refused.
#[test]
fn rotary_inertia_time_domain_is_exact_and_has_the_static_limit() {
    let plate = paper_inputs()
        .steel_plate(paper::THICK_SIDE_M)
        .with_rotary_inertia(true);
    let wave = paper::steel_step_wave();
    let sys = ModalSystem::plate(Fluid::SEA_WATER, wave, &plate, 3, AddedMassModel::Greenspon);
    assert!(sys.rotary.is_some());
    let fine = run(&sys, Scheme::Exact, 1e-7, 2e-4);
    let coarse = run(&sys, Scheme::Exact, 1e-6, 2e-4);
    let (wf, wc) = (
        fine.samples.last().unwrap().w_m,
        coarse.samples.last().unwrap().w_m,
    );
    assert!(
        (wf - wc).abs() <= 1e-9 * wf.abs(),
        "Δt 0.1 µs: {wf}, 1 µs: {wc}"
    );
    // Static limit: Σ φ_k c_k P0 / K_k at the centre, reached once radiation damping has worked.
    let late = run(&sys, Scheme::Exact, 1e-6, 0.05);
    let w_late = late.samples.last().unwrap().w_m;
    let p0 = wave.peak_pressure_pa();
    let w_static: f64 = sys
        .plate_modes
        .iter()
        .zip(&sys.probe)
        .zip(&sys.modes)
        .map(|((mode, phi), m)| {
            phi * m.load_coefficient * p0 / plate.modal_stiffness_n_per_m3(*mode)
        })
        .sum();
    assert!(
        (w_late / w_static - 1.0).abs() < 1e-3,
        "late {w_late} vs static {w_static}"
    );
    let without = ModalSystem::plate(
        Fluid::SEA_WATER,
        wave,
        &plate.clone().with_rotary_inertia(false),
        3,
        AddedMassModel::Greenspon,
    );
    let (_, t_with) = fine.peak_deflection();
    let (_, t_without) = run(&without, Scheme::Exact, 1e-7, 2e-4).peak_deflection();
    assert!(
        t_with >= t_without,
        "peak at {t_with} s with, {t_without} s without"
    );
    for scheme in [Scheme::Nsfd, Scheme::Rk4] {
        let e = simulate(&sys, &solver(scheme, 1e-8, 1e-5), &[]).unwrap_err();
        assert!(
            matches!(
                e,
                SimulationError::Refused(Refusal::RotaryNeedsExact { .. })
            ),
            "{e}"
        );
    }
}

/// The baffled configuration (`structure.baffle = true`): blocked pressure 2Pi and DAA1 on the
/// radiated pressure. Exact against the eigen-decomposition solution, NSFD and RK4 converging
/// to it, and its two limits: the total pressure at t = 0 is 2P0 in both configurations, and
/// under a step load the late-time deflection is the static 2P0/K baffled against P0/K
/// isolated (the isolated plate's scattered pressure relaxes to zero, the baffle's reflection
/// is sustained).
#[test]
fn baffled_plate_is_exact_converges_and_has_both_limits() {
    let rigid = paper::rigid_plate_system(paper::rigid_plate_spring_readings()[0].1);
    for (name, system, duration) in [
        ("rigid plate", rigid.clone().baffled(), 4e-3),
        ("steel step, 36 modes", steel_step(6).baffled(), 1e-3),
    ] {
        let eig = EigenSolution::new(&system).expect("non-degenerate modes");
        let err = max_rel_error(&run(&system, Scheme::Exact, 1e-7, duration), |t| {
            eig.deflection_m(t)
        });
        assert!(err < 1e-11, "{name}: exact vs eigen-decomposition {err:e}");
    }
    let baffled = rigid.clone().baffled();
    let p_nsfd = observed_order(&baffled, Scheme::Nsfd, 2e-7, 2e-3);
    assert!((0.8..1.3).contains(&p_nsfd), "NSFD order {p_nsfd}");
    let p_rk4 = observed_order(&baffled, Scheme::Rk4, 2e-6, 2e-3);
    assert!((3.5..4.5).contains(&p_rk4), "RK4 order {p_rk4}");
    // t = 0: the same total pressure 2P0.
    let p0 = rigid.wave.peak_pressure_pa();
    for s in [&rigid, &baffled] {
        let first = run(s, Scheme::Exact, 1e-7, 1e-6).samples[0];
        assert!(
            (first.p_total_pa - 2.0 * p0).abs() <= 1e-12 * p0,
            "{first:?}"
        );
    }
    // Late time under a step load: the static deflections.
    let step = IncidentWave::Step {
        peak_pressure_pa: p0,
    };
    let plate = paper::rigid_plate(paper::rigid_plate_spring_readings()[0].1);
    let isolated = ModalSystem::rigid(rigid.fluid, step, &plate);
    let k = plate.areal_stiffness_n_per_m3;
    for (s, expected) in [
        (isolated.clone(), p0 / k),
        (isolated.baffled(), 2.0 * p0 / k),
    ] {
        let late = run(&s, Scheme::Exact, 1e-6, 0.2);
        let w = late.samples.last().unwrap().w_m;
        assert!(
            (w / expected - 1.0).abs() < 1e-3,
            "baffle {}: late w {w} vs static {expected}",
            s.baffle
        );
    }
}

/// The blocked step loops (`src/schemes/blocked.rs`, used by `run` for NSFD and the exact
/// scheme without cavitation or extra probes) give the samples of the mode-by-mode loop (forced
/// here by an extra probe) to rounding, on one and on two threads, with the same peak time.
#[test]
fn blocked_runs_equal_the_mode_by_mode_loop_on_one_and_two_threads() {
    use undex_daa::simulate::{RunControl, run as run_streamed};
    let system = cfrp(12, AddedMassModel::Greenspon);
    for (scheme, every) in [(Scheme::Nsfd, 1), (Scheme::Nsfd, 10), (Scheme::Exact, 7)] {
        let mut sv = solver(scheme, 1e-7, 1e-3);
        (sv.output_every, sv.exact_output_interval) = (every, false);
        let collect = |extra: &[Vec<f64>], threads: usize| {
            let mut samples = Vec::new();
            let control = RunControl {
                threads,
                ..RunControl::default()
            };
            let summary = run_streamed(&system, &sv, extra, control, |s, _, _| {
                samples.push(*s);
                Ok(())
            })
            .unwrap();
            (summary, samples)
        };
        let probe = vec![vec![0.0; system.modes.len()]];
        let (reference, reference_samples) = collect(&probe, 1);
        for threads in [1, 2] {
            let (summary, samples) = collect(&[], threads);
            assert_eq!(samples.len(), reference_samples.len());
            assert_eq!(summary.peak_time_s, reference.peak_time_s, "{scheme:?}");
            let field =
                |s: &undex_daa::simulate::Sample| [s.w_m, s.v_m_per_s, s.a_m_per_s2, s.p_total_pa];
            for q in 0..4 {
                let scale = reference_samples
                    .iter()
                    .map(|s| field(s)[q].abs())
                    .fold(0.0, f64::max);
                for (a, b) in samples.iter().zip(&reference_samples) {
                    assert_eq!(a.t_s, b.t_s);
                    assert!(
                        (field(a)[q] - field(b)[q]).abs() <= 1e-12 * scale,
                        "{scheme:?}, every {every}, {threads} threads, quantity {q} at {}: {} vs {}",
                        a.t_s,
                        field(a)[q],
                        field(b)[q]
                    );
                }
            }
            let rel = (summary.peak_strain_energy / reference.peak_strain_energy - 1.0).abs();
            assert!(rel < 1e-12, "{rel}");
        }
    }
}

/// Issue 23: a worker thread that cannot be started (the system's limit on threads) is not an
/// error: the blocked run steps every group on the calling thread, and gives the bits of a
/// one-thread run, whether none or only some of the workers started.
#[test]
fn a_failed_thread_start_falls_back_to_one_thread() {
    use undex_daa::parallel::refuse_spawns_on_this_thread;
    use undex_daa::simulate::{RunControl, run as run_streamed};
    let system = cfrp(12, AddedMassModel::Greenspon);
    for (scheme, every) in [(Scheme::Nsfd, 1), (Scheme::Exact, 7)] {
        let mut sv = solver(scheme, 1e-7, 1e-3);
        (sv.output_every, sv.exact_output_interval) = (every, false);
        let collect = |threads: usize| {
            let mut samples = Vec::new();
            let control = RunControl {
                threads,
                ..RunControl::default()
            };
            let summary = run_streamed(&system, &sv, &[], control, |s, _, _| {
                samples.push(*s);
                Ok(())
            })
            .unwrap();
            (summary.peak_time_s, summary.peak_abs_deflection_m, samples)
        };
        let one_thread = collect(1);
        for (threads, allowed) in [(2, 0), (3, 0), (3, 1)] {
            let fallback = refuse_spawns_on_this_thread(allowed, || collect(threads));
            assert!(
                fallback == one_thread,
                "{scheme:?}: {threads} threads with {allowed} started differ from one thread"
            );
        }
    }
}

/// A run whose control's cancel flag is set ends with `Interrupted` at its first poll, on the
/// blocked loops and on the step loop (RK4), and runs to the end without it.
#[test]
fn a_run_is_cancelled_through_its_run_control() {
    use std::sync::atomic::AtomicBool;
    use undex_daa::simulate::{RunControl, SimulationError, run as run_streamed};
    let system = rigid_system();
    for scheme in [Scheme::Nsfd, Scheme::Exact, Scheme::Rk4] {
        let mut sv = solver(scheme, 1e-7, 2e-3);
        sv.output_every = 10;
        let stop = AtomicBool::new(true);
        let control = RunControl {
            cancel: Some(&stop),
            ..RunControl::default()
        };
        let r = run_streamed(&system, &sv, &[], control, |_, _, _| Ok(()));
        assert!(
            matches!(r, Err(SimulationError::Interrupted { .. })),
            "{}: {r:?}",
            scheme.name()
        );
        let go = AtomicBool::new(false);
        let control = RunControl {
            cancel: Some(&go),
            ..RunControl::default()
        };
        assert!(run_streamed(&system, &sv, &[], control, |_, _, _| Ok(())).is_ok());
    }
}

/// Issue 25: the cavitation rule is one rule (`simulate::cavitation_modelled`) for the scenario
/// reader and the pre-run check. The check once allowed cavitation on any one-mode system, a
/// one-mode plate among them, which the scenario refused; now both refuse every plate.
#[test]
fn cavitation_is_refused_on_a_plate_of_one_mode_as_on_any_plate() {
    use undex_daa::simulate::{SimulationError, check_run};
    let mut sv = solver(Scheme::Nsfd, 1e-7, 1e-4);
    sv.cavitation = true;
    let one_mode_plate = steel_step(1);
    assert_eq!(one_mode_plate.modes.len(), 1);
    let refused = check_run(&one_mode_plate, &sv).map(|c| c.steps());
    assert!(
        matches!(
            refused,
            Err(SimulationError::Refused(
                Refusal::CavitationNeedsRigidPlate { modes: 1 }
            ))
        ),
        "{refused:?}"
    );
    let rigid = rigid_system();
    assert_eq!(check_run(&rigid, &sv).map(|c| c.steps()).unwrap(), 1000);
}

/// The accuracy estimate of `solver.tolerance` falls with the scheme's order
/// ([`undex_daa::schemes::Scheme::peak_error_order`]): on the steel panel of
/// `src/simulate/accuracy.rs`'s module doc (`examples/scenarios/my_panel.toml`, 36 modes,
/// 10 ms) NSFD's ε(Δt) falls by a decade per decade of Δt from 1e-5 to 1e-6 s (order 1 ± 0.15).
#[test]
fn estimate_error_falls_with_the_schemes_order() {
    let path = std::path::Path::new(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/examples/scenarios/my_panel.toml"
    ));
    let s = undex_daa::scenario::Scenario::load(path).unwrap();
    let (wave, structure, solver) = s.simulation().unwrap();
    let system = s.system(wave, structure).unwrap();
    let at = |dt: f64| {
        let nsfd = undex_daa::simulate::Solver {
            scheme: Scheme::Nsfd,
            time_step_s: dt,
            ..solver
        };
        undex_daa::simulate::accuracy::estimate(&system, &nsfd, None)
            .unwrap()
            .relative_error()
    };
    let order = (at(1e-5) / at(1e-6)).log10();
    assert!(
        (order - 1.0).abs() < 0.15,
        "NSFD's estimate falls with order {order}"
    );
    assert_eq!(Scheme::Nsfd.peak_error_order(), 1.0);
}
