//! Sec. 3.1, Fig. 3: spring-supported rigid plate under a plane exponential wave, DAA1 with and
//! without cavitation, and Taylor (1941). a = b = 167 mm, h = 10 mm, ρs = 1500 kg/m³
//! (ms = 15 kg/m²), Mf/ms = 6.25, ρw = 1000 kg/m³, cw = 1498 m/s, P0 = 75 MPa, τ = 0.21 ms
//! (the problem is built by [`crate::paper::rigid_plate_system`]).
//!
//! The spring is ambiguous: "Four discrete springs possessing equivalent stiffness of
//! K = 4.5 MN/m", while Eq. (3) defines K as an areal stiffness. Three readings are evaluated
//! against the one stated fact that depends on K: the cavitation cut-off "at about 1.4 ms".

use crate::harness::HarnessError;
use crate::harness::claims::{Claim, Untestable};
use crate::harness::compare::{Check, CheckList, Expected, Kind, Relation, Tolerance};
use crate::harness::curves::{Curve, history_curve, metrics_table};
use crate::harness::figure::{Figure, Panel, history_series};
use crate::harness::parting::{parting_check, parting_times};
use crate::harness::prose::{Prose, ProseValue};
use crate::harness::slots::{FigureSlot, figure_slot_checks, read_digitized_first};
use crate::harness::{Block, CaseOutput, Interpretation, ReadingScore, Section};
use crate::model::daa1::ModalSystem;
use crate::model::fluid::rayleigh::piston_added_mass_kg_per_m2;
use crate::model::taylor::cavitation_time_s;
use crate::numfmt::{percent, sig};
use crate::paper;
use crate::reference::ReferenceStore;
use crate::schemes::Scheme;
use crate::simulate::{History, Sample, simulate, solver};

/// The digitized LS-DYNA/USA curves this case compares with, in the order of its curves.
const SLOTS: [FigureSlot; 8] = [
    FigureSlot::new(
        "Fig. 3(a)",
        "LS-DYNA/USA (DAA1) with cavitation",
        "fig3a_lsdyna_cavitation",
    ),
    FigureSlot::new(
        "Fig. 3(a)",
        "LS-DYNA/USA (DAA1) without cavitation",
        "fig3a_lsdyna_no_cavitation",
    ),
    FigureSlot::new(
        "Fig. 3(b)",
        "LS-DYNA/USA (DAA1) with cavitation",
        "fig3b_lsdyna_cavitation",
    ),
    FigureSlot::new(
        "Fig. 3(b)",
        "LS-DYNA/USA (DAA1) without cavitation",
        "fig3b_lsdyna_no_cavitation",
    ),
    FigureSlot::new(
        "Fig. 3(c)",
        "LS-DYNA/USA (DAA1) with cavitation",
        "fig3c_lsdyna_cavitation",
    ),
    FigureSlot::new(
        "Fig. 3(c)",
        "LS-DYNA/USA (DAA1) without cavitation",
        "fig3c_lsdyna_no_cavitation",
    ),
    FigureSlot::new(
        "Fig. 3(d)",
        "LS-DYNA/USA (DAA1) with cavitation",
        "fig3d_lsdyna_cavitation",
    ),
    FigureSlot::new(
        "Fig. 3(d)",
        "LS-DYNA/USA (DAA1) without cavitation",
        "fig3d_lsdyna_no_cavitation",
    ),
];

pub const NAME: &str = "rigid_plate";
pub const TITLE: &str = "Sec. 3.1, Fig. 3: spring-supported rigid plate";

const DURATION_S: f64 = 4e-3;
/// Time step: 0.1 µs, the step of the paper's other cases (Sec. 3.3); the rule of Sec. 2.1 is
/// checked below.
const TIME_STEP_S: f64 = paper::TIME_STEP_S;

fn run_scheme(
    system: &ModalSystem,
    scheme: Scheme,
    cavitation: bool,
) -> Result<History, HarnessError> {
    let mut s = solver(scheme, TIME_STEP_S, DURATION_S);
    s.cavitation = cavitation;
    Ok(simulate(system, &s, &[])?)
}

