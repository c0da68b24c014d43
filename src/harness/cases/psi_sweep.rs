//! Sec. 5.2.2, Table 4 and Fig. 10: the six TNT load cases on the thick CFRP plate (a/h = 17.4),
//! DAA1 without cavitation (improved added mass, 36 modes, Sec. 5) and the two-step approach
//! (Appendix C), as the dimensionless peak deflection ŵ = ρw·cw·w_max/(2·P0·τ), Eq. (30), against
//! τ/T0 with T0 = 1/(4 f0). The loads are the printed P0 and τ of Table 4 (the paper's runs), so
//! this case does not depend on the unprinted similitude constants.

use super::two_step_path;
use crate::harness::HarnessError;
use crate::harness::claims::{Claim, Untestable};
use crate::harness::compare::{Check, CheckList, Expected, Kind, Tolerance};
use crate::harness::curves::Curve;
use crate::harness::figure::{Figure, Panel, Series};
use crate::harness::prose::Prose;
use crate::harness::rounding::lamina_rounding_hz;
use crate::harness::slots::{FigureSlot, figure_point_checks, paired, read_digitized_first};
use crate::harness::{Block, CaseOutput, Section, Table};
use crate::model::daa1::ModalSystem;
use crate::model::fluid::Fluid;
use crate::model::fluid::added_mass::AddedMassModel;
use crate::model::load::incident::IncidentWave;
use crate::model::plate::Mode;
use crate::model::readings::CfrpStacking;
use crate::model::two_step::two_step;
use crate::numfmt::sig;
use crate::paper::{self, Paper};
use crate::reference::ReferenceStore;
use crate::schemes::Scheme;
use crate::simulate::{simulate, solver};

/// The digitized LS-DYNA/USA curves this case compares with, in the order of its curves.
const SLOTS: [FigureSlot; 2] = [
    FigureSlot::new(
        "Fig. 10",
        "LS-DYNA/USA (DAA1) without cavitation, ŵ vs τ/T0",
        "fig10_lsdyna_no_cavitation",
    ),
    FigureSlot::new(
        "Fig. 10",
        "LS-DYNA/USA (DAA1) with cavitation, ŵ vs τ/T0",
        "fig10_lsdyna_cavitation",
    ),
];

pub const NAME: &str = "psi_sweep";
pub const TITLE: &str = "Sec. 5.2.2, Table 4 and Fig. 10: FSI parameter sweep";

const TIME_STEP_S: f64 = paper::TIME_STEP_S;
const DURATION_S: f64 = 1e-3;
/// The ψ bounds of Sec. 5.2.2: "τ/T0 ≥ 2.1 (ψ ≥ 33)" and "τ/T0 < 0.57 (ψ < 8.7)".
const PSI_UPPER: f64 = 33.0;
const PSI_LOWER: f64 = 8.7;

/// The digitized curves (see [`crate::harness::Case::inputs`]).
pub fn read_inputs(store: &ReferenceStore) -> Result<(), HarnessError> {
    read_digitized_first(store, &SLOTS)
}

