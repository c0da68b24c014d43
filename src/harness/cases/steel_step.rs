//! Sec. 3.2, Fig. 4 and Sec. 4.3, Fig. 7: simply-supported steel plate (Table 1, a = b = 100 mm)
//! under a 2.5 MPa step load, 36 modes (M = N = 6), Greenspon added mass, no cavitation; Taylor
//! 1D rigid (spring K = ms·ω11²) and Taylor 2D (every mode, no added mass); and the sensitivity
//! to the number of modes M = N = 3, 6, 12, 30.

use crate::harness::HarnessError;
use crate::harness::added_mass_study::{TABLE_NOTE, added_mass_study};
use crate::harness::claims::{Claim, Untestable};
use crate::harness::compare::{Check, CheckList, Expected, Kind, Relation, Tolerance};
use crate::harness::curves::{Curve, history_curve, metrics, metrics_table};
use crate::harness::figure::{Figure, Panel, Series, history_series};
use crate::harness::parting::parting_check;
use crate::harness::prose::Prose;
use crate::harness::slots::{FigureSlot, figure_slot_checks, read_digitized_first};
use crate::harness::{Block, CaseOutput, Section, Table};
use crate::model::daa1::ModalSystem;
use crate::model::fluid::Fluid;
use crate::model::fluid::added_mass::AddedMassModel;
use crate::model::plate::{Mode, Plate};
use crate::numfmt::{percent, sig};
use crate::paper::{self, Paper};
use crate::reference::ReferenceStore;
use crate::schemes::Scheme;
use crate::simulate::{History, Sample, simulate, solver};

/// The digitized LS-DYNA/USA curves this case compares with, in the order of its curves.
const SLOTS: [FigureSlot; 4] = [
    FigureSlot::new("Fig. 4(a)", "LS-DYNA/USA (DAA1)", "fig4a_lsdyna"),
    FigureSlot::new("Fig. 4(b)", "LS-DYNA/USA (DAA1)", "fig4b_lsdyna"),
    FigureSlot::new("Fig. 4(c)", "LS-DYNA/USA (DAA1)", "fig4c_lsdyna"),
    FigureSlot::new("Fig. 4(d)", "LS-DYNA/USA (DAA1)", "fig4d_lsdyna"),
];

pub const NAME: &str = "steel_step";
pub const TITLE: &str = "Secs. 3.2 and 4.3, Figs. 4 and 7: steel plate under a step load";

const TIME_STEP_S: f64 = paper::TIME_STEP_S;
const DURATION_S: f64 = 1e-3;
/// Sec. 3.2: "36 modal participation terms, i.e., m, n = 1, 3, 5, …, 11 (or M = N = 6)".
const MODES: u32 = 6;
/// Fig. 7 compares M = N = 3, 6, 12 and 30 (Sec. 4.3).
const MODE_COUNTS: [u32; 4] = [3, 6, 12, 30];

fn run_scheme(system: &ModalSystem, scheme: Scheme) -> Result<History, HarnessError> {
    Ok(simulate(
        system,
        &solver(scheme, TIME_STEP_S, DURATION_S),
        &[],
    )?)
}

/// The Fig. 7 study: one run per mode count, the table of its peaks and the two worst measures.
struct ModeStudy {
    runs: Vec<(u32, History)>,
    table: Table,
    /// The mode count below the finest whose peak deflection is farthest from the finest's, and
    /// that peak [m].
    farthest_peak: (u32, f64),
    /// The finest mode count's peak deflection [m].
    finest_peak_m: f64,
    worst_sprague_geers: f64,
}

