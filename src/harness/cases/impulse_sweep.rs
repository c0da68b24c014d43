//! Sec. 5.2.1, Fig. 9: the thick CFRP plate under P0 = 0.75–2.6 MPa with τ = 1.3 ms: peak central
//! deflection and peak strain energy against the applied impulse, DAA1 without cavitation
//! (improved added mass, 36 modes) against the two-step approach (Appendix C).

use super::two_step_path;
use crate::harness::HarnessError;
use crate::harness::claims::{Claim, Untestable};
use crate::harness::compare::{Check, CheckList, Kind};
use crate::harness::curves::Curve;
use crate::harness::figure::{Figure, Panel, Series};
use crate::harness::slots::{FigureSlot, figure_point_checks, paired, read_digitized_first};
use crate::harness::{Block, CaseOutput, Section, Table};
use crate::model::daa1::ModalSystem;
use crate::model::fluid::Fluid;
use crate::model::fluid::added_mass::AddedMassModel;
use crate::model::load::incident::IncidentWave;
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
        "Fig. 9(a)",
        "LS-DYNA/USA (DAA1) without cavitation, w_max/h vs P0 [Pa]",
        "fig9a_lsdyna",
    ),
    FigureSlot::new(
        "Fig. 9(b)",
        "LS-DYNA/USA (DAA1) without cavitation, strain energy [J] vs I0 [N·s/m²]",
        "fig9b_lsdyna",
    ),
];

pub const NAME: &str = "impulse_sweep";
pub const TITLE: &str = "Sec. 5.2.1, Fig. 9: CFRP plate under varying peak pressure";

/// Sec. 5.2.1: "varying levels of peak pressures (P0 = 0.75 - 2.6 MPa) while keeping the same
/// decay time (τ = 1.3 ms) from Subsection 3.3"; improved added mass and 36 modes (Sec. 5).
const PRESSURES_MPA: [f64; 8] = [0.75, 1.0, 1.25, 1.5, 1.75, 2.0, 2.25, 2.6];

/// The digitized curves (see [`crate::harness::Case::inputs`]).
pub fn read_inputs(store: &ReferenceStore) -> Result<(), HarnessError> {
    read_digitized_first(store, &SLOTS)
}

pub fn run(store: &ReferenceStore) -> Result<CaseOutput, HarnessError> {
    read_digitized_first(store, &SLOTS)?;
    let plate = Paper::load(store)?.cfrp_plate(paper::THICK_SIDE_M, CfrpStacking::default());
    let mut checks = CheckList::new(NAME);
    let mut table = Table::new(&[
        "P0 [MPa]",
        "I0 [N·s/m²]",
        "w_max/h DAA1",
        "w_max/h two-step",
        "U_max DAA1 [J]",
        "U_max two-step [J]",
    ]);
    let mut points = Vec::new();
    for p in PRESSURES_MPA {
        let q = sweep_point(&plate, p, &mut checks)?;
        table.row(vec![
            p.to_string(),
            sig(q.i0, 4),
            sig(q.wd, 4),
            sig(q.wt, 4),
            sig(q.ud, 4),
            sig(q.ut, 4),
        ]);
        points.push(q);
    }
    let slots = paired(
        &SLOTS,
        vec![
            Curve::new(
                points.iter().map(|q| q.p_mpa * 1e6).collect(),
                points.iter().map(|q| q.wd).collect(),
            ),
            Curve::new(
                points.iter().map(|q| q.i0).collect(),
                points.iter().map(|q| q.ud).collect(),
            ),
        ],
    );
    let slot_table = figure_point_checks(store, &slots, &mut checks)?;
    claim_checks(&points, &mut checks);
    let panels = panels(&points);
    Ok(CaseOutput {
        name: NAME.into(),
        title: TITLE.into(),
        reproduces: "Fig. 9: peak central deflection and peak strain energy of the thick CFRP plate against the peak pressure / applied impulse, DAA1 against the two-step approach.".into(),
        checks: checks.records,
        sections: vec![
            Section::new("Sweep", vec![Block::Table(table)]),
            Section::new("LS-DYNA/USA points (validation)", vec![Block::Table(slot_table)]),
        ],
        figures: vec![Figure::new(
            "fig9_impulse_sweep.svg",
            "Fig. 9 — thick CFRP plate, τ = 1.3 ms; LS-DYNA/USA points await digitization",
            panels,
            2,
        )],
        notes: vec!["Strain energy U = Σ ½·Kmn·Wmn²·ab/4 from the condensed FSDT stiffness (no rotatory inertia), sampled at the output steps.".into()],
        untestable: vec![Untestable::new(
            "Sec. 5.2.1",
            "the analytical results with DAA1 approach correlate quite well with the LS-DYNA/USA (DAA1) results ... Relative discrepancy is found to be within ±10% only",
            "needs the LS-DYNA/USA points of Fig. 9 (awaiting digitization)",
        )],
        ..CaseOutput::default()
    })
}

/// One pressure of the sweep: P0 \[MPa\], I0 = P0·τ \[N·s/m²\], w_max/h and the peak strain
/// energy \[J\] by DAA1 (d) and by the two-step approach (t).
struct ImpulsePoint {
    p_mpa: f64,
    i0: f64,
    wd: f64,
    wt: f64,
    ud: f64,
    ut: f64,
}