pub fn run(store: &ReferenceStore) -> Result<CaseOutput, HarnessError> {
    read_digitized_first(store, &SLOTS)?;
    let loads = read_load_cases(store)?;
    let prose = Prose::load(store)?;
    let paper = Paper::load(store)?;
    let plate = paper.cfrp_plate(paper::THICK_SIDE_M, CfrpStacking::default());
    let mut checks = CheckList::new(NAME);
    let (f0, t0) = prose_checks(&prose, &paper, &plate, &mut checks)?;
    let mut sweep = Table::new(&[
        "Case",
        "P0 [MPa]",
        "τ [ms]",
        "ψ",
        "τ/T0",
        "ŵ DAA1",
        "ŵ two-step",
        "two-step / DAA1",
    ]);
    let (mut daa1_pts, mut two_pts) = (Vec::new(), Vec::new());
    for load in &loads {
        let point = sweep_point(&plate, load, &mut checks)?;
        let ratio = load.tau_s / t0;
        daa1_pts.push((ratio, point.w_daa1));
        two_pts.push((ratio, point.w_two));
        sweep.row(vec![
            load.case.clone(),
            sig(load.p0_pa / 1e6, 4),
            sig(load.tau_s * 1e3, 4),
            sig(point.psi, 4),
            sig(ratio, 3),
            sig(point.w_daa1, 4),
            sig(point.w_two, 4),
            sig(point.w_two / point.w_daa1, 3),
        ]);
        region_claims(&load.case, &point, &mut checks);
    }
    let ours = Curve::new(
        daa1_pts.iter().map(|q| q.0).collect(),
        daa1_pts.iter().map(|q| q.1).collect(),
    );
    let slots = paired(&SLOTS, vec![ours.clone(), ours]);
    let slot_table = figure_point_checks(store, &slots, &mut checks)?;
    let panel = Panel {
        title: "Fig. 10 dimensionless peak deflection vs τ/T0".into(),
        x_label: "τ/T0 [-]".into(),
        y_label: "ŵ_max = ρw·cw·w_max/(2 P0 τ) [-]".into(),
        series: vec![
            Series {
                label: "DAA1 without cavitation (improved, 36 modes)".into(),
                points: daa1_pts,
                markers: true,
                point_labels: Vec::new(),
            },
            Series {
                label: "two-step (Appendix C)".into(),
                points: two_pts,
                markers: true,
                point_labels: Vec::new(),
            },
        ],
    };
    Ok(CaseOutput {
        name: NAME.into(),
        title: TITLE.into(),
        reproduces: "Fig. 10: ŵ_max of Eq. (30) for the six Table 4 loads, DAA1 without cavitation against the two-step approach, and the stated validity bounds in τ/T0."
            .into(),
        checks: checks.records,
        sections: vec![
            Section::new(
                "Sweep",
                vec![
                    Block::Table(sweep),
                    Block::Text(format!(
                        "\nT0 = 1/(4 f0) = {} µs with our f0 = {} Hz.\n",
                        sig(t0 * 1e6, 4),
                        sig(f0, 5)
                    )),
                ],
            ),
            Section::new("LS-DYNA/USA points (validation)", vec![Block::Table(slot_table)]),
        ],
        figures: vec![Figure::new(
            "fig10_psi_sweep.svg",
            "Fig. 10 — FSI parameter sweep, thick CFRP plate; LS-DYNA/USA points await digitization",
            vec![panel],
            1,
        )],
        notes: vec!["The two-step approach uses Greenspon's added mass, as Appendix C prints (Eq. (26)); DAA1 uses the improved Eq. (28) as Sec. 5 states for all parametric studies.".into()],
        untestable: vec![
            Untestable::new(
                "Sec. 5.2.2",
                "Both of the LS-DYNA/USA (DAA1) results (with/without cavitation) converge to that of the analytical ones and the discrepancy is found to be within ±15%",
                "needs the LS-DYNA/USA points of Fig. 10 (awaiting digitization)",
            ),
            Untestable::new(
                "Sec. 5.2.2",
                "the two-step approach seems to converge to the numerical model with cavitation notably before τ/T0 < 0.57 (ψ < 8.7)",
                "needs the LS-DYNA/USA points of Fig. 10 with cavitation",
            ),
            Untestable::new(
                "Sec. 5.2.2",
                "the present analytical (DAA1) approach underestimates the response since this model allows negative pressures",
                "needs LS-DYNA/USA with cavitation; our plate model has no cavitation (Sec. 2.2)",
            ),
        ],
        ..CaseOutput::default()
    })
}

/// One load case of Table 4: its printed P0 and τ.
struct LoadCase {
    case: String,
    p0_pa: f64,
    tau_s: f64,
}