/// The spring readings, each scored by its cavitation cut-off against the stated time.
fn spring_interpretation(cutoff: &ProseValue) -> Result<Interpretation, HarnessError> {
    let stated = cutoff.si(1e-3);
    let mut readings = Vec::new();
    for (label, k) in paper::rigid_plate_spring_readings() {
        let h = run_scheme(&paper::rigid_plate_system(k), Scheme::Nsfd, true)?;
        let t = h.first_cavitation_s.unwrap_or(DURATION_S);
        let err = (t - stated) / stated;
        let label = match h.first_cavitation_s {
            Some(t) => format!("{label} (cut-off at {} ms)", sig(t * 1e3, 3)),
            None => format!("{label} (no cut-off within 4 ms; scored at 4 ms)"),
        };
        readings.push(ReadingScore::new(&label, &[err]));
    }
    Ok(Interpretation {
        question: "spring stiffness \"four discrete springs possessing equivalent stiffness of K = 4.5 MN/m\"".into(),
        evidence: "the cavitation cut-off \"at about 1.4 ms\" (Sec. 3.1)".into(),
        readings,
        gated: 0,
    })
}

/// When Taylor parts from DAA1 for the 2 %, 5 %, 10 % thresholds, as a note.
fn parting_note(name: &str, daa1: &Curve, taylor: &Curve) -> String {
    let scale = daa1.y.iter().fold(0.0f64, |m, y| m.max(y.abs()));
    let times: Vec<String> = parting_times(daa1, taylor, scale)
        .iter()
        .map(|t| t.map_or("never (4 ms)".into(), |t| format!("{} µs", sig(t * 1e6, 3))))
        .collect();
    format!(
        "{name} parts from DAA1 at {} (2 %, 5 %, 10 % of the DAA1 peak)",
        times.join(", ")
    )
}

/// Fig. 3 and its LS-DYNA/USA slots (one with and one without cavitation per panel).
fn fig3(
    nsfd: &History,
    nsfd_cav: &History,
    taylor: &History,
    p0: f64,
) -> (Figure, Vec<(FigureSlot, Curve)>) {
    let panels = [
        ("(a) displacement", "w [mm]", 1e3, 0usize),
        ("(b) velocity", "v [m/s]", 1.0, 1),
        ("(c) acceleration", "a [km/s²]", 1e-3, 2),
        ("(d) normalized total pressure", "P_tot/P0 [-]", 1.0 / p0, 3),
    ];
    let pick = |s: &Sample, k: usize| match k {
        0 => s.w_m,
        1 => s.v_m_per_s,
        2 => s.a_m_per_s2,
        _ => s.p_total_pa,
    };
    let mut figure_panels = Vec::new();
    let mut slots = Vec::new();
    for (title, unit, scale, k) in panels {
        figure_panels.push(Panel {
            title: format!("Fig. 3{title}"),
            x_label: "t [ms]".into(),
            y_label: unit.into(),
            series: vec![
                history_series("DAA1 (NSFD) without cavitation", nsfd, |s| {
                    pick(s, k) * scale
                }),
                history_series("DAA1 (NSFD) with cavitation", nsfd_cav, |s| {
                    pick(s, k) * scale
                }),
                history_series("Taylor (1941)", taylor, |s| pick(s, k) * scale),
            ],
        });
        // SLOTS: with, then without cavitation, per panel.
        slots.push((
            SLOTS[2 * k].clone(),
            history_curve(nsfd_cav, |s| pick(s, k)),
        ));
        slots.push((
            SLOTS[2 * k + 1].clone(),
            history_curve(nsfd, |s| pick(s, k)),
        ));
    }
    let figure = Figure::new(
        "fig3_rigid_plate.svg",
        "Fig. 3 — rigid plate: DAA1 with/without cavitation (NSFD, Δt = 0.1 µs) and Taylor (1941); the LS-DYNA/USA curves await digitization",
        figure_panels,
        2,
    );
    (figure, slots)
}

/// The digitized curves (see [`crate::harness::Case::inputs`]).
pub fn read_inputs(store: &ReferenceStore) -> Result<(), HarnessError> {
    read_digitized_first(store, &SLOTS)
}

/// (exact piston − 6.25)/6.25, the gap of the paper's LS-DYNA/USA added mass to the exact
/// baffled square piston, measured when it was declared (5.268305 against 6.25).
const DECLARED_PISTON_GAP: f64 = -0.157071;

