//! `sweep` against `simulate`: every grid point is the run `simulate` makes of that charge and
//! standoff, and the map behaves as the physics says (less deflection farther away).
use undex_daa::scenario::Scenario;
use undex_daa::simulate::{RunControl, run};
use undex_daa::sweep::{self, SweepInputs};

fn inputs(s: &Scenario) -> SweepInputs<'_> {
    s.sweep_inputs().unwrap().0
}

/// The bundled sweep example on a coarser grid (4 × 5 points).
fn example() -> Scenario {
    let text = include_str!("../../examples/scenarios/cfrp_sweep.toml")
        .replace(
            "points = 20, spacing = \"log\" }   # kg",
            "points = 4, spacing = \"log\" }   # kg",
        )
        .replace(
            "points = 20, spacing = \"log\" }      # m",
            "points = 5, spacing = \"log\" }      # m",
        );
    let s = Scenario::parse(std::path::Path::new("cfrp_sweep.toml"), &text).unwrap();
    let grid = s.sweep.unwrap();
    assert_eq!((grid.charge_mass_kg.points, grid.standoff_m.points), (4, 5));
    s
}

#[test]
fn every_point_is_what_simulate_gives_and_deflection_falls_with_standoff() {
    let s = example();
    let grid = s.sweep.unwrap();
    let inputs = inputs(&s);
    let points = sweep::run(&inputs, &grid, 2, &|_| {}).unwrap();
    assert_eq!(points.len(), 20);
    let standoffs = grid.standoff_m.values();
    for (k, p) in points.iter().enumerate() {
        // The same scenario with this point's charge and standoff in [load], through simulate.
        let text = include_str!("../../examples/scenarios/cfrp_sweep.toml")
            .replace(
                "charge_mass = 10.0",
                &format!("charge_mass = {:e}", p.charge_mass_kg),
            )
            .replace("standoff = 20.0", &format!("standoff = {:e}", p.standoff_m));
        let one = Scenario::parse(std::path::Path::new("point.toml"), &text).unwrap();
        let (wave, structure, solver) = one.simulation().unwrap();
        let system = one.system(wave, structure).unwrap();
        // simulate as the scenario runs it (output every 100 steps, the peak refined on the Δt
        // grid) and at every step (the Δt-grid peak by definition). The sweep steps its own
        // output interval (`sweep::with_fastest_stepping`), so its propagator e^{M·kΔt} differs
        // from these in rounding only: the peak agrees to 1e-12 and falls on the same step.
        for every in [solver.output_every, 1] {
            let solver = undex_daa::simulate::Solver {
                output_every: every,
                ..solver
            };
            let summary = run(&system, &solver, &[], RunControl::default(), |_, _, _| {
                Ok(())
            })
            .unwrap();
            let gap = (p.w_max_m / summary.peak_abs_deflection_m - 1.0).abs();
            assert!(
                gap < 1e-12,
                "point {k}, simulate at output_every = {every}: w_max {} vs {} (relative {gap:e})",
                p.w_max_m,
                summary.peak_abs_deflection_m
            );
            assert_eq!(
                p.t_max_s, summary.peak_time_s,
                "point {k}, output_every = {every}"
            );
        }
        assert_eq!(p.standoff_m, standoffs[k % standoffs.len()]);
    }
    for row in points.chunks(standoffs.len()) {
        assert!(
            row.windows(2).all(|w| w[1].w_max_m < w[0].w_max_m),
            "w_max must fall as the standoff grows at C = {} kg: {:?}",
            row[0].charge_mass_kg,
            row.iter().map(|p| p.w_max_m).collect::<Vec<_>>()
        );
    }
    // One thread or two: the same map.
    assert_eq!(sweep::run(&inputs, &grid, 1, &|_| {}).unwrap(), points);
    // The scenario's output_every does not change a sweep (it writes no time series and takes
    // its fastest exact stepping): output at every step gives the same map.
    let every_step = undex_daa::sweep::SweepInputs {
        solver: undex_daa::simulate::Solver {
            output_every: 1,
            ..inputs.solver
        },
        ..inputs.clone()
    };
    assert_eq!(sweep::run(&every_step, &grid, 2, &|_| {}).unwrap(), points);
}