fn mode_study(plate: &Plate, p0: f64) -> Result<ModeStudy, HarnessError> {
    let wave = paper::steel_step_wave();
    let runs = MODE_COUNTS
        .iter()
        .map(|&m| {
            let sys =
                ModalSystem::plate(Fluid::SEA_WATER, wave, plate, m, AddedMassModel::Greenspon);
            Ok((m, run_scheme(&sys, Scheme::Nsfd)?))
        })
        .collect::<Result<Vec<_>, HarnessError>>()?;
    let finest = &runs[runs.len() - 1];
    let (w_fine, _) = finest.1.peak_deflection();
    let mut table = Table::new(&[
        "M = N",
        "modes",
        "peak w [mm]",
        &format!("change vs M = {}", finest.0),
        "Ps(0)/P0 at centre",
        &format!("Sprague–Geers C of w(t) vs M = {}", finest.0),
    ]);
    let (mut farthest_peak, mut worst_sprague_geers) = ((finest.0, w_fine), 0.0f64);
    for (m, h) in &runs {
        let (w, _) = h.peak_deflection();
        let change = (w - w_fine) / w_fine;
        let c = metrics(
            &history_curve(&finest.1, |s| s.w_m),
            &history_curve(h, |s| s.w_m),
        )
        .sg_comprehensive;
        if *m < finest.0 {
            if (w - w_fine).abs() > (farthest_peak.1 - w_fine).abs() {
                farthest_peak = (*m, w);
            }
            worst_sprague_geers = worst_sprague_geers.max(c);
        }
        table.row(vec![
            m.to_string(),
            (m * m).to_string(),
            sig(w * 1e3, 5),
            percent(change),
            sig(h.samples[0].p_scattered_pa / p0, 4),
            sig(c, 3),
        ]);
    }
    Ok(ModeStudy {
        runs,
        table,
        farthest_peak,
        finest_peak_m: w_fine,
        worst_sprague_geers,
    })
}

/// Fig. 4 (DAA1 and Taylor 1D / 2D) with its LS-DYNA/USA slots, and Fig. 7 (mode counts).
fn figures(
    daa1: &History,
    taylor1d: &History,
    taylor2d: &History,
    runs: &[(u32, History)],
    p0: f64,
) -> (Vec<Figure>, Vec<(FigureSlot, Curve)>) {
    // Plotted in display units; the slots compare in SI (the pressure normalized by P0).
    let plotted = |s: &Sample, k: usize| match k {
        0 => s.w_m * 1e3,
        1 => s.v_m_per_s,
        2 => s.a_m_per_s2 * 1e-3,
        _ => s.p_total_pa / p0,
    };
    let si = |s: &Sample, k: usize| match k {
        0 => s.w_m,
        1 => s.v_m_per_s,
        2 => s.a_m_per_s2,
        _ => s.p_total_pa / p0,
    };
    let titles = [
        ("Fig. 4(a) central deflection", "w [mm]"),
        ("Fig. 4(b) velocity", "v [m/s]"),
        ("Fig. 4(c) acceleration", "a [km/s²]"),
        ("Fig. 4(d) normalized total pressure", "P_tot/P0 [-]"),
    ];
    let mut panels = Vec::new();
    let mut slots = Vec::new();
    for (k, (title, unit)) in titles.iter().enumerate() {
        panels.push(Panel {
            title: (*title).into(),
            x_label: "t [ms]".into(),
            y_label: (*unit).into(),
            series: vec![
                history_series("DAA1 (NSFD), 36 modes", daa1, |s| plotted(s, k)),
                history_series("Taylor 1D rigid", taylor1d, |s| plotted(s, k)),
                history_series("Taylor 2D", taylor2d, |s| plotted(s, k)),
            ],
        });
        slots.push((SLOTS[k].clone(), history_curve(daa1, |s| si(s, k))));
    }
    // Fig. 7: the histories of all mode counts lie on top of each other, so the figure also
    // shows each one's difference from the finest.
    let (m_fine, finest) = &runs[runs.len() - 1];
    let coarser = &runs[..runs.len() - 1];
    let difference = |label: String, h: &History, f: &dyn Fn(&Sample) -> f64| Series {
        label,
        points: h
            .samples
            .iter()
            .zip(&finest.samples)
            .map(|(s, r)| (s.t_s * 1e3, f(s) - f(r)))
            .collect(),
        markers: false,
        point_labels: Vec::new(),
    };
    let fig7 = vec![
        Panel {
            title: "Fig. 7(a) central deflection vs number of modes".into(),
            x_label: "t [ms]".into(),
            y_label: "w [mm]".into(),
            series: runs
                .iter()
                .map(|(m, h)| history_series(&format!("M = N = {m}"), h, |s| s.w_m * 1e3))
                .collect(),
        },
        Panel {
            title: format!("Fig. 7(a) difference from M = N = {m_fine}"),
            x_label: "t [ms]".into(),
            y_label: format!("w − w(M = {m_fine}) [µm]"),
            series: coarser
                .iter()
                .map(|(m, h)| difference(format!("M = N = {m}"), h, &|s| s.w_m * 1e6))
                .collect(),
        },
        Panel {
            title: "Fig. 7(b) normalized scattered pressure".into(),
            x_label: "t [ms]".into(),
            y_label: "P_s/P0 [-]".into(),
            series: runs
                .iter()
                .map(|(m, h)| history_series(&format!("M = N = {m}"), h, |s| s.p_scattered_pa / p0))
                .collect(),
        },
        Panel {
            title: format!("Fig. 7(b) difference from M = N = {m_fine}"),
            x_label: "t [ms]".into(),
            y_label: format!("P_s/P0 − P_s/P0(M = {m_fine}) [-]"),
            series: coarser
                .iter()
                .map(|(m, h)| difference(format!("M = N = {m}"), h, &|s| s.p_scattered_pa / p0))
                .collect(),
        },
    ];
    (
        vec![
            Figure::new(
                "fig4_steel_step.svg",
                "Fig. 4 — steel plate, 2.5 MPa step: DAA1 (36 modes) and Taylor 1D / 2D",
                panels,
                2,
            ),
            Figure::new(
                "fig7_mode_sensitivity.svg",
                "Fig. 7 — number of modal terms: central deflection and normalized scattered pressure at the centre, and their differences from the finest (M = N = 30)",
                fig7,
                2,
            ),
        ],
        slots,
    )
}

