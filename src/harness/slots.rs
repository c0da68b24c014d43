//! The LS-DYNA/USA curves and points of the paper's figures, as slots awaiting a digitization:
//! each slot whose CSV is present in `reference/digitized/` runs its checks against our curve
//! (±15 %, the paper's validity claim, plus the digitization), with no code change.

use super::compare::{Check, CheckList, Kind, Relation, Tolerance};
use super::curves::{Curve, metrics};
use super::digitized::{DIGITIZATION_PX, DigitizedCurve, load_digitized};
use super::output::Table;
use crate::harness::HarnessError;
use crate::numfmt::sig;
use crate::reference::ReferenceStore;

/// A figure curve the paper shows from LS-DYNA/USA, awaiting digitization.
#[derive(Debug, Clone, PartialEq)]
pub struct FigureSlot {
    pub figure: &'static str,
    pub curve: &'static str,
    /// File stem under `reference/digitized/`.
    pub stem: &'static str,
}

impl FigureSlot {
    /// The slot of `curve` in `figure`, its digitization under `reference/digitized/` named by
    /// `stem`.
    pub const fn new(figure: &'static str, curve: &'static str, stem: &'static str) -> Self {
        FigureSlot {
            figure,
            curve,
            stem,
        }
    }
}

/// Validation tolerance against LS-DYNA/USA: the paper's "reasonable accuracy if applied in the
/// valid region (with discrepancy < ±15% compared to numerical model involving DAA1)", Sec. 6.
pub const LSDYNA_REL_TOL: f64 = 0.15;

/// Read (and so check) the digitized curves of `slots` before a case computes anything: a
/// malformed file then ends the run at once, naming the file, not after the case's runs.
pub fn read_digitized_first(
    store: &ReferenceStore,
    slots: &[FigureSlot],
) -> Result<(), HarnessError> {
    let dir = store.root.join("digitized");
    for slot in slots {
        load_digitized(&dir, slot.stem)?;
    }
    Ok(())
}

/// `slots` paired with our curves, in order (as many curves as slots).
pub fn paired(slots: &[FigureSlot], curves: Vec<Curve>) -> Vec<(FigureSlot, Curve)> {
    assert_eq!(slots.len(), curves.len(), "one curve per figure slot");
    slots.iter().cloned().zip(curves).collect()
}

/// The report table of a list of slots: a row "awaiting digitization" for each slot whose CSV is
/// absent, and `checked(slot, ours, digitization)` — which adds the slot's checks and returns the
/// cells of its row — for each one present. `header` names the columns after
/// Figure | Curve | Status.
fn slot_table(
    store: &ReferenceStore,
    slots: &[(FigureSlot, Curve)],
    header: &[&str],
    mut checked: impl FnMut(&FigureSlot, &Curve, DigitizedCurve) -> Vec<String>,
) -> Result<Table, HarnessError> {
    let dir = store.root.join("digitized");
    let mut columns = vec!["Figure", "Curve", "Status"];
    columns.extend_from_slice(header);
    let mut table = Table::new(&columns);
    for (slot, ours) in slots {
        let mut row = vec![slot.figure.to_string(), slot.curve.to_string()];
        match load_digitized(&dir, slot.stem)? {
            None => {
                row.push(format!(
                    "awaiting digitization (`reference/digitized/{}.csv`)",
                    slot.stem
                ));
                row.extend(header.iter().map(|_| String::new()));
            }
            Some(d) => {
                row.push("digitized, checked".into());
                row.extend(checked(slot, ours, d));
            }
        }
        table.row(row);
    }
    Ok(table)
}