#[test]
fn validity_follows_the_papers_two_limits_with_its_t0() {
    let s = example();
    let points = sweep::run(&inputs(&s), &s.sweep.unwrap(), 2, &|_| {}).unwrap();
    // The example is the paper's thick CFRP plate, whose T0 = 1/(4 f0) the paper prints as
    // 86 µs (Sec. 3.3; ±0.5 µs of rounding, 0.6 %). With T0 = 1/f0 (the defect of issue 23)
    // τ/T0 is four times smaller.
    let t0_printed_s = 86e-6;
    let tol_printed_rel = 0.5 / 86.0;
    for p in &points {
        let ratio = p.tau_over_t0 / (p.decay_time_s / t0_printed_s);
        assert!(
            (ratio - 1.0).abs() < tol_printed_rel,
            "τ/T0 = {} against τ/(86 µs) = {} (ratio {ratio})",
            p.tau_over_t0,
            p.decay_time_s / t0_printed_s
        );
        let reason = p.invalid_reason.map(|r| r.label(false));
        let expected = match (p.w_max_over_h > 0.5, p.tau_over_t0 < 2.1) {
            (false, false) => None,
            (true, false) => Some("large_deflection"),
            (false, true) => Some("cavitation"),
            (true, true) => Some("large_deflection+cavitation"),
        };
        assert_eq!(reason.as_deref(), expected, "{p:?}");
        assert_eq!(p.valid(), expected.is_none());
    }
    // The coarse grid holds points of every kind but both at once is not needed: at least one valid
    // and one invalid point, so the map is not uniform.
    assert!(points.iter().any(|p| p.valid()) && points.iter().any(|p| !p.valid()));
    let csv = sweep::to_csv(&points, None);
    assert!(csv.starts_with("charge_mass_kg,standoff_m,peak_pressure_pa,decay_time_s,shock_factor,psi,w_max_m,t_max_s,w_max_over_h,tau_over_t0,min_p_total_pa,valid,invalid_reason\n"));
    assert_eq!(csv.lines().count(), points.len() + 1);
    for (line, p) in csv.lines().skip(1).zip(&points) {
        let last = line.rsplit(',').next().unwrap();
        assert_eq!(last, p.invalid_label(), "{line}");
    }
}

/// A large-deflection sweep (the thin steel plate of Sec. 5.1, 3 × 3 modes, immovable edges, on
/// 2 × 2 points): every point is the large-deflection `simulate` of that charge and standoff,
/// its validity uses the slope bound, and where the linear map leaves its deflection bound at
/// w_max/h > 0.5 the membrane model keeps the point inside its own (this thin plate's points
/// all fail the cavitation bound τ/T0 ≥ 2.1 as well).
#[test]
fn a_large_deflection_sweep_is_simulate_with_the_membrane_and_its_slope_bound() {
    let text = |large: bool| {
        format!(
            r#"
[load]
kind = "tnt"
charge_mass = 10.0
standoff = 20.0

[structure]
kind = "plate"
length_x = 0.4
length_y = 0.4
density = 7800.0
modes = 3
added_mass = "improved"
{}
material = {{ kind = "isotropic", youngs_modulus = 200e9, poisson_ratio = 0.3, thickness = 5.76e-3 }}

[solver]
scheme = "exact"
time_step = 2e-6
duration = 4e-3

[sweep]
charge_mass = {{ from = 0.5, to = 5.0, points = 2, spacing = "log" }}
standoff = {{ from = 40.0, to = 150.0, points = 2, spacing = "log" }}
"#,
            if large {
                "large_deflection = true\ninplane_edges = \"immovable\""
            } else {
                ""
            }
        )
    };
    let parse =
        |large: bool| Scenario::parse(std::path::Path::new("ld.toml"), &text(large)).unwrap();
    let (nonlinear, linear) = (parse(true), parse(false));
    let grid = nonlinear.sweep.unwrap();
    let points = sweep::run(&inputs(&nonlinear), &grid, 2, &|_| {}).unwrap();
    let linear_points = sweep::run(&inputs(&linear), &grid, 2, &|_| {}).unwrap();
    let csv = sweep::to_csv(&points, None);
    assert!(csv.starts_with(sweep::CSV_HEADER_LARGE_DEFLECTION), "{csv}");
    let mut brought_back = 0;
    for (p, l) in points.iter().zip(&linear_points) {
        let slope = p
            .largest_slope_rad
            .expect("a large-deflection point has its slope");
        assert!(l.largest_slope_rad.is_none());
        assert!(p.w_max_m <= l.w_max_m * (1.0 + 1e-9), "{p:?} against {l:?}");
        assert_eq!(
            p.invalid_reason.is_some_and(|r| r.large_deflection()),
            slope > undex_daa::model::membrane::MODERATE_ROTATION_LIMIT_RAD
        );
        // Outside the linear deflection bound, inside the membrane model's own.
        if l.invalid_reason.is_some_and(|r| r.large_deflection())
            && !p.invalid_reason.is_some_and(|r| r.large_deflection())
        {
            brought_back += 1;
        }
        // The point is simulate of its charge and standoff, with the membrane.
        let one = Scenario::parse(
            std::path::Path::new("point.toml"),
            &text(true)
                .replace(
                    "charge_mass = 10.0",
                    &format!("charge_mass = {:e}", p.charge_mass_kg),
                )
                .replace("standoff = 20.0", &format!("standoff = {:e}", p.standoff_m)),
        )
        .unwrap();
        let (wave, structure, solver) = one.simulation().unwrap();
        let system = one.system(wave, structure).unwrap();
        let summary = run(&system, &solver, &[], RunControl::default(), |_, _, _| {
            Ok(())
        })
        .unwrap();
        crate::assert_rel!(p.w_max_m, summary.peak_abs_deflection_m, 1e-12);
    }
    assert!(brought_back >= 1, "{points:?}\n{linear_points:?}");
}