/// The digitized curves (see [`crate::harness::Case::inputs`]).
pub fn read_inputs(store: &ReferenceStore) -> Result<(), HarnessError> {
    read_digitized_first(store, &SLOTS)
}

pub fn run(store: &ReferenceStore) -> Result<CaseOutput, HarnessError> {
    read_digitized_first(store, &SLOTS)?;
    let prose = Prose::load(store)?;
    let plate = Paper::load(store)?.steel_plate(paper::THICK_SIDE_M);
    let wave = paper::steel_step_wave();
    let p0 = wave.peak_pressure_pa();
    let water = Fluid::SEA_WATER;
    let mut checks = CheckList::new(NAME);
    let r = StepRuns::run(&plate)?;
    let StepRuns {
        k11,
        daa1,
        exact,
        taylor1d,
        taylor2d,
    } = &r;
    let k11 = *k11;
    let (w_nsfd, t_nsfd) = daa1.peak_deflection();
    let (w_exact, t_exact) = exact.peak_deflection();
    early_time_checks(&prose, &r, &mut checks)?;
    let study = mode_checks(&plate, p0, &mut checks)?;
    let runs = &study.runs;
    let daa1_w = history_curve(daa1, |s| s.w_m);
    // Beyond the paper: the four added-mass models in the time domain.
    let added_mass = added_mass_study(water, wave, &plate, MODES, DURATION_S)?;
    added_mass.checks(&mut checks, NAME);

    let (mut figures, slots) = figures(daa1, taylor1d, taylor2d, runs, p0);
    figures.push(Figure::new(
        "exact_added_mass_steel_step.svg",
        "Steel plate, 2.5 MPa step, 36 modes: the four added-mass models (exact integrator, Δt = 1 µs)",
        added_mass.panels("steel step", p0),
        2,
    ));
    let slot_table = figure_slot_checks(store, &slots, &mut checks)?;
    let summary = format!(
        "Peak central deflection {} mm at {} ms (NSFD, Δt = 0.1 µs; exact: {} mm at {} ms); w_max/h = {}. \
         Taylor 1D uses K = ms·ω11² = {} N/m³ (in-air fundamental).\n",
        sig(w_nsfd * 1e3, 5),
        sig(t_nsfd * 1e3, 4),
        sig(w_exact * 1e3, 5),
        sig(t_exact * 1e3, 4),
        sig(w_nsfd / plate.thickness_m(), 4),
        sig(k11, 5)
    );
    let (metrics, metrics_note) = metrics_table(&[
        (
            "deflection: exact → NSFD (Δt = 0.1 µs)",
            &history_curve(exact, |s| s.w_m),
            &daa1_w,
        ),
        (
            "deflection: DAA1 → Taylor 1D rigid",
            &daa1_w,
            &history_curve(taylor1d, |s| s.w_m),
        ),
        (
            "deflection: DAA1 → Taylor 2D",
            &daa1_w,
            &history_curve(taylor2d, |s| s.w_m),
        ),
    ]);
    Ok(CaseOutput {
        name: NAME.into(),
        title: TITLE.into(),
        reproduces: "Fig. 4: DAA1 (Eqs. (25a)–(25d), 36 modes, Greenspon) against Taylor 1D and 2D for the steel plate under a 2.5 MPa step; \
                     Fig. 7: the effect of the number of modes on the central deflection and on the scattered pressure."
            .into(),
        checks: checks.records,
        sections: vec![
            Section::new("Results", vec![Block::Text(summary)]),
            Section::new(
                "Model-vs-model curve metrics",
                vec![Block::Table(metrics), Block::Text(metrics_note)],
            ),
            Section::new("Sensitivity to the number of modes (Fig. 7)", vec![Block::Table(study.table)]),
            Section::new(
                "Exact added mass in the time domain (beyond the paper)",
                vec![
                    Block::Text(added_mass.summary()),
                    Block::Table(added_mass.table()),
                    Block::Text(TABLE_NOTE.into()),
                ],
            ),
            Section::new("LS-DYNA/USA curves (validation)", vec![Block::Table(slot_table)]),
        ],
        figures,
        notes: vec!["Taylor's 1D rigid plate for a deformable plate is read as a rigid plate on the spring K = ms·ω11² of the in-air fundamental mode, with no added mass (Df = 0).".into()],
        untestable: vec![Untestable::new(
            "Sec. 3.2",
            "The peak deflection from LS-DYNA/USA (DAA1) evaluated at the center of the steel plate shows 4% discrepancy with respect to the analytical (DAA1) peak value",
            "needs the LS-DYNA/USA curve of Fig. 4(a) (awaiting digitization); our analytical peak is in the Results section",
        )],
        ..CaseOutput::default()
    })
}

