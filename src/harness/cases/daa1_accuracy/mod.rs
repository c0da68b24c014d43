//! Beyond the paper: how good is DAA1? The paper validates its closed-form DAA1 against
//! LS-DYNA/USA, which uses the same approximation; here DAA1 is measured against exact linear
//! acoustics where that exists, the plate set in an infinite rigid baffle
//! ([`crate::model::fluid::retarded`]). First configuration: the Sec. 3.1 rigid plate (its size
//! a = b = 167 mm, the paper's spring reading gated by the `rigid_plate` case), under the
//! paper's wave, baffled:
//!
//! - exact acoustics (the retarded Rayleigh integral averaged over the plate);
//! - DAA1 baffled with the exact (piston) added mass, and with the paper's Mf/ms = 6.25;
//! - for contrast, the paper's isolated plate (DAA1, Mf/ms = 6.25).
//!
//! The paper's sentence that Eq. (5) "approaches exactness in both high and low frequencies"
//! becomes two checks, the early-time and the late-time limits, and the error in between is
//! measured on the peak deflection and by the Sprague–Geers and Russell metrics.
//!
//! Then the steel plate under the Sec. 3.2 step load and the CFRP plate under the Sec. 3.3 wave,
//! each baffled, on the modal retarded kernels (`plates.rs`).

use crate::harness::HarnessError;
use crate::harness::compare::{Check, CheckList, Expected, Kind, Tolerance, slug};
use crate::harness::curves::{Curve, metrics_table};
use crate::harness::figure::{Figure, Panel, Series, history_series};
use crate::harness::output::Table;
use crate::harness::{Block, CaseOutput, Section};
use crate::model::daa1::ModalSystem;
use crate::model::fluid::rayleigh::piston_added_mass_kg_per_m2;
use crate::model::fluid::retarded::{RetardedSample, kernel_pa_s_per_m};
use crate::model::load::incident::IncidentWave;
use crate::numfmt::{percent, sig};
use crate::paper::{self, Paper};
use crate::reference::ReferenceStore;
use crate::schemes::Scheme;
use crate::simulate::{History, simulate, solver};

mod plates;

/// The table of peak deflection and time of peak of each model against exact acoustics.
fn peak_table(
    first_column: &str,
    (w_exact, t_exact): (f64, f64),
    models: impl Iterator<Item = (String, (f64, f64))>,
) -> Table {
    let mut table = Table::new(&[
        first_column,
        "peak w [mm]",
        "vs exact",
        "time of peak [ms]",
        "vs exact",
    ]);
    table.row(vec![
        "exact acoustics, baffled".into(),
        sig(w_exact * 1e3, 4),
        "—".into(),
        sig(t_exact * 1e3, 4),
        "—".into(),
    ]);
    for (label, (w, t)) in models {
        table.row(vec![
            label,
            sig(w * 1e3, 4),
            percent((w - w_exact) / w_exact),
            sig(t * 1e3, 4),
            percent((t - t_exact) / t_exact),
        ]);
    }
    table
}

/// The cavitation comparison runs over the paper's 4 ms of Fig. 3, where the cut-off comes.
const CAVITATION_DURATION_S: f64 = 4e-3;

pub const NAME: &str = "daa1_accuracy";
pub const TITLE: &str = "How good is DAA1? Against exact acoustics (beyond the paper)";

const TIME_STEP_S: f64 = 1e-7;
const DURATION_S: f64 = 2e-3;
/// Declared before the first run: DAA1 with the exact added mass within 5 % of exact acoustics
/// on the peak deflection (DAA1 is exact at both ends, so the error in between is expected to be
/// a few per cent).
const PEAK_ACCURACY: f64 = 0.05;
/// Late time under a step load: both must reach the static deflection 2P0/K; 0.2 s of
/// radiation damping leaves the oscillation below 1e-3 of it.
const STATIC_ACCURACY: f64 = 1e-3;
const LATE_S: f64 = 0.2;

fn exact_history(wave: &IncidentWave, dt: f64, duration: f64) -> Vec<RetardedSample> {
    paper::rigid_plate_exact_acoustics(wave, dt, duration)
}