pub fn run(store: &ReferenceStore) -> Result<CaseOutput, HarnessError> {
    read_digitized_first(store, &SLOTS)?;
    let prose = Prose::load(store)?;
    let cutoff = prose.get("rigid_cavitation_cutoff_time")?;
    let mut checks = CheckList::new(NAME);

    // Interpretation of the spring, decided by the cut-off time.
    let interpretation = spring_interpretation(&cutoff)?;
    interpretation.gate(
        &mut checks,
        "spring_reading",
        "spring reading gated is the best supported",
    );
    let r = RigidRuns::run()?;
    let RigidRuns {
        k,
        sys,
        nsfd_cav,
        nsfd,
        exact,
        taylor,
    } = &r;
    let (k, ms, wave) = (
        *k,
        paper::RIGID_PLATE_AREAL_MASS_KG_PER_M2,
        paper::rigid_plate_wave(),
    );
    let p0 = wave.peak_pressure_pa();
    let psi = paper::RIGID_PLATE_WATER.fsi_parameter(wave.decay_time_s(), ms);
    let t_cut = nsfd_cav.first_cavitation_s.unwrap_or(f64::NAN);
    let parting_notes = prose_checks(&prose, &cutoff, &r, &mut checks)?;
    scheme_checks(&r, &mut checks);
    piston_check(&prose, &mut checks)?;
    let daa1_v = history_curve(nsfd_cav, |s| s.v_m_per_s);
    let taylor_v = history_curve(taylor, |s| s.v_m_per_s);
    let (w_nsfd, _) = nsfd.peak_deflection();
    let (w_exact, t_exact) = exact.peak_deflection();
    let (figure, slots) = fig3(nsfd, nsfd_cav, taylor, p0);
    let slot_table = figure_slot_checks(store, &slots, &mut checks)?;
    let summary = format!(
        "Areal stiffness (gated reading) K = {} N/m³, ω = {} rad/s; ψ = ρw·cw·τ/ms = {}. \
         Peak displacement {} mm at {} ms (exact), NSFD {} mm ({} relative to exact). \
         First cavitation at {} ms.\n",
        sig(k, 5),
        sig(sys.fundamental_omega_rad_per_s(), 5),
        sig(psi, 4),
        sig(w_exact * 1e3, 5),
        sig(t_exact * 1e3, 4),
        sig(w_nsfd * 1e3, 5),
        percent((w_nsfd - w_exact) / w_exact),
        sig(t_cut * 1e3, 4)
    );
    let (metrics, metrics_note) = metrics_table(&[
        (
            "displacement: exact → NSFD (Δt = 0.1 µs), no cavitation",
            &history_curve(exact, |s| s.w_m),
            &history_curve(nsfd, |s| s.w_m),
        ),
        (
            "displacement: DAA1 without → with cavitation",
            &history_curve(nsfd, |s| s.w_m),
            &history_curve(nsfd_cav, |s| s.w_m),
        ),
        (
            "velocity: DAA1 with cavitation → Taylor",
            &daa1_v,
            &taylor_v,
        ),
    ]);
    Ok(CaseOutput {
        name: NAME.into(),
        title: TITLE.into(),
        reproduces: "Fig. 3: DAA1 (Eqs. (15)–(16)) with and without cavitation and Taylor (1941) for the spring-supported rigid plate, \
                     the stated cavitation cut-off and Taylor agreement times, and the spring-stiffness reading they support."
            .into(),
        checks: checks.records,
        sections: vec![
            Section::new("Results", vec![Block::Text(summary)]),
            Section::new(
                "Model-vs-model curve metrics",
                vec![Block::Table(metrics), Block::Text(metrics_note)],
            ),
            Section::new("LS-DYNA/USA curves (validation)", vec![Block::Table(slot_table)]),
        ],
        interpretations: vec![interpretation],
        figures: vec![figure],
        notes: vec![
            format!(
                "Only the velocity's parting time is gated: {}; {}. DAA1's scattered pressure starts decaying at rate Df = ρw·cw/Mf = {} 1/s from t = 0, so pressure and acceleration differ from Taylor by a few per cent at once and the parting time depends mostly on the threshold.",
                parting_notes[0],
                parting_notes[1],
                sig(sys.modes[0].decay_rate_per_s, 4)
            ),
            format!(
                "Mf/ms = {} is an input (the value \"retrievable from LS-DYNA/USA\"), not a result.",
                paper::RIGID_PLATE_ADDED_MASS_RATIO
            ),
            "Cavitation: whenever the total pressure is ≤ 0 after a step, the scattered pressure is reset so that it is 0 (Sec. 2.1).".to_string(),
        ],
        untestable: vec![
            Untestable::new(
                "Sec. 3.1",
                "the current analytical solutions are almost exactly the same as the numerical results using LS-DYNA/USA (DAA1) with or without cavitation",
                "needs the LS-DYNA/USA curves of Fig. 3 (awaiting digitization)",
            ),
            Untestable::new(
                "Sec. 3.1",
                "the authors tested the analytical formulations using other types of loading (e.g., sinusoidal load), and also with different acoustic impedance (e.g., in air) ... excellent agreement",
                "no data given",
            ),
        ],
    })
}