/// DAA1 (improved added mass) and Appendix C's two-step (Greenspon) at P0 = `p` MPa, with the
/// two-step's path through `solver.approach` checked.
fn sweep_point(
    plate: &crate::model::plate::Plate,
    p: f64,
    checks: &mut CheckList,
) -> Result<ImpulsePoint, HarnessError> {
    let tau_s = paper::cfrp_exponential_wave().decay_time_s();
    let water = Fluid::SEA_WATER;
    let h = plate.thickness_m();
    let wave = IncidentWave::Exponential {
        peak_pressure_pa: p * 1e6,
        decay_time_s: tau_s,
    };
    let sys = ModalSystem::plate(water, wave, plate, 6, AddedMassModel::PAPER_IMPROVED);
    let daa1_solver = solver(Scheme::Nsfd, paper::TIME_STEP_S, 1e-3);
    let hist = simulate(&sys, &daa1_solver, &[])?;
    // Appendix C's two-step approach with Greenspon's added mass, as printed there.
    let ts = two_step(&water, &wave, plate, 6, AddedMassModel::Greenspon, 20_000)
        .expect("an exponential wave");
    // The same loads through `solver.approach`, as simulate answers them.
    two_step_path::checks(
        checks,
        "fig9",
        &water,
        plate,
        &two_step_path::Load {
            id: format!("p0_{p}_mpa"),
            label: format!("P0 = {p} MPa"),
            wave,
            closed_form: &ts,
            daa1_peak_m: hist.peak_deflection().0,
        },
        &daa1_solver,
        paper::TIME_STEP_S,
    )?;
    let i0 = p * 1e6 * tau_s;
    let (wd, wt) = (hist.peak_deflection().0 / h, ts.peak_deflection_m / h);
    let (ud, ut) = (hist.peak_strain_energy, ts.peak_strain_energy_j);
    Ok(ImpulsePoint {
        p_mpa: p,
        i0,
        wd,
        wt,
        ud,
        ut,
    })
}

/// Sec. 5.2.1's claims over the sweep: the two-step below DAA1 in deflection and strain energy,
/// and the peak below half the thickness.
fn claim_checks(points: &[ImpulsePoint], checks: &mut CheckList) {
    let worst_w = points.iter().fold(0.0f64, |m, q| m.max(q.wt / q.wd));
    let worst_u = points.iter().fold(0.0f64, |m, q| m.max(q.ut / q.ud));
    let max_ratio = points.iter().fold(0.0f64, |m, q| m.max(q.wd));
    let underestimate = "the results of analytical (two-step) approach underestimate in all cases";
    let one_sided = |name: &str, method: &str, computed: f64, reference: f64, claim: Claim| {
        Check::claim_at_most(
            name,
            format!("Sec. 5.2.1: \"{underestimate}\"; {method}"),
            (computed, reference),
            "1",
            claim,
        )
    };
    checks.add(
        Kind::Reproduction,
        "claim/two_step_below_deflection",
        one_sided(
            "two-step underestimates the peak deflection in all cases",
            "largest ratio two-step / DAA1 of w_max over the sweep",
            worst_w,
            1.0,
            Claim::new("Sec. 5.2.1", &format!("{underestimate} (deflection)")),
        ),
    );
    checks.add(
        Kind::Reproduction,
        "claim/two_step_below_strain_energy",
        one_sided(
            "two-step underestimates the peak strain energy in all cases",
            "largest ratio two-step / DAA1 of the peak strain energy over the sweep",
            worst_u,
            1.0,
            Claim::new("Sec. 5.2.1", &format!("{underestimate} (strain energy)")),
        ),
    );
    let half = Claim::new(
        "Sec. 5.2.1",
        "the resulting peak deflection is limited to be less than half the plate thickness",
    );
    checks.add(
        Kind::Reproduction,
        "claim/below_half_thickness",
        Check {
            source: half.cited_with("largest w_max/h of DAA1 over the sweep"),
            ..one_sided(
                "peak deflection below half the plate thickness",
                "",
                max_ratio,
                0.5,
                half,
            )
        },
    );
}

/// Fig. 9's two panels.
fn panels(points: &[ImpulsePoint]) -> Vec<Panel> {
    let series = |label: &str, f: &dyn Fn(&ImpulsePoint) -> (f64, f64)| Series {
        label: label.into(),
        points: points.iter().map(f).collect(),
        markers: true,
        point_labels: Vec::new(),
    };
    vec![
        Panel {
            title: "Fig. 9(a) dimensionless peak deflection".into(),
            x_label: "P0 [MPa]".into(),
            y_label: "w_max/h [-]".into(),
            series: vec![
                series("DAA1 without cavitation", &|q| (q.p_mpa, q.wd)),
                series("two-step (Appendix C)", &|q| (q.p_mpa, q.wt)),
            ],
        },
        Panel {
            title: "Fig. 9(b) peak strain energy".into(),
            x_label: "I0 = P0·τ [N·s/m²]".into(),
            y_label: "U_max [J]".into(),
            series: vec![
                series("DAA1 without cavitation", &|q| (q.i0, q.ud)),
                series("two-step (Appendix C)", &|q| (q.i0, q.ut)),
            ],
        },
    ]
}