fn daa1(wave: IncidentWave, exact_added_mass: bool, baffled: bool) -> ModalSystem {
    let mut p = paper::rigid_plate(paper::rigid_plate_spring_readings()[0].1);
    if exact_added_mass {
        let a = paper::RIGID_PLATE_SIDE_M;
        p.added_mass_kg_per_m2 = piston_added_mass_kg_per_m2(&paper::RIGID_PLATE_WATER, a, a);
    }
    let s = ModalSystem::rigid(paper::RIGID_PLATE_WATER, wave, &p);
    if baffled { s.baffled() } else { s }
}

fn run_daa1(system: &ModalSystem, dt: f64, duration: f64) -> Result<History, HarnessError> {
    Ok(simulate(system, &solver(Scheme::Exact, dt, duration), &[])?)
}

pub fn run(store: &ReferenceStore) -> Result<CaseOutput, HarnessError> {
    let mut checks = CheckList::new(NAME);
    let (rigid, rigid_figure) = rigid_section(&mut checks)?;
    let mut sections = vec![rigid];
    let mut figures = vec![rigid_figure];
    plate_sections(store, &mut checks, &mut sections, &mut figures)?;
    Ok(CaseOutput {
        name: NAME.into(),
        title: TITLE.into(),
        reproduces: "Beyond the paper: DAA1 (Eq. (5)) measured against exact linear acoustics of the baffled plate (the retarded Rayleigh integral): the Sec. 3.1 rigid plate, the Sec. 3.2 steel plate and the Sec. 3.3 CFRP plate; the isolated configuration of the paper for contrast.".into(),
        checks: checks.records,
        sections,
        figures,
        notes: vec![
            "The plates are compared on 3 × 3 odd modes (the paper's M = 3, Sec. 4.3), exact acoustics and DAA1 alike; the pressures are modal sums at the centre, converged in the modes more slowly than the deflection.".into(),
        ],
        ..CaseOutput::default()
    })
}