/// The runs of the case at the gated spring reading: DAA1 by NSFD with and without
/// cavitation, the exact integrator, and Taylor 1D.
struct RigidRuns {
    /// The areal spring stiffness \[N/m³\].
    k: f64,
    sys: ModalSystem,
    nsfd_cav: History,
    nsfd: History,
    exact: History,
    taylor: History,
}

impl RigidRuns {
    fn run() -> Result<RigidRuns, HarnessError> {
        let k = paper::rigid_plate_spring_readings()[0].1;
        let sys = paper::rigid_plate_system(k);
        let nsfd_cav = run_scheme(&sys, Scheme::Nsfd, true)?;
        let nsfd = run_scheme(&sys, Scheme::Nsfd, false)?;
        let exact = run_scheme(&sys, Scheme::Exact, false)?;
        let wave = paper::rigid_plate_wave();
        let ms = paper::RIGID_PLATE_AREAL_MASS_KG_PER_M2;
        let taylor_sys = ModalSystem::taylor_rigid(paper::RIGID_PLATE_WATER, wave, ms, k);
        let taylor = run_scheme(&taylor_sys, Scheme::Exact, false)?;
        Ok(RigidRuns {
            k,
            sys,
            nsfd_cav,
            nsfd,
            exact,
            taylor,
        })
    }
}

/// The stated cut-off time (`cutoff`, which also gates the spring reading) and Taylor time, and Taylor's velocity parting from DAA1; returns the
/// notes of the pressure's and acceleration's parting.
fn prose_checks(
    prose: &Prose,
    cutoff: &ProseValue,
    r: &RigidRuns,
    checks: &mut CheckList,
) -> Result<[String; 2], HarnessError> {
    let taylor_time = prose.get("rigid_taylor_agreement_time")?;
    let (nsfd_cav, taylor) = (&r.nsfd_cav, &r.taylor);
    let wave = paper::rigid_plate_wave();
    let ms = paper::RIGID_PLATE_AREAL_MASS_KG_PER_M2;
    let t_cut = nsfd_cav.first_cavitation_s.unwrap_or(f64::NAN);
    checks.add(Kind::Reproduction, "prose/cavitation_cutoff_time", Check {
        claim: Some(Claim::new(
            "Sec. 3.1",
            "The change in the behavior of the plate caused by cavitation can be clearly observed when the pressure has been cut-off at about 1.4 ms",
        )),
        ..cutoff.check("DAA1 cavitation cut-off time", t_cut, "s", 1e-3)
    });
    let tau = wave.decay_time_s();
    let psi = paper::RIGID_PLATE_WATER.fsi_parameter(tau, ms);
    checks.add(Kind::Reproduction, "prose/taylor_cavitation_time", Check {
        claim: Some(Claim::new(
            "Sec. 3.1",
            "which is approximately the same as the first appearance of cavitation on the fluid-structure interface",
        )),
        ..taylor_time.check("Taylor cavitation time tau_c = tau ln(psi)/(psi - 1)", cavitation_time_s(tau, psi), "s", 1e-6)
    });
    let p0 = wave.peak_pressure_pa();
    let daa1_v = history_curve(nsfd_cav, |s| s.v_m_per_s);
    let taylor_v = history_curve(taylor, |s| s.v_m_per_s);
    parting_check(
        checks,
        "prose/taylor_velocity_parting",
        "Taylor velocity parts from DAA1",
        &daa1_v,
        &taylor_v,
        &taylor_time,
        1e-6,
        |_| Expected::Pass,
        Some(Claim::new(
            "Sec. 3.1",
            "the velocity, acceleration and total pressure profiles are comparable to the DAA-based solutions until about 32 μs",
        )),
    );
    // Pressure and acceleration part at times too sensitive to the threshold to gate on.
    let parting_notes = [
        parting_note(
            "Taylor total pressure",
            &history_curve(nsfd_cav, |s| s.p_total_pa / p0),
            &history_curve(taylor, |s| s.p_total_pa / p0),
        ),
        parting_note(
            "Taylor acceleration",
            &history_curve(nsfd_cav, |s| s.a_m_per_s2),
            &history_curve(taylor, |s| s.a_m_per_s2),
        ),
    ];
    Ok(parting_notes)
}