/// The rows of Table 4.
fn read_load_cases(store: &ReferenceStore) -> Result<Vec<LoadCase>, HarnessError> {
    let table = store.table("paper/table4_load_cases.csv")?;
    (0..table.rows.len())
        .map(|i| {
            Ok(LoadCase {
                case: table.text(i, "case")?.to_string(),
                p0_pa: table.printed(i, "p0_mpa")?.value * 1e6,
                tau_s: table.printed(i, "tau_ms")?.value * 1e-3,
            })
        })
        .collect()
}

/// The stated f0 of the thick CFRP plate and the τ/T0 of the ψ bounds; returns (f0 \[Hz\],
/// T0 \[s\]).
fn prose_checks(
    prose: &Prose,
    paper: &Paper,
    plate: &crate::model::plate::Plate,
    checks: &mut CheckList,
) -> Result<(f64, f64), HarnessError> {
    let f0_stated = prose.get("thick_cfrp_f0")?;
    let upper = prose.get("psi_sweep_validity_tau_over_t0")?;
    let lower = prose.get("psi_sweep_two_step_tau_over_t0")?;
    let water = Fluid::SEA_WATER;
    let ms = plate.areal_mass_kg_per_m2();
    let rc = water.impedance_pa_s_per_m();
    let fundamental = Mode { m: 1, n: 1 };
    let f0 = plate.frequency_in_air_hz(fundamental);
    let f0_rounding =
        lamina_rounding_hz(plate, &water, fundamental, &paper.cfrp_lamina_half_units)[0];
    checks.add(Kind::Reproduction, "prose/thick_cfrp_f0", Check {
        name: "f0 of the thick CFRP plate".into(),
        source: f0_stated.source(),
        computed: f0,
        reference: f0_stated.printed.value,
        unit: "Hz".into(),
        tolerance: Tolerance::absolute(
            f0_stated.printed.half_unit + f0_rounding,
            format!(
                "printed to ±{} Hz, plus ±{} Hz from the rounding of the Table 2 lamina constants",
                f0_stated.printed.half_unit,
                sig(f0_rounding, 2)
            ),
        ),
        ..Check::default()
    });
    let t0 = plate.reference_period_t0_s();
    let tau_at = |psi: f64| psi * ms / rc;
    let bound_cause = format!(
        "with T0 = 1/(4 f0) = {} µs (stated in Sec. 3.3) and τ = ψ·ms/(ρw·cw), ψ = {PSI_UPPER} gives τ/T0 = {} and ψ = {PSI_LOWER} gives {}: the stated pairs ({}, {PSI_UPPER}) and ({}, {PSI_LOWER}) are not consistent with the paper's own T0",
        sig(t0 * 1e6, 2),
        sig(tau_at(PSI_UPPER) / t0, 3),
        sig(tau_at(PSI_LOWER) / t0, 2),
        upper.printed.as_printed(),
        lower.printed.as_printed()
    );
    for (psi, stated) in [(PSI_UPPER, &upper), (PSI_LOWER, &lower)] {
        checks.add(
            Kind::Reproduction,
            format!("prose/tau_over_t0/psi_{psi}"),
            Check {
                expected: Expected::KnownDiscrepancy {
                    cause: bound_cause.clone(),
                    band: crate::harness::compare::Band::relative(
                        0.0,
                        0.1,
                        "a box edge of Fig. 10 stated as a rounded τ/T0: ours from its ψ and the paper's own T0 lie above the stated one by the 3–6 % of such a reading (3.0 and 6.0 % measured); beyond 10 %, or below it, the pair is not this cause",
                    ),
                },
                ..stated.check(format!("tau/T0 at psi = {psi}"), tau_at(psi) / t0, "1", 1.0)
            },
        );
    }
    Ok((f0, t0))
}

/// One load's ŵ by DAA1 and by the two-step approach (Eq. (30)), and its ψ.
struct SweepPoint {
    psi: f64,
    w_daa1: f64,
    w_two: f64,
}