/// The case's runs: DAA1 by NSFD and by the exact integrator, Taylor 1D and 2D.
struct StepRuns {
    /// K11 \[N/m³\]: Taylor 1D's spring.
    k11: f64,
    daa1: History,
    exact: History,
    taylor1d: History,
    taylor2d: History,
}

impl StepRuns {
    fn run(plate: &Plate) -> Result<StepRuns, HarnessError> {
        let (wave, water) = (paper::steel_step_wave(), Fluid::SEA_WATER);
        let daa1_sys = ModalSystem::plate(water, wave, plate, MODES, AddedMassModel::Greenspon);
        let daa1 = run_scheme(&daa1_sys, Scheme::Nsfd)?;
        let exact = run_scheme(&daa1_sys, Scheme::Exact)?;
        let k11 = plate.modal_stiffness_n_per_m3(Mode { m: 1, n: 1 });
        let taylor1d = run_scheme(
            &ModalSystem::taylor_rigid(water, wave, plate.areal_mass_kg_per_m2(), k11),
            Scheme::Exact,
        )?;
        let taylor2d = run_scheme(
            &ModalSystem::taylor_plate(water, wave, plate, MODES),
            Scheme::Exact,
        )?;
        Ok(StepRuns {
            k11,
            daa1,
            exact,
            taylor1d,
            taylor2d,
        })
    }
}

