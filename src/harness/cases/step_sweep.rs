//! Sec. 5.1, Fig. 8: w_max/h of the thin (a = 400 mm, a/h = 69.4) and thick (a = 100 mm,
//! a/h = 17.4) steel plates under step pressures of 10–100 kPa and 2–24 MPa; improved added
//! mass, 36 modes, no cavitation. DAA1 is linear in P0; the pressure at which w_max/h reaches
//! 0.5 — the stated validity limit — is reported.

use crate::harness::HarnessError;
use crate::harness::claims::{Claim, Untestable};
use crate::harness::compare::{Check, CheckList, Kind, Tolerance, slug};
use crate::harness::curves::Curve;
use crate::harness::figure::{Figure, Panel, Series};
use crate::harness::prose::Prose;
use crate::harness::slots::{FigureSlot, figure_point_checks, read_digitized_first};
use crate::harness::{Block, CaseOutput, Section, Table};
use crate::model::daa1::ModalSystem;
use crate::model::fluid::Fluid;
use crate::model::fluid::added_mass::AddedMassModel;
use crate::model::load::incident::IncidentWave;
use crate::numfmt::sig;
use crate::paper::{self, Paper};
use crate::reference::ReferenceStore;
use crate::schemes::Scheme;
use crate::simulate::{simulate, solver};

/// The digitized LS-DYNA/USA curves this case compares with, in the order of its curves.
const SLOTS: [FigureSlot; 2] = [
    FigureSlot::new(
        "Fig. 8(a)",
        "LS-DYNA/USA (DAA1) w_max/h vs P0 [Pa]",
        "fig8a_lsdyna",
    ),
    FigureSlot::new(
        "Fig. 8(b)",
        "LS-DYNA/USA (DAA1) w_max/h vs P0 [Pa]",
        "fig8b_lsdyna",
    ),
];

pub const NAME: &str = "step_sweep";
pub const TITLE: &str = "Sec. 5.1, Fig. 8: steel plates under step pressures";