/// The failure example (`cfrp_sweep_failure.toml`) on 3 × 3 points, 6 × 6 modes and 1 ms: every
/// point carries the Tsai–Wu verdict over the whole plate; `fails` is the index reaching 1; the
/// index falls with standoff; the map draws the failure boundary. The sweep samples the stresses
/// 64 times per in-air fundamental period: against the same run sampled at every step the peak
/// index is at most 0.5 % lower (on the full example, 144 modes and 5 ms, measured 0.01–0.25 %
/// lower at three points), never higher.
#[test]
fn a_failure_sweep_judges_every_point_over_the_whole_plate() {
    use undex_daa::model::stress::field::{StressField, StressPeaks};
    let text = include_str!("../../examples/scenarios/cfrp_sweep_failure.toml")
        .replace("modes = 12", "modes = 6")
        .replace("duration = 5e-3", "duration = 1e-3")
        .replace(
            "points = 20, spacing = \"log\" }   # kg",
            "points = 3, spacing = \"log\" }   # kg",
        )
        .replace(
            "points = 20, spacing = \"log\" }      # m",
            "points = 3, spacing = \"log\" }      # m",
        );
    let s = Scenario::parse(std::path::Path::new("cfrp_sweep_failure.toml"), &text).unwrap();
    let grid = s.sweep.unwrap();
    let inputs = inputs(&s);
    let verdict = inputs
        .stresses
        .expect("the example gives the lamina strengths");
    let points = sweep::run(&inputs, &grid, 2, &|_| {}).unwrap();
    let csv = sweep::to_csv(&points, inputs.stresses);
    assert!(
        csv.lines()
            .next()
            .unwrap()
            .ends_with(",valid,invalid_reason,max_failure_index,fails")
    );
    let stress = |k: usize| points[k].stress.expect("every point is judged");
    for p in &points {
        let st = p.stress.expect("every point is judged");
        assert_eq!(st.fails, st.max_judged >= 1.0, "{p:?}");
        assert_eq!(st.failure_ratio, st.max_judged);
    }
    assert!(points.iter().any(|p| p.stress.unwrap().fails));
    assert!(points.iter().any(|p| !p.stress.unwrap().fails));
    for c in 0..3 {
        for r in 1..3 {
            assert!(
                stress(3 * c + r).max_judged < stress(3 * c + r - 1).max_judged,
                "the index falls with standoff: {:?}",
                &points[3 * c..3 * c + 3]
            );
        }
    }
    // Every step against the sweep's sampling, at the nearest and the farthest point.
    let field = StressField::new(inputs.plate, inputs.modes_per_direction, verdict, None).unwrap();
    for k in [0, points.len() - 1] {
        let p = &points[k];
        let wave = inputs.constants.wave(p.charge_mass_kg, p.standoff_m);
        let system = undex_daa::model::daa1::ModalSystem::plate(
            inputs.fluid,
            wave,
            inputs.plate,
            inputs.modes_per_direction,
            inputs.added_mass,
        );
        let solver = undex_daa::simulate::Solver {
            output_every: 1,
            ..inputs.solver
        };
        let mut peaks = StressPeaks::default();
        let control = RunControl {
            states: true,
            ..RunControl::default()
        };
        run(&system, &solver, &[], control, |sample, _, w| {
            peaks.observe(&field, sample.t_s, &field.stresses(w));
            Ok(())
        })
        .unwrap();
        let every_step = peaks.judged.unwrap().value;
        let sampled = stress(k).max_judged;
        assert!(
            sampled <= every_step * (1.0 + 1e-12) && sampled >= every_step * (1.0 - 5e-3),
            "point {k}: sampled {sampled} against every step {every_step}"
        );
    }
    let charges = grid.charge_mass_kg.values();
    let standoffs = grid.standoff_m.values();
    let with = undex_daa::report::sweep_map::sweep_svg(
        &points,
        &charges,
        &standoffs,
        "map",
        Some("Tsai–Wu index ≥ 1"),
    );
    assert!(with.contains("failure: Tsai–Wu index = 1"));
    assert!(
        with.contains("stroke=\"#6a1b9a\" stroke-width=\"3\""),
        "the boundary is drawn"
    );
    let without =
        undex_daa::report::sweep_map::sweep_svg(&points, &charges, &standoffs, "map", None);
    assert!(!without.contains("failure: "));
}