/// NSFD against the exact integrator, and Taylor 1D and 2D parting from DAA1 at the stated
/// times.
fn early_time_checks(
    prose: &Prose,
    r: &StepRuns,
    checks: &mut CheckList,
) -> Result<(), HarnessError> {
    let t1d = prose.get("steel_taylor1d_agreement_time")?;
    let t2d = prose.get("steel_taylor2d_agreement_time")?;
    let (daa1, exact, taylor1d, taylor2d) = (&r.daa1, &r.exact, &r.taylor1d, &r.taylor2d);
    let (w_nsfd, _) = daa1.peak_deflection();
    let (w_exact, _) = exact.peak_deflection();
    checks.add(
        Kind::Verification,
        "nsfd_vs_exact",
        Check {
            name: "NSFD peak central deflection within 1 % of the exact solution".into(),
            source: "exact exponential integrator at the same step (exact solution)".into(),
            computed: w_nsfd,
            reference: w_exact,
            unit: "m".into(),
            tolerance: Tolerance::relative(
                0.01,
                "engineering accuracy of a pre-design tool; NSFD is first order (error ∝ Δt)",
            ),
            ..Check::default()
        },
    );
    let daa1_w = history_curve(daa1, |s| s.w_m);
    parting_check(
        checks,
        "prose/taylor1d_parting",
        "Taylor 1D deflection parts from DAA1",
        &daa1_w,
        &history_curve(taylor1d, |s| s.w_m),
        &t1d,
        1e-3,
        |_| Expected::Pass,
        Some(Claim::new(
            "Sec. 3.2",
            "results of Taylor's theory are comparable only up to a certain time step (0.04 ms for 1D theory ...)",
        )),
    );
    parting_check(
        checks,
        "prose/taylor2d_parting",
        "Taylor 2D deflection parts from DAA1",
        &daa1_w,
        &history_curve(taylor2d, |s| s.w_m),
        &t2d,
        1e-3,
        |_| Expected::Pass,
        Some(Claim::new(
            "Sec. 3.2",
            "(... and 0.1 ms for 2D) ... Obviously, 2D theory improves the result in the early-time (up to 0.1 ms)",
        )),
    );
    Ok(())
}

/// Sensitivity to the number of modes (Fig. 7): Sec. 4.3's three claims; returns the study.
fn mode_checks(plate: &Plate, p0: f64, checks: &mut CheckList) -> Result<ModeStudy, HarnessError> {
    let study = mode_study(plate, p0)?;
    let runs = &study.runs;
    let ps0 = |k: usize| (runs[k].1.samples[0].p_scattered_pa / p0 - 1.0).abs();
    checks.add(Kind::Reproduction, "claim/modes_peak", Check {
        name: "peak central deflection almost identical for M = 3, 6, 12 vs 30".into(),
        source: format!("Sec. 4.3: \"using different number of modal terms does not change the results a lot. In fact, the central deflections are almost identical\"; computed: the peak central deflection at M = {}, the farthest of M = 3, 6, 12 from M = 30 (the reference)", study.farthest_peak.0),
        computed: study.farthest_peak.1,
        reference: study.finest_peak_m,
        unit: "m".into(),
        tolerance: Tolerance::relative(0.01, "\"almost identical\" read as within 1 % in peak central deflection"),
        claim: Some(Claim::new("Sec. 4.3", "the central deflections are almost identical")),
        ..Check::default()
    });
    let converges = Claim::new(
        "Sec. 4.3",
        "the overall behavior in the longer time converges regardless of the number of modes (M, N ≥ 3)",
    );
    checks.add(Kind::Reproduction, "claim/modes_history", Check {
        name: "deflection history converges for M >= 3 (Sprague-Geers C vs M = 30)".into(),
        source: converges.cited(),
        computed: study.worst_sprague_geers,
        reference: 0.05,
        unit: "1".into(),
        relation: Relation::AtMost,
        tolerance: Tolerance::absolute(
            0.0,
            "a bound: Sprague–Geers comprehensive error ≤ 0.05 (the largest of M = 3, 6, 12 against M = 30), a close match of two histories",
        ),
        claim: Some(converges),
        ..Check::default()
    });
    checks.add(Kind::Reproduction, "claim/ps0_many_modes", Check {
        name: "Ps(0) = P0 at the centre is approached only with many modes".into(),
        source: "Sec. 4.3: \"The Fourier series decomposition of Ps ... could satisfy such a condition only after taking into account several modes, for instance, M = N = 30\"; |Ps(0)/P0 − 1| at M = 30 against M = 3".into(),
        computed: ps0(runs.len() - 1),
        reference: ps0(0),
        unit: "1".into(),
        relation: Relation::AtMost,
        tolerance: Tolerance::absolute(0.0, "one-sided: the error at M = 30 must be below that at M = 3"),
        claim: Some(Claim::new(
            "Sec. 4.3",
            "The Fourier series decomposition of Ps shown in Eq. (20) could satisfy such a condition only after taking into account several modes, for instance, M = N = 30",
        )),
        ..Check::default()
    });
    Ok(study)
}