/// One of the two swept plates of Fig. 8.
struct SweptPlate {
    label: &'static str,
    side_m: f64,
    pressures_pa: Vec<f64>,
    unit: (&'static str, f64),
    time_step_s: f64,
    duration_s: f64,
}

/// The digitized curves (see [`crate::harness::Case::inputs`]).
pub fn read_inputs(store: &ReferenceStore) -> Result<(), HarnessError> {
    read_digitized_first(store, &SLOTS)
}

pub fn run(store: &ReferenceStore) -> Result<CaseOutput, HarnessError> {
    read_digitized_first(store, &SLOTS)?;
    let limit = Prose::load(store)?.get("validity_deflection_ratio")?;
    let paper = Paper::load(store)?;
    let mut checks = CheckList::new(NAME);
    let mut panels = Vec::new();
    let mut table = Table::new(&[
        "Plate",
        "a/h",
        "w_max/h per unit pressure [1/MPa]",
        "P0 at w_max/h = 0.5",
        "spread of (w_max/h)/P0 over the sweep",
    ]);
    let mut slopes = Vec::new();
    let mut slots = Vec::new();
    for p in &swept_plates() {
        let plate = paper.steel_plate(p.side_m);
        let h = plate.thickness_m();
        let (points, per_pa) = sweep(&plate, p)?;
        slots.push((
            // SLOTS: the thin plate, then the thick one.
            SLOTS[usize::from(p.label != "thin")].clone(),
            Curve::new(p.pressures_pa.clone(), points.iter().map(|q| q.1).collect()),
        ));
        let (mean, spread) = linearity_check(p, &per_pa, &mut checks);
        let p_half = limit.printed.value / mean;
        slopes.push(mean);
        table.row(vec![
            p.label.into(),
            sig(p.side_m / h, 3),
            sig(mean * 1e6, 4),
            format!("{} {}", sig(p_half / p.unit.1, 4), p.unit.0),
            sig(spread, 2),
        ]);
        panels.push(panel(p, h, points));
    }
    let slot_table = figure_point_checks(store, &slots, &mut checks)?;
    let stiffer = Claim::new(
        "Sec. 5.1",
        "The thick plate (small a/h ratio) appears to withstand linearly much higher pressures accompanied by lower w_max/h results",
    );
    checks.add(
        Kind::Reproduction,
        "claim/thick_deflects_less",
        Check::claim_at_most(
            "thick plate deflects less per unit pressure than the thin plate",
            stiffer.cited_with("(w_max/h)/P0 thick against thin"),
            (slopes[1], slopes[0]),
            "1/Pa",
            stiffer,
        ),
    );
    Ok(CaseOutput {
        name: NAME.into(),
        title: TITLE.into(),
        reproduces: "Fig. 8: w_max/h against the step pressure for the thin and thick steel plates, and the pressure at which the stated validity limit w_max/h = 0.5 is reached.".into(),
        checks: checks.records,
        sections: vec![
            Section::new("Sweeps", vec![Block::Table(table)]),
            Section::new("LS-DYNA/USA points (validation)", vec![Block::Table(slot_table)]),
        ],
        figures: vec![Figure::new(
            "fig8_step_sweep.svg",
            "Fig. 8 — steel plates under step pressures; LS-DYNA/USA points await digitization",
            panels,
            2,
        )],
        untestable: vec![Untestable::new(
            "Sec. 5.1",
            "the current analytical (DAA1) results correlate well with those of LS-DYNA/USA (DAA1) up to w_max/h ≤ 0.5",
            "needs the LS-DYNA/USA points of Fig. 8 (awaiting digitization); the pressure at which our w_max/h reaches 0.5 is in the table",
        )],
        ..CaseOutput::default()
    })
}

/// Fig. 8's two plates and their sweeps.
fn swept_plates() -> [SweptPlate; 2] {
    [
        SweptPlate {
            label: "thin",
            side_m: paper::THIN_SIDE_M,
            pressures_pa: (1..=10).map(|k| k as f64 * 10e3).collect(),
            unit: ("kPa", 1e3),
            // Step rule π/(200 ω11) = 14 µs for the thin plate; 1 µs over 15 ms (first peak ≈ 6 ms).
            time_step_s: 1e-6,
            duration_s: 15e-3,
        },
        SweptPlate {
            label: "thick",
            side_m: paper::THICK_SIDE_M,
            pressures_pa: (1..=12).map(|k| k as f64 * 2e6).collect(),
            unit: ("MPa", 1e6),
            time_step_s: 1e-7,
            duration_s: 1e-3,
        },
    ]
}

/// The plate's peaks over its pressures: (P0 in the plate's unit, w_max/h) and (w_max/h)/P0
/// \[1/Pa\].
#[allow(clippy::type_complexity)]
fn sweep(
    plate: &crate::model::plate::Plate,
    p: &SweptPlate,
) -> Result<(Vec<(f64, f64)>, Vec<f64>), HarnessError> {
    let (water, h) = (Fluid::SEA_WATER, plate.thickness_m());
    let mut points = Vec::new();
    let mut per_pa = Vec::new();
    for &p0 in &p.pressures_pa {
        let sys = ModalSystem::plate(
            water,
            IncidentWave::Step {
                peak_pressure_pa: p0,
            },
            plate,
            6,
            AddedMassModel::PAPER_IMPROVED,
        );
        let hist = simulate(
            &sys,
            &solver(Scheme::Nsfd, p.time_step_s, p.duration_s),
            &[],
        )?;
        let ratio = hist.peak_deflection().0 / h;
        points.push((p0 / p.unit.1, ratio));
        per_pa.push(ratio / p0);
    }
    Ok((points, per_pa))
}

/// Sec. 5.1's linearity in P0 as a check; returns the mean (w_max/h)/P0 \[1/Pa\] and its
/// spread over the sweep.
fn linearity_check(p: &SweptPlate, per_pa: &[f64], checks: &mut CheckList) -> (f64, f64) {
    let mean = per_pa.iter().sum::<f64>() / per_pa.len() as f64;
    let spread = per_pa
        .iter()
        .map(|s| ((s - mean) / mean).abs())
        .fold(0.0, f64::max);
    // Rounding noise (~1e-15) is shown as 0 in the table.
    let spread = if spread < 1e-12 { 0.0 } else { spread };
    // Linearity: (w_max/h)/P0 at the lowest pressure (the reference) against the value of
    // the sweep farthest from it (at the pressure `farthest_pa`).
    let lowest = per_pa[0];
    let (farthest_pa, farthest) = p
        .pressures_pa
        .iter()
        .zip(per_pa)
        .map(|(&p0, &s)| (p0, s))
        .max_by(|a, b| (a.1 - lowest).abs().total_cmp(&(b.1 - lowest).abs()))
        .unwrap_or((f64::NAN, f64::NAN));
    checks.add(Kind::Reproduction, format!("claim/linear_in_p0/{}", slug(p.label)), Check {
        name: format!("{} plate: w_max/h linear in P0", p.label),
        source: format!("Sec. 5.1: \"the analytical (DAA1) results are linearly proportional to the peak pressures\"; (w_max/h)/P0 at P0 = {} MPa, the farthest of the sweep from the value at its lowest P0 = {} MPa (the reference)", sig(farthest_pa / 1e6, 4), sig(p.pressures_pa[0] / 1e6, 4)),
        computed: farthest,
        reference: lowest,
        unit: "1/Pa".into(),
        tolerance: Tolerance::relative(1e-9, "exact proportionality up to rounding (the model is linear; this guards against a non-linear change such as a cavitation clamp)"),
        claim: Some(Claim::new(
            "Sec. 5.1",
            &format!("the analytical (DAA1) results are linearly proportional to the peak pressures ({} plate)", p.label),
        )),
        ..Check::default()
    });
    (mean, spread)
}

/// The plate's panel of Fig. 8, with the stated limit w_max/h = 0.5.
fn panel(p: &SweptPlate, h: f64, points: Vec<(f64, f64)>) -> Panel {
    let x_end = p.pressures_pa[p.pressures_pa.len() - 1] / p.unit.1;
    Panel {
        title: format!(
            "Fig. 8 {} steel plate (a/h = {})",
            p.label,
            sig(p.side_m / h, 3)
        ),
        x_label: format!("P0 [{}]", p.unit.0),
        y_label: "w_max/h [-]".into(),
        series: vec![
            Series {
                label: "DAA1 (improved added mass, 36 modes)".into(),
                points,
                markers: true,
                point_labels: Vec::new(),
            },
            Series {
                label: "w_max/h = 0.5 (stated validity limit)".into(),
                points: vec![(0.0, 0.5), (x_end, 0.5)],
                markers: false,
                point_labels: Vec::new(),
            },
        ],
    }
}