/// The Sec. 3.1 rigid plate, baffled: the early kernel, the peak against exact acoustics, the
/// late time, cavitation; its section and figure.
fn rigid_section(checks: &mut CheckList) -> Result<(Section, Figure), HarnessError> {
    let wave = paper::rigid_plate_wave();
    let fluid = paper::RIGID_PLATE_WATER;
    let a = paper::RIGID_PLATE_SIDE_M;
    let rho_c = fluid.impedance_pa_s_per_m();

    // The two limits DAA1 is built on, in the exact kernel itself.
    checks.add(Kind::Verification, "rigid/early_kernel", Check {
        name: "early time: the exact radiation kernel starts at ρw·cw, DAA1's plane-wave limit".into(),
        source: "exact solution: h(0) of the retarded Rayleigh integral averaged over the plate (src/model/fluid/retarded.rs) against ρw·cw; Eq. (5) at high frequency".into(),
        computed: kernel_pa_s_per_m(&fluid, a, a, 0.0),
        reference: rho_c,
        unit: "Pa·s/m".into(),
        tolerance: Tolerance::relative(1e-12, "both closed form: rounding"),
        ..Check::default()
    });

    let exact = exact_history(&wave, TIME_STEP_S, DURATION_S);
    let baffled_exact_mf = run_daa1(&daa1(wave, true, true), TIME_STEP_S, DURATION_S)?;
    let baffled_paper_mf = run_daa1(&daa1(wave, false, true), TIME_STEP_S, DURATION_S)?;
    let isolated = run_daa1(&daa1(wave, false, false), TIME_STEP_S, DURATION_S)?;

    let exact_curve = Curve::new(
        exact.iter().map(|s| s.t_s).collect(),
        exact.iter().map(|s| s.w_m).collect(),
    );
    let curve = |h: &History| {
        Curve::new(
            h.samples.iter().map(|s| s.t_s).collect(),
            h.samples.iter().map(|s| s.w_m).collect(),
        )
    };
    let (w_exact, t_exact) = exact_curve.peak();
    let models = [
        ("DAA1 baffled, exact added mass", &baffled_exact_mf),
        ("DAA1 baffled, paper's Mf/ms = 6.25", &baffled_paper_mf),
        ("DAA1 isolated (the paper's model), Mf/ms = 6.25", &isolated),
    ];
    let table = peak_table(
        "model (rigid plate, Sec. 3.1)",
        (w_exact, t_exact),
        models
            .iter()
            .map(|(label, h)| (label.to_string(), curve(h).peak())),
    );
    let (w_daa1, _) = curve(&baffled_exact_mf).peak();
    checks.add(Kind::BeyondThePaper, "rigid/daa1_peak", Check {
        name: "DAA1 baffled with the exact added mass: peak deflection against exact acoustics".into(),
        source: "exact solution: the retarded Rayleigh integral of the baffled rigid plate (src/model/fluid/retarded.rs, Δt = 0.1 µs, second order); DAA1 with the exact integrator".into(),
        computed: w_daa1,
        reference: w_exact,
        unit: "m".into(),
        tolerance: Tolerance::relative(PEAK_ACCURACY, "declared before the run: DAA1 is exact at both ends, a few per cent expected in between"),
        ..Check::default()
    });

    rigid_late_time_checks(checks, &wave)?;
    let (cavitation_table, cavitation_note) = cavitation_comparison(checks, &wave)?;

    let (metrics, metrics_note) = metrics_table(&[
        (
            "exact → DAA1 baffled, exact added mass",
            &exact_curve,
            &curve(&baffled_exact_mf),
        ),
        (
            "exact → DAA1 baffled, Mf/ms = 6.25",
            &exact_curve,
            &curve(&baffled_paper_mf),
        ),
        (
            "exact → DAA1 isolated, Mf/ms = 6.25",
            &exact_curve,
            &curve(&isolated),
        ),
    ]);

    let (pressure_metrics, _) = metrics_table(&[(
        "exact → DAA1 baffled, exact added mass",
        &Curve::new(
            exact.iter().map(|s| s.t_s).collect(),
            exact.iter().map(|s| s.p_total_pa).collect(),
        ),
        &Curve::new(
            baffled_exact_mf.samples.iter().map(|s| s.t_s).collect(),
            baffled_exact_mf
                .samples
                .iter()
                .map(|s| s.p_total_pa)
                .collect(),
        ),
    )]);

    let figure = rigid_figure(&exact, &models);
    let section = Section::new(
        "The Sec. 3.1 rigid plate, baffled",
        vec![
            Block::Table(table),
            Block::Text(format!(
                "\nDAA1 interpolates between ρw·cw at early times and the added mass at late times; with the exact (piston) added mass its peak is {} from exact acoustics. The baffle, not DAA1, is what separates the paper's isolated plate from this configuration.\n",
                percent((w_daa1 - w_exact) / w_exact)
            )),
            Block::Table(metrics),
            Block::Text(metrics_note),
            Block::Text("\nThe plate-averaged total pressure 2Pi + p̄_r:\n".into()),
            Block::Table(pressure_metrics),
            Block::Text(cavitation_note),
            Block::Table(cavitation_table),
        ],
    );
    Ok((section, figure))
}

/// Late time: a step load, both to the static deflection 2P0/K.
fn rigid_late_time_checks(checks: &mut CheckList, wave: &IncidentWave) -> Result<(), HarnessError> {
    let p0 = wave.peak_pressure_pa();
    let step = IncidentWave::Step {
        peak_pressure_pa: p0,
    };
    let k = paper::rigid_plate(paper::rigid_plate_spring_readings()[0].1).areal_stiffness_n_per_m3;
    let static_w = 2.0 * p0 / k;
    let exact_late = exact_history(&step, 1e-6, LATE_S);
    let daa1_late = run_daa1(&daa1(step, true, true), 1e-6, LATE_S)?;
    let w_exact_late = exact_late.last().map_or(f64::NAN, |s| s.w_m);
    let w_daa1_late = daa1_late.samples.last().map_or(f64::NAN, |s| s.w_m);
    for (label, w) in [("exact acoustics", w_exact_late), ("DAA1", w_daa1_late)] {
        checks.add(Kind::Verification, format!("rigid/static/{}", slug(label)), Check {
            name: format!("late time: {label} reaches the static deflection 2P0/K under a step load"),
            source: format!("exact solution: static equilibrium of the baffled plate, 2P0/K, at t = {LATE_S} s"),
            computed: w,
            reference: static_w,
            unit: "m".into(),
            tolerance: Tolerance::relative(STATIC_ACCURACY, "0.2 s of radiation damping leaves the oscillation below 1e-3 of the static deflection"),
            expected: Expected::Pass,
            ..Check::default()
        });
    }
    Ok(())
}