/// Run the curve checks (peak value and time, ±15 % plus digitization) of every time-history
/// slot whose digitization is present, with the curve metrics; return the report table.
pub fn figure_slot_checks(
    store: &ReferenceStore,
    slots: &[(FigureSlot, Curve)],
    checks: &mut CheckList,
) -> Result<Table, HarnessError> {
    let header = [
        "Peak LS-DYNA/USA",
        "Peak ours",
        "Sprague–Geers M / P / C",
        "Russell RM / RP / RC",
    ];
    slot_table(store, slots, &header, |slot, ours, d| {
        let (peak_ref, t_ref) = d.curve.peak();
        let (peak_ours, t_ours) = ours.peak();
        let source = format!(
            "{}, digitized `reference/digitized/{}.csv` (validation)",
            slot.figure, slot.stem
        );
        let reason = format!(
            "±15 % (paper's validity claim, Sec. 6) plus ±{DIGITIZATION_PX} px digitization"
        );
        checks.add(
            Kind::Reproduction,
            format!("figure/{}/peak_value", slot.stem),
            Check {
                name: format!("{} {} peak value", slot.figure, slot.curve),
                source: source.clone(),
                computed: peak_ours,
                reference: peak_ref,
                unit: "SI".into(),
                tolerance: Tolerance::new(
                    DIGITIZATION_PX * d.y_pixel_si,
                    LSDYNA_REL_TOL,
                    reason.clone(),
                ),
                ..Check::default()
            },
        );
        checks.add(
            Kind::Reproduction,
            format!("figure/{}/peak_time", slot.stem),
            Check {
                name: format!("{} {} peak time", slot.figure, slot.curve),
                source,
                computed: t_ours,
                reference: t_ref,
                unit: "s".into(),
                tolerance: Tolerance::new(DIGITIZATION_PX * d.x_pixel_si, LSDYNA_REL_TOL, reason),
                ..Check::default()
            },
        );
        let m = metrics(&d.curve, ours);
        vec![
            format!("{} at {} s", sig(peak_ref, 4), sig(t_ref, 3)),
            format!("{} at {} s", sig(peak_ours, 4), sig(t_ours, 3)),
            format!(
                "{} / {} / {}",
                sig(m.sg_magnitude, 3),
                sig(m.sg_phase, 3),
                sig(m.sg_comprehensive, 3)
            ),
            format!(
                "{} / {} / {}",
                sig(m.russell_magnitude, 3),
                sig(m.russell_phase, 3),
                sig(m.russell_comprehensive, 3)
            ),
        ]
    })
}

/// Point-wise checks of sweep figures (Figs. 8–10): each digitized LS-DYNA/USA point inside our
/// sweep's range is compared with our curve (SI x, linearly interpolated) at the same x; the
/// check is the worst ratio of deviation to allowance (±15 %, Sec. 6, plus 2 px of digitization
/// in y), which must not exceed 1.
pub fn figure_point_checks(
    store: &ReferenceStore,
    slots: &[(FigureSlot, Curve)],
    checks: &mut CheckList,
) -> Result<Table, HarnessError> {
    slot_table(
        store,
        slots,
        &["Points compared", "Worst deviation / allowance"],
        |slot, ours, d| {
            let (lo, hi) = (ours.t_s[0], ours.t_s[ours.t_s.len() - 1]);
            let dig_y = DIGITIZATION_PX * d.y_pixel_si;
            let ratios: Vec<f64> = d
                .curve
                .t_s
                .iter()
                .zip(&d.curve.y)
                .filter(|(x, _)| **x >= lo && **x <= hi)
                .map(|(x, y)| (ours.at(*x) - y).abs() / (LSDYNA_REL_TOL * y.abs() + dig_y))
                .collect();
            let worst = ratios.iter().fold(0.0f64, |m, r| m.max(*r));
            checks.add(Kind::Reproduction, format!("figure/{}/points", slot.stem), Check {
                name: format!("{} {} points", slot.figure, slot.curve),
                source: format!(
                    "{}, digitized `reference/digitized/{}.csv` (validation), {} points inside our sweep",
                    slot.figure,
                    slot.stem,
                    ratios.len()
                ),
                computed: if ratios.is_empty() { f64::NAN } else { worst },
                reference: 1.0,
                unit: "1".into(),
                relation: Relation::AtMost,
                tolerance: Tolerance::absolute(
                    0.0,
                    format!(
                        "deviation within ±15 % (Sec. 6) plus ±{DIGITIZATION_PX} px digitization at every point"
                    ),
                ),
                ..Check::default()
            });
            vec![ratios.len().to_string(), sig(worst, 3)]
        },
    )
}