/// A sweep with strengths on a plate with rotary inertia is refused before any point runs,
/// naming the field once (the error chain does not repeat its source).
#[test]
fn a_failure_sweep_with_rotary_inertia_is_refused_naming_the_field_once() {
    let text = include_str!("../../examples/scenarios/cfrp_sweep_failure.toml")
        .replace("modes = 12", "modes = 2\nrotary_inertia = true");
    let s = Scenario::parse(std::path::Path::new("rotary.toml"), &text).unwrap();
    let err = sweep::run(&inputs(&s), &s.sweep.unwrap(), 2, &|_| {}).unwrap_err();
    let message = format!("{:#}", anyhow::Error::from(err));
    assert_eq!(
        message.matches("structure.rotary_inertia").count(),
        1,
        "{message}"
    );
}

/// Issue 41: a sweep marks the points too near the charge (`near_field`, `similitude_range`) and
/// gives each point's lowest total pressure at the plate centre, the value `simulate` of that
/// point reports: 10 kg at 0.05 m from the 0.1 m CFRP plate fails both far-field bounds, at
/// 20 m neither; the centre's pressure goes below zero at both (the nonphysical suction of
/// Sec. 5.2.2).
#[test]
fn a_sweep_marks_the_near_field_and_gives_the_lowest_total_pressure() {
    let text = include_str!("../../examples/scenarios/cfrp_sweep.toml")
        .replace("modes = 12", "modes = 3")
        .replace("duration = 5e-3", "duration = 1e-3");
    let grid = "[sweep]\ncharge_mass = { from = 10.0, to = 10.0, points = 1 }\nstandoff = { from = 0.05, to = 20.0, points = 2 }\n";
    let text = format!("{}{grid}", &text[..text.find("\n[sweep]\n").unwrap() + 1]);
    let s = Scenario::parse(std::path::Path::new("near.toml"), &text).unwrap();
    let points = sweep::run(&inputs(&s), &s.sweep.unwrap(), 1, &|_| {}).unwrap();
    let labels: Vec<String> = points.iter().map(|p| p.invalid_label()).collect();
    assert!(
        labels[0].contains("near_field+similitude_range") && !labels[1].contains("near"),
        "{labels:?}"
    );
    let csv = sweep::to_csv(&points, None);
    assert!(csv.lines().nth(1).unwrap().ends_with(&labels[0]), "{csv}");
    for p in &points {
        assert!(p.min_p_total_pa < 0.0, "{p:?}");
        // simulate of that point, at every step: its pressure record is the sweep's sampling
        // or finer, so its minimum is at or below the sweep's.
        let one = Scenario::parse(
            std::path::Path::new("point.toml"),
            &text.replace("standoff = 20.0", &format!("standoff = {:e}", p.standoff_m)),
        )
        .unwrap();
        let (wave, structure, solver) = one.simulation().unwrap();
        let system = one.system(wave, structure).unwrap();
        let every = undex_daa::simulate::Solver {
            output_every: 1,
            ..solver
        };
        let summary = run(
            &system,
            &every,
            &[],
            RunControl::default(),
            |_, _, _| Ok(()),
        )
        .unwrap();
        let lowest = summary.pressure.min_pa;
        assert!(
            lowest <= p.min_p_total_pa && lowest >= 1.05 * p.min_p_total_pa,
            "every step {lowest} against the sweep's {}",
            p.min_p_total_pa
        );
    }
}