/// The rigid plate's deflection: exact acoustics and every DAA1 model.
fn rigid_figure(exact: &[RetardedSample], models: &[(&str, &History); 3]) -> Figure {
    let exact_series = Series {
        label: "exact acoustics, baffled".into(),
        points: exact
            .iter()
            .step_by(10)
            .map(|s| (s.t_s * 1e3, s.w_m * 1e3))
            .collect(),
        markers: false,
        point_labels: Vec::new(),
    };
    let mut series = vec![exact_series];
    for &(label, h) in models {
        series.push(history_series(label, h, |s| s.w_m * 1e3));
    }
    Figure::new(
        "daa1_accuracy_rigid.svg",
        "How good is DAA1? The Sec. 3.1 rigid plate in an infinite baffle: exact acoustics against DAA1 (exact and the paper's added mass), and the paper's isolated plate",
        vec![Panel {
            title: "rigid plate, P0 = 75 MPa, τ = 0.21 ms".into(),
            x_label: "t [ms]".into(),
            y_label: "w [mm]".into(),
            series,
        }],
        1,
    )
}

/// The steel and CFRP plates of Secs. 3.2 and 3.3, baffled, side by side: their checks,
/// sections and figures appended in this order.
fn plate_sections(
    store: &ReferenceStore,
    checks: &mut CheckList,
    sections: &mut Vec<Section>,
    figures: &mut Vec<Figure>,
) -> Result<(), HarnessError> {
    let paper_data = Paper::load(store)?;
    let configurations = [
        plates::PlateConfiguration {
            label: "steel plate under the step load (Sec. 3.2)",
            short: "steel",
            short_title: "Steel, step 2.5 MPa",
            plate: paper_data.steel_plate(paper::THICK_SIDE_M),
            wave: paper::steel_step_wave(),
            duration_s: 1e-3,
            figure_file: "daa1_accuracy_steel.svg",
            check_kernel_limits: true,
        },
        plates::PlateConfiguration {
            label: "CFRP plate under the exponential wave (Sec. 3.3)",
            short: "CFRP",
            short_title: "CFRP, exponential wave",
            plate: paper_data.cfrp_plate(
                paper::THICK_SIDE_M,
                crate::model::readings::CfrpStacking::default(),
            ),
            wave: paper::cfrp_exponential_wave(),
            duration_s: 2e-3,
            figure_file: "daa1_accuracy_cfrp.svg",
            // The same 0.1 m square as the steel plate: the same kernels, checked there.
            check_kernel_limits: false,
        },
    ];
    // The two plates are independent: run side by side, their checks, sections and figures
    // kept in this order (they share the kernels of the 0.1 m square, computed once).
    let threads = std::thread::available_parallelism().map_or(1, |n| n.get());
    let plates = crate::parallel::try_map(configurations.len(), threads, &|i| {
        let mut own = CheckList::new(NAME);
        plates::plate_section(
            &mut own,
            &crate::model::fluid::Fluid::SEA_WATER,
            &configurations[i],
            TIME_STEP_S,
            PEAK_ACCURACY,
            STATIC_ACCURACY,
        )
        .map(|(section, figure)| (own, section, figure))
    })?;
    for (own, section, figure) in plates {
        checks.records.extend(own.records);
        sections.push(section);
        figures.push(figure);
    }
    Ok(())
}

