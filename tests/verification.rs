//! Verification of the three time schemes against exact solutions (not the paper):
//! the exact exponential integrator against the independent eigen-decomposition solution,
//! the measured convergence orders of NSFD and RK4, linearity in P0, energy conservation, the
//! one-mode plate against its rigid-plate analogue, the paper's step rules, and cavitation.
use undex_daa::added_mass::AddedMassModel;
use undex_daa::daa1::ModalSystem;
use undex_daa::fluid::Fluid;
use undex_daa::incident::IncidentWave;
use undex_daa::interpretation::{CfrpStacking, Reading};
use undex_daa::paper;
use undex_daa::scenario::{RigidPlate, Scheme};
use undex_daa::schemes::{ModalStates, Stepper};
use undex_daa::simulate::{History, simulate, solver};
use undex_daa::verification::EigenSolution;

fn rigid_system() -> ModalSystem {
    let ms = 15.0;
    ModalSystem::rigid(
        Fluid::RIGID_CASE_WATER,
        IncidentWave::Exponential {
            peak_pressure_pa: 75e6,
            decay_time_s: 0.21e-3,
        },
        &RigidPlate {
            areal_mass_kg_per_m2: ms,
            areal_stiffness_n_per_m3: 4.0 * 4.5e6 / (0.167 * 0.167),
            added_mass_kg_per_m2: 6.25 * ms,
        },
    )
}

fn steel_step(modes: u32) -> ModalSystem {
    ModalSystem::plate(
        paper::SEA_WATER,
        IncidentWave::Step {
            peak_pressure_pa: 2.5e6,
        },
        &paper::steel_plate(paper::THICK_SIDE_M),
        modes,
        AddedMassModel::Greenspon,
        &Reading::default(),
    )
}