/// The paper's step rule and NSFD against the exact integrator at the paper's step.
fn scheme_checks(r: &RigidRuns, checks: &mut CheckList) {
    let (nsfd, exact, sys) = (&r.nsfd, &r.exact, &r.sys);
    let ms = paper::RIGID_PLATE_AREAL_MASS_KG_PER_M2;
    // The step the NSFD run took, read off its every-step samples (not the constant it was
    // asked for).
    let step_taken = nsfd
        .samples
        .windows(2)
        .map(|p| p[1].t_s - p[0].t_s)
        .fold(0.0, f64::max);
    checks.add(Kind::Verification, "step_rule", Check {
        name: "time step within the paper's rule pi/(200 omega)".into(),
        source: "Sec. 2.1: \"the step size required ... is estimated as Δt ≤ π/(200ω)\"; computed: the largest spacing of the NSFD run's every-step samples".into(),
        computed: step_taken,
        reference: sys.paper_step_rule_s(),
        unit: "s".into(),
        relation: Relation::AtMost,
        tolerance: Tolerance::absolute(0.0, "a bound"),
        ..Check::default()
    });
    let (w_nsfd, _) = nsfd.peak_deflection();
    let (w_exact, _) = exact.peak_deflection();
    let lag = step_taken * sys.fluid.impedance_pa_s_per_m() / ms;
    checks.add(Kind::Verification, "nsfd_vs_exact", Check {
        name: "NSFD peak deflection equals the exact solution at the paper's step".into(),
        source: "Sec. 1: \"The use of NSFD scheme ensures the exactness of the solutions\"; reference: exact exponential integrator (exact solution)".into(),
        computed: w_nsfd,
        reference: w_exact,
        unit: "m".into(),
        tolerance: Tolerance::relative(1e-9, "exactness, up to the rounding of a 40 000-step run"),
        expected: Expected::KnownDiscrepancy {
            cause: "as printed, NSFD holds the forcing over each step and lags the pressure update by one step: first order, not exact (the verification tests measure order 1.0)".into(),
            // The lag delays the radiation damping ρw·cw·V/ms of the early-time (Taylor) phase,
            // whose time scale is ms/(ρw·cw): the first-order error is of order Δt·ρw·cw/ms.
            band: crate::harness::compare::Band::relative(
                -2.0 * lag,
                0.0,
                format!(
                    "a first-order lag of the radiation term: NSFD's peak below the exact one by at most twice Δt·ρw·cw/ms = {} (0.66 % measured)",
                    percent(lag)
                ),
            ),
        },
        claim: Some(Claim::new(
            "Sec. 1 / 2.1",
            "The use of NSFD scheme ensures the exactness of the solutions",
        )),
        ..Check::default()
    });
}

/// The added mass the paper takes from LS-DYNA/USA against the exact baffled square piston.
fn piston_check(prose: &Prose, checks: &mut CheckList) -> Result<(), HarnessError> {
    let ms = paper::RIGID_PLATE_AREAL_MASS_KG_PER_M2;
    let ratio = prose.get("rigid_added_mass_ratio")?;
    let side = paper::RIGID_PLATE_SIDE_M;
    let piston = piston_added_mass_kg_per_m2(&paper::RIGID_PLATE_WATER, side, side) / ms;
    checks.add(Kind::BeyondThePaper, "added_mass/exact_piston", Check {
        name: "LS-DYNA/USA added mass Mf/ms vs the exact baffled square piston".into(),
        source: format!(
            "{}; computed: the exact incompressible added mass of a rigid {side} m square piston in an infinite rigid baffle, 0.473201·ρw·a/ms (closed form)",
            ratio.source()
        ),
        computed: piston,
        reference: ratio.si(1.0),
        unit: "1".into(),
        tolerance: ratio.tolerance(1.0),
        expected: Expected::KnownDiscrepancy {
            cause: format!(
                "the exact baffled-piston value is {}, {} below the {} the paper retrieves from LS-DYNA/USA; the paper does not describe LS-DYNA/USA's fluid model of this plate (baffle, wetted faces, boundary-element mesh), so the source of the difference is not identified; Mf/ms enters our runs as the paper's input {}",
                sig(piston, 4),
                percent((ratio.si(1.0) - piston) / ratio.si(1.0)),
                ratio.printed.as_printed(),
                ratio.printed.as_printed()
            ),
            // No cause identified: the gap measured when it was declared, ± the printed
            // rounding, so that any change of either value is a change to review.
            band: crate::harness::compare::Band::relative_around(
                DECLARED_PISTON_GAP,
                0.005 / 6.25 + 1e-4,
                "no cause identified: the gap measured when it was declared (−15.71 %) ± the printed rounding of 6.25 and 1e-4 (the exact value is a closed form), so that a change of either is reviewed",
            ),
        },
        ..Check::default()
    });
    Ok(())
}