/// The rigid plate with cavitation (the total pressure limited at zero, Sec. 3.1) under exact
/// acoustics and under DAA1, baffled: the time of the first cut-off as a check (the same 5 % as
/// the peak, declared with it), and the histories' Sprague–Geers C over 4 ms.
fn cavitation_comparison(
    checks: &mut CheckList,
    wave: &IncidentWave,
) -> Result<(Table, String), HarnessError> {
    let p = paper::rigid_plate(paper::rigid_plate_spring_readings()[0].1);
    let a = paper::RIGID_PLATE_SIDE_M;
    let steps = (CAVITATION_DURATION_S / TIME_STEP_S).round() as usize;
    let exact = crate::model::fluid::retarded::RetardedSystem::rigid(
        &paper::RIGID_PLATE_WATER,
        p.areal_mass_kg_per_m2,
        p.areal_stiffness_n_per_m3,
        a,
        a,
        TIME_STEP_S,
    )
    .response_with(wave, steps, true, &|_| {});
    let exact_cut = exact
        .iter()
        .find(|s| s.cavitating)
        .map_or(f64::NAN, |s| s.t_s);
    let exact_curve = Curve::new(
        exact.iter().map(|s| s.t_s).collect(),
        exact.iter().map(|s| s.w_m).collect(),
    );
    let mut cavitating = solver(Scheme::Exact, TIME_STEP_S, CAVITATION_DURATION_S);
    cavitating.cavitation = true;
    let mut table = Table::new(&[
        "model, with cavitation (rigid plate, 4 ms)",
        "first cut-off [ms]",
        "vs exact",
        "S&G C of w against exact",
    ]);
    table.row(vec![
        "exact acoustics, baffled".into(),
        sig(exact_cut * 1e3, 4),
        "—".into(),
        "—".into(),
    ]);
    let mut daa1_cut = f64::NAN;
    for (label, exact_added_mass) in [
        ("DAA1 baffled, exact added mass", true),
        ("DAA1 baffled, paper's Mf/ms = 6.25", false),
    ] {
        let h = simulate(&daa1(*wave, exact_added_mass, true), &cavitating, &[])?;
        let cut = h.first_cavitation_s.unwrap_or(f64::NAN);
        if exact_added_mass {
            daa1_cut = cut;
        }
        let curve = Curve::new(
            h.samples.iter().map(|s| s.t_s).collect(),
            h.samples.iter().map(|s| s.w_m).collect(),
        );
        table.row(vec![
            label.into(),
            sig(cut * 1e3, 4),
            percent((cut - exact_cut) / exact_cut),
            sig(
                crate::harness::curves::metrics(&exact_curve, &curve).sg_comprehensive,
                3,
            ),
        ]);
    }
    checks.add(Kind::BeyondThePaper, "rigid/cavitation_cutoff", Check {
        name: "with cavitation: DAA1 baffled (exact added mass), time of the first cut-off against exact acoustics".into(),
        source: "exact solution: the retarded Rayleigh integral of the baffled rigid plate with the total pressure limited at zero (src/model/fluid/retarded.rs); DAA1 with the same limit (Sec. 3.1)".into(),
        computed: daa1_cut,
        reference: exact_cut,
        unit: "s".into(),
        tolerance: Tolerance::relative(PEAK_ACCURACY, "the 5 % declared for the peak: the same cut-off in both, DAA1 exact at both ends"),
        ..Check::default()
    });
    let (_, t_peak) = exact_curve.peak();
    let timing = if exact_cut > t_peak {
        format!(
            "the baffled plate first cavitates at {} ms, after its peak at {} ms, so the peak is unchanged",
            sig(exact_cut * 1e3, 3),
            sig(t_peak * 1e3, 3)
        )
    } else {
        format!(
            "the baffled plate first cavitates at {} ms, before its peak at {} ms",
            sig(exact_cut * 1e3, 3),
            sig(t_peak * 1e3, 3)
        )
    };
    Ok((
        table,
        format!(
            "\nWith cavitation, the total pressure limited at zero whenever it would be negative (the paper's treatment, Sec. 3.1) in both models; {timing}:\n"
        ),
    ))
}