/// `solver.approach = "by_region"` in `sweep`: every point is answered by the model of its
/// region (Sec. 5.2.2) with the peak that model's own sweep gives there, the band's points by
/// the larger of the two with their spread; τ/T0 is an invalid reason only outside the
/// answering model's region; the CSV gains `approach,model_spread`. On the steel panel of the
/// README (τ/T0 ≈ 0.1, the two-step's region) and the CFRP example (DAA1's region and the band).
#[test]
fn by_region_answers_every_point_with_the_model_of_its_region() {
    use undex_daa::model::two_step::{Approach, Region};
    let panel = include_str!("../../examples/scenarios/my_panel.toml").to_string()
        + "\n[sweep]\ncharge_mass = { from = 1.0, to = 100.0, points = 3, spacing = \"log\" }\nstandoff = { from = 5.0, to = 50.0, points = 3, spacing = \"log\" }\n";
    let cfrp = example();
    let panel = Scenario::parse(std::path::Path::new("panel.toml"), &panel).unwrap();
    let mut regions_seen = Vec::new();
    for s in [&cfrp, &panel] {
        let grid = s.sweep.unwrap();
        let base = inputs(s);
        let run_with = |approach| {
            sweep::run(
                &SweepInputs {
                    approach,
                    ..base.clone()
                },
                &grid,
                2,
                &|_| {},
            )
            .unwrap()
        };
        let (daa1, two_step, by_region) = (
            run_with(Approach::Daa1),
            run_with(Approach::TwoStep),
            run_with(Approach::ByRegion),
        );
        for ((d, t), b) in daa1.iter().zip(&two_step).zip(&by_region) {
            let region = Region::of(b.tau_over_t0);
            regions_seen.push(region);
            assert_eq!(b.answered_by, Some(region));
            let expected = match region {
                Region::Daa1 => d.w_max_m,
                Region::TwoStep => t.w_max_m,
                Region::Band => d.w_max_m.max(t.w_max_m),
            };
            assert_eq!(b.w_max_m, expected, "{b:?}");
            let spread = (d.w_max_m - t.w_max_m).abs() / d.w_max_m.max(t.w_max_m);
            assert_eq!(b.model_spread, (region == Region::Band).then_some(spread));
            let outside = match region {
                Region::Daa1 => b.tau_over_t0 < 2.1,
                Region::TwoStep => b.tau_over_t0 >= 0.57,
                Region::Band => false,
            };
            assert!(!outside);
            assert!(
                !b.invalid_reason.is_some_and(|r| r.outside_region()),
                "{b:?}"
            );
            assert_eq!(d.answered_by, None, "the default approach adds no column");
        }
        let csv = sweep::to_csv(&by_region, None);
        assert!(
            csv.lines()
                .next()
                .unwrap()
                .ends_with("valid,invalid_reason,approach,model_spread"),
            "{csv}"
        );
        // Forced, the two-step outside its region is marked by the τ/T0 bound.
        for t in &two_step {
            assert_eq!(
                t.invalid_reason
                    .is_some_and(|r| r.label(false).contains("two_step_range")),
                t.tau_over_t0 >= 0.57,
                "{t:?}"
            );
        }
    }
    for region in [Region::Daa1, Region::TwoStep, Region::Band] {
        assert!(
            regions_seen.contains(&region),
            "{region:?} not on the grids"
        );
    }
}