/// DAA1 (improved added mass) and Appendix C's two-step (Greenspon) on one load, with the
/// two-step's path through `solver.approach` checked.
fn sweep_point(
    plate: &crate::model::plate::Plate,
    load: &LoadCase,
    checks: &mut CheckList,
) -> Result<SweepPoint, HarnessError> {
    let (p0, tau, case) = (load.p0_pa, load.tau_s, &load.case);
    let water = Fluid::SEA_WATER;
    let ms = plate.areal_mass_kg_per_m2();
    let rc = water.impedance_pa_s_per_m();
    let wave = IncidentWave::Exponential {
        peak_pressure_pa: p0,
        decay_time_s: tau,
    };
    let psi = water.fsi_parameter(tau, ms);
    let sys = ModalSystem::plate(water, wave, plate, 6, AddedMassModel::PAPER_IMPROVED);
    let daa1_solver = solver(Scheme::Nsfd, TIME_STEP_S, DURATION_S);
    let h = simulate(&sys, &daa1_solver, &[])?;
    let w_taylor = 2.0 * p0 * tau / rc;
    let w_daa1 = h.peak_deflection().0 / w_taylor;
    // Appendix C's two-step approach with Greenspon's added mass, as printed there.
    let ts = two_step(&water, &wave, plate, 6, AddedMassModel::Greenspon, 20_000)
        .expect("an exponential wave");
    // The same loads through `solver.approach`, as simulate answers them.
    two_step_path::checks(
        checks,
        "table4",
        &water,
        plate,
        &two_step_path::Load {
            id: format!("case_{case}"),
            label: format!("case {case}"),
            wave,
            closed_form: &ts,
            daa1_peak_m: h.peak_deflection().0,
        },
        &daa1_solver,
        TIME_STEP_S,
    )?;
    Ok(SweepPoint {
        psi,
        w_daa1,
        w_two: ts.peak_deflection_m / w_taylor,
    })
}

/// The paper's claims in the two regions of Fig. 10: the two-step below DAA1 where ψ ≥ 33, DAA1
/// below the two-step where ψ < 8.7.
fn region_claims(case: &str, point: &SweepPoint, checks: &mut CheckList) {
    let (psi, w_daa1, w_two) = (point.psi, point.w_daa1, point.w_two);
    if psi >= PSI_UPPER {
        checks.add(Kind::Reproduction, format!("claim/two_step_below_daa1/case_{case}"), Check::claim_at_most(
            format!("case {case}: two-step below DAA1 (psi = {})", sig(psi, 3)),
            "Sec. 5.2.2: \"all the results of analytical (two-step) approach are underestimated in that region\" (τ/T0 ≥ 2.1, ψ ≥ 33); ŵ two-step against ŵ DAA1",
            (w_two, w_daa1),
            "1",
            Claim::new(
                "Sec. 5.2.2",
                &format!("all the results of analytical (two-step) approach are underestimated in that region (case {case})"),
            ),
        ));
    }
    if psi < PSI_LOWER {
        // The paper's two statements of the two-step's region together: there the two-step
        // "converge[s] to the numerical model with cavitation" and DAA1 "underestimates the
        // response since this model allows negative pressures", so DAA1 lies below it.
        checks.add(Kind::Reproduction, format!("claim/daa1_below_two_step/case_{case}"), Check::claim_at_most(
            format!("case {case}: DAA1 below the two-step (psi = {})", sig(psi, 3)),
            "Sec. 5.2.2: in the two-step's region (τ/T0 < 0.57, ψ < 8.7) \"the two-step approach seems to converge to the numerical model with cavitation\" and \"the present analytical (DAA1) approach underestimates the response since this model allows negative pressures\"; ŵ DAA1 against ŵ two-step (the two-step standing for the cavitating model, as the first statement has it)",
            (w_daa1, w_two),
            "1",
            Claim::new(
                "Sec. 5.2.2",
                &format!("the present analytical (DAA1) approach underestimates the response since this model allows negative pressures (case {case}, against the two-step, which converges to the model with cavitation there)"),
            ),
        ));
    }
}