fn cfrp(modes: u32, added_mass: AddedMassModel) -> ModalSystem {
    ModalSystem::plate(
        paper::SEA_WATER,
        IncidentWave::Exponential {
            peak_pressure_pa: 1.5e6,
            decay_time_s: 1.3e-3,
        },
        &paper::cfrp_plate(paper::THICK_SIDE_M, CfrpStacking::default()),
        modes,
        added_mass,
        &Reading::default(),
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
    // Tolerance 1e-9 relative: both are exact; the residual is rounding accumulated over the
    // steps (measured ~1e-11 at Δt = 0.1 µs).
    let tol_rel = 1e-9;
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
    // …and at the paper's step of 0.1 µs it is unstable: the explicit scheme blows up.
    let h = run(&steel, Scheme::Rk4, 1e-7, 1e-4);
    assert!(
        h.samples
            .iter()
            .any(|s| !s.w_m.is_finite() || s.w_m.abs() > 1.0)
    );
}

#[test]
fn response_is_linear_in_peak_pressure() {
    for scheme in [Scheme::Nsfd, Scheme::Rk4, Scheme::Exact] {
        let a = run(&rigid_system(), scheme, 1e-6, 1e-3);
        let mut doubled = rigid_system();
        doubled.wave = IncidentWave::Exponential {
            peak_pressure_pa: 150e6,
            decay_time_s: 0.21e-3,
        };
        let b = run(&doubled, scheme, 1e-6, 1e-3);
        for (x, y) in a.samples.iter().zip(&b.samples) {
            assert!(
                (2.0 * x.w_m - y.w_m).abs() <= 1e-12 * y.w_m.abs().max(1e-9),
                "{scheme:?}"
            );
            assert!(
                (2.0 * x.p_total_pa - y.p_total_pa).abs() <= 1e-9 * 150e6,
                "{scheme:?}"
            );
        }
    }
}

#[test]
fn undamped_oscillation_without_fluid_or_load_keeps_its_energy() {
    let mut system = rigid_system();
    system.fluid = Fluid {
        density_kg_per_m3: 0.0,
        sound_speed_m_per_s: 1500.0,
    };
    system.wave = IncidentWave::Step {
        peak_pressure_pa: 0.0,
    };
    system.modes[0].decay_rate_per_s = 0.0;
    let omega2 = system.modes[0].omega_sq_per_s2;
    let dt = 0.01 / omega2.sqrt();
    for scheme in [Scheme::Nsfd, Scheme::Rk4, Scheme::Exact] {
        let mut st = ModalStates::initial(&system);
        st.w_m[0] = 1e-3;
        let energy =
            |s: &ModalStates| 0.5 * omega2 * s.w_m[0].powi(2) + 0.5 * s.v_m_per_s[0].powi(2);
        let e0 = energy(&st);
        let mut stepper = Stepper::new(scheme, &system, dt);
        for n in 0..10_000 {
            stepper.step(&system, &mut st, n as f64 * dt);
        }
        let drift = (energy(&st) - e0).abs() / e0;
        // NSFD and exact rotate the state exactly (rounding only); RK4's amplification factor
        // has modulus 1 − (ωΔt)⁶/144, so its energy decays by (ωΔt)⁶/72 per step: allow twice
        // that over the run.
        // Rounding may accumulate linearly: 10·N·ε for the exact rotations.
        let tol = if scheme == Scheme::Rk4 {
            2.0 * 10_000.0 * 0.01f64.powi(6) / 72.0
        } else {
            10.0 * 10_000.0 * f64::EPSILON
        };
        assert!(drift < tol, "{scheme:?}: relative energy drift {drift:e}");
    }
}

#[test]
fn one_mode_plate_equals_its_rigid_analogue() {
    // Mode (1,1) alone: W11 = c·W_rigid with K = ms ω11², Mf = Mf11, c = 16/π².
    let plate = paper::steel_plate(paper::THICK_SIDE_M);
    let wave = IncidentWave::Exponential {
        peak_pressure_pa: 1e6,
        decay_time_s: 0.2e-3,
    };
    let one = ModalSystem::plate(
        paper::SEA_WATER,
        wave,
        &plate,
        1,
        AddedMassModel::Greenspon,
        &Reading::default(),
    );
    let mode = undex_daa::plate::Mode { m: 1, n: 1 };
    let rigid = ModalSystem::rigid(
        paper::SEA_WATER,
        wave,
        &RigidPlate {
            areal_mass_kg_per_m2: plate.areal_mass_kg_per_m2(),
            areal_stiffness_n_per_m3: plate.modal_stiffness_n_per_m3(mode, &Reading::default()),
            added_mass_kg_per_m2: plate.added_mass_kg_per_m2(
                &paper::SEA_WATER,
                mode,
                AddedMassModel::Greenspon,
                &Reading::default(),
            ),
        },
    );
    let c = mode.uniform_load_coefficient();
    for scheme in [Scheme::Nsfd, Scheme::Rk4, Scheme::Exact] {
        let a = run(&one, scheme, 1e-7, 5e-4);
        let b = run(&rigid, scheme, 1e-7, 5e-4);
        let scale = a.samples.iter().map(|s| s.w_m.abs()).fold(0.0, f64::max);
        for (x, y) in a.samples.iter().zip(&b.samples) {
            // Same arithmetic up to the factor c: rounding only, relative to the largest deflection.
            assert!(
                (x.w_m - c * y.w_m).abs() <= 1e-12 * scale,
                "{scheme:?} t={} {} vs {}",
                x.t_s,
                x.w_m,
                c * y.w_m
            );
        }
    }
}

#[test]
fn paper_step_rules() {
    // Sec. 2.1: Δt ≤ π/(200ω). Sec. 3.3: 0.1 µs < T0/100 ≈ 0.86 µs with T0 = 1/(4 f0).
    let rigid = rigid_system();
    let rule = rigid.paper_step_rule_s();
    assert!(
        (rule - std::f64::consts::PI / (200.0 * rigid.fundamental_omega_rad_per_s())).abs() < 1e-18
    );
    assert!(
        1e-7 < rule,
        "the rigid case's 0.1 µs step meets the rule ({rule:e} s)"
    );
    let plate = cfrp(12, AddedMassModel::Greenspon);
    let f0 = plate.fundamental_omega_rad_per_s() / (2.0 * std::f64::consts::PI);
    let t0 = 1.0 / (4.0 * f0);
    assert!(
        (t0 / 100.0 - 0.86e-6).abs() < 0.005e-6,
        "T0/100 = {t0:e}/100"
    );
    assert!(1e-7 < t0 / 100.0 && 1e-7 < plate.paper_step_rule_s());
}

#[test]
fn cavitation_clamps_total_pressure_and_is_the_same_in_every_scheme() {
    let system = rigid_system();
    let mut times = Vec::new();
    for scheme in [Scheme::Nsfd, Scheme::Rk4, Scheme::Exact] {
        let mut s = solver(scheme, 1e-7, 3e-3);
        s.cavitation = true;
        let h = simulate(&system, &s, &[]).unwrap();
        assert!(
            h.samples.iter().all(|x| x.p_total_pa >= -1e-6),
            "{scheme:?}: negative total pressure"
        );
        let off = run(&system, scheme, 1e-7, 3e-3);
        assert!(
            off.samples.iter().any(|x| x.p_total_pa < 0.0),
            "{scheme:?}: no tension without cavitation"
        );
        times.push(h.first_cavitation_s.expect("cavitates"));
    }
    // The clamp fires within a few steps of each other in all schemes.
    assert!(
        (times[0] - times[2]).abs() < 2e-6 && (times[1] - times[2]).abs() < 2e-7,
        "{times:?}"
    );
    // Cavitation is refused for a multi-mode plate rather than applied wrongly.
    let mut s = solver(Scheme::Exact, 1e-7, 1e-4);
    s.cavitation = true;
    assert!(simulate(&steel_step(2), &s, &[]).is_err());
}

#[test]
fn taylor_is_daa1_without_added_mass() {
    // Df = 0: total pressure = 2Pi − ρc·V exactly (plane-wave theory), in every scheme.
    let t = ModalSystem::taylor_rigid(
        Fluid::RIGID_CASE_WATER,
        IncidentWave::Exponential {
            peak_pressure_pa: 75e6,
            decay_time_s: 0.21e-3,
        },
        15.0,
        0.0,
    );
    let h = run(&t, Scheme::Exact, 1e-7, 1e-4);
    let rc = Fluid::RIGID_CASE_WATER.impedance_pa_s_per_m();
    for s in &h.samples {
        let expected = 2.0 * t.wave.pressure_pa(s.t_s) - rc * s.v_m_per_s;
        assert!(
            (s.p_total_pa - expected).abs() < 1e-6 * 75e6,
            "t = {}",
            s.t_s
        );
    }
}

#[test]
fn probes_anywhere_on_the_plate() {
    // At the centre the default probe; on a simply-supported edge every mode shape vanishes;
    // at a point of symmetry the response is mirrored.
    let plate = paper::steel_plate(paper::THICK_SIDE_M);
    let base = steel_step(3);
    let at = |x: f64, y: f64| {
        ModalSystem::plate(
            paper::SEA_WATER,
            base.wave,
            &plate,
            3,
            AddedMassModel::Greenspon,
            &Reading::default(),
        )
        .with_probe_at(&plate, x, y)
    };
    let centre = run(&at(0.05, 0.05), Scheme::Exact, 1e-7, 2e-4);
    let default = run(&base, Scheme::Exact, 1e-7, 2e-4);
    assert_eq!(centre.samples, default.samples);
    let edge = run(&at(0.0, 0.03), Scheme::Exact, 1e-7, 2e-4);
    assert!(
        edge.samples
            .iter()
            .all(|s| s.w_m.abs() < 1e-18 && s.v_m_per_s.abs() < 1e-12)
    );
    let (p, q) = (
        run(&at(0.02, 0.07), Scheme::Exact, 1e-7, 2e-4),
        run(&at(0.07, 0.02), Scheme::Exact, 1e-7, 2e-4),
    );
    let scale = p.samples.iter().map(|s| s.w_m.abs()).fold(0.0, f64::max);
    for (a, b) in p.samples.iter().zip(&q.samples) {
        // Modes (m, n) and (n, m) of a square isotropic plate are identical: rounding only.
        assert!((a.w_m - b.w_m).abs() <= 1e-12 * scale);
    }
    let quarter = run(&at(0.025, 0.05), Scheme::Exact, 1e-7, 2e-4);
    assert!(quarter.peak_deflection().0 < centre.peak_deflection().0);
}
