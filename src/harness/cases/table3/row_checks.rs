//! The checks of one row of Table 3: reproduction, validation against LS-DYNA/USA, and the
//! audit of the printed discrepancy columns.

use super::*;

/// The declared inconsistency of Table 3's in-air Discrep. column for steel a/h = 17: per mode
/// (m, n), the recomputed discrepancy (A − N)/A from the printed frequencies minus the printed
/// one, in percentage points, measured when the table was transcribed.
const STEEL_17_AIR_DISCREP_GAPS_PP: [(u32, u32, f64); 4] = [
    (1, 1, -0.6996),
    (1, 3, -0.3219),
    (3, 1, -0.2747),
    (3, 3, 0.6024),
];

/// What each of the three columns of a row is, in check names.
const WHAT: [&str; 3] = [
    "in air",
    "in water, original added mass",
    "in water, improved added mass",
];

/// The nine checks of one row: three reproduced columns, three validated against LS-DYNA/USA,
/// three printed discrepancies recomputed. Returns the recomputed discrepancies \[%\].
pub(super) fn row_checks(
    checks: &mut CheckList,
    row: &Row,
    ours: &[f64; 3],
    lamina: &[f64; 3],
) -> [f64; 3] {
    analytical_checks(checks, row, ours, lamina);
    lsdyna_checks(checks, row, ours, lamina);
    discrep_checks(checks, row)
}

/// Our three frequencies against the paper's analytical columns.
fn analytical_checks(checks: &mut CheckList, row: &Row, ours: &[f64; 3], lamina: &[f64; 3]) {
    let what = WHAT;
    let columns = [
        "f_air_analytical_hz",
        "f_water_original_hz",
        "f_water_improved_hz",
    ];
    for (k, printed) in row.analytical().iter().enumerate() {
        let reason = if row.is_cfrp() {
            format!(
                "printed to ±{} Hz, plus ±{} Hz from the rounding of the Table 2 lamina constants (3 significant digits)",
                printed.half_unit,
                sig(lamina[k], 2)
            )
        } else {
            format!(
                "printed to ±{} Hz; Table 1 constants are nominal values taken as exact",
                printed.half_unit
            )
        };
        checks.add(
            Kind::Reproduction,
            format!("analytical/{}/{}", row.key(), columns[k]),
            Check {
                name: format!("{} {}", row.label(), what[k]),
                source: row.provenance(columns[k]),
                computed: ours[k],
                reference: printed.value,
                unit: "Hz".into(),
                tolerance: Tolerance::absolute(printed.half_unit + lamina[k], reason),
                ..Check::default()
            },
        );
    }
}

/// Validation against LS-DYNA/USA: not reproduction. Expected outcome from the paper's own
/// printed discrepancy.
fn lsdyna_checks(checks: &mut CheckList, row: &Row, ours: &[f64; 3], lamina: &[f64; 3]) {
    let what = WHAT;
    let numerical = [row.air_numerical, row.water_numerical, row.water_numerical];
    let printed_discrep = [row.discrep_air, row.discrep_original, row.discrep_improved];
    let numerical_columns = [
        "f_air_numerical_hz",
        "f_water_numerical_hz",
        "f_water_numerical_hz",
    ];
    for k in 0..3 {
        // The paper's own analytical value, relative to the numerical one as our tolerance is.
        let paper_analytical = row.analytical()[k].value;
        let paper_gap = (paper_analytical - numerical[k].value).abs() / numerical[k].value;
        let expected = if paper_gap > LSDYNA_REL_TOL {
            Expected::KnownDiscrepancy {
                cause: format!(
                    "the paper's own {} value is already more than 15 % from LS-DYNA/USA for these modes (the gap of each is in its check's source): Greenspon's added mass is accurate only for the first mode (Sec. 2.2) and the improved Eq. (28) is \"not rigorously justified\" (Sec. 7)",
                    ["in-air", "original in-water", "improved in-water"][k]
                ),
                // Ours is the paper's analytical value within its own reproduction check, so our
                // gap to LS-DYNA/USA is the one the paper prints in its Discrep. column, d =
                // (A − N)/A, i.e. (A − N)/N = d/(1 − d): anchored on that printed column, not
                // on N itself, within the column's rounding and its recomputation from the
                // printed frequencies, and our reproduction's allowance.
                band: {
                    let d = printed_discrep[k].value / 100.0;
                    let (a, n) = (row.analytical()[k], numerical[k]);
                    let recomputation =
                        n.value / (a.value * a.value) * a.half_unit + n.half_unit / a.value;
                    crate::harness::compare::Band::relative_around(
                        d / (1.0 - d),
                        (printed_discrep[k].half_unit / 100.0 + recomputation) / (1.0 - d).powi(2)
                            + (a.half_unit + lamina[k] + n.half_unit) / n.value,
                        "the gap the paper prints in its Discrep. column, (A − N)/A = d, as (A − N)/N = d/(1 − d), ± its rounding, its recomputation from the printed frequencies, and our reproduction's allowance (ours is the analytical A within its printed digits and the lamina rounding)",
                    )
                },
            }
        } else {
            Expected::Pass
        };
        checks.add(Kind::Reproduction, format!("lsdyna/{}/{}", row.key(), slug(what[k])), Check {
            name: format!("{} {} vs LS-DYNA/USA (validation)", row.label(), what[k]),
            source: format!(
                "{}; the paper's own analytical value is {} from it (its Discrep. column prints {} % relative to the analytical value)",
                row.provenance(numerical_columns[k]),
                percent(paper_gap),
                printed_discrep[k].value
            ),
            computed: ours[k],
            reference: numerical[k].value,
            unit: "Hz".into(),
            tolerance: Tolerance::relative(
                LSDYNA_REL_TOL,
                "the paper's validity claim: discrepancy < ±15 % against DAA1 numerics (Sec. 6)",
            ),
            expected,
            ..Check::default()
        });
    }
}

/// The printed discrepancy columns, recomputed from the printed frequencies; returns them \[%\].
fn discrep_checks(checks: &mut CheckList, row: &Row) -> [f64; 3] {
    let what = WHAT;
    let numerical = [row.air_numerical, row.water_numerical, row.water_numerical];
    let printed_discrep = [row.discrep_air, row.discrep_original, row.discrep_improved];
    let names = ["Discrep. in air", "Discrep. original", "Discrep. improved"];
    let discrep_columns = [
        "discrep_air_pct",
        "discrep_original_pct",
        "discrep_improved_pct",
    ];
    let mut recomputed = [0.0; 3];
    for k in 0..3 {
        let (a, n) = (row.analytical()[k], numerical[k]);
        let pct = (a.value - n.value) / a.value * 100.0;
        let bound = 100.0 * (n.value / (a.value * a.value) * a.half_unit + n.half_unit / a.value);
        // The band of a declared inconsistency (below): the gap recomputed − printed declared at
        // transcription, ± the rounding allowance of this check.
        let allowance = bound + printed_discrep[k].half_unit;
        let declared_gap_pp = STEEL_17_AIR_DISCREP_GAPS_PP
            .iter()
            .find(|(m, n, _)| row.mode.m == *m && row.mode.n == *n)
            .map_or(f64::NAN, |g| g.2);
        // Declared after transcription: the thick steel in-air column does not follow from the
        // frequencies printed beside it.
        let expected = if k == 0 && row.material == "steel" && row.a_over_h == "17" {
            Expected::KnownDiscrepancy {
                cause: "the paper's in-air discrepancies for steel a/h = 17 do not follow from its own printed frequencies (e.g. (2747 − 2736)/2747 = 0.40 %, printed 1.1 %): an inconsistency inside Table 3".into(),
                // An audit of printed numbers against each other: the gap declared when it was
                // transcribed, ± this check's rounding allowance.
                band: crate::harness::compare::Band::absolute(
                    declared_gap_pp - allowance,
                    declared_gap_pp + allowance,
                    format!(
                        "the printed numbers' own inconsistency, measured when Table 3 was transcribed ({} percentage points, recomputed − printed), ± the rounding of the three printed values: a change of any of them moves it out",
                        sig(declared_gap_pp, 2)
                    ),
                ),
            }
        } else {
            Expected::Pass
        };
        recomputed[k] = pct;
        checks.add(
            Kind::Audit,
            format!("discrep/{}/{}", row.key(), slug(what[k])),
            Check {
                name: format!(
                    "{} {} recomputed from printed frequencies",
                    row.label(),
                    names[k]
                ),
                source: row.provenance(discrep_columns[k]),
                computed: pct,
                reference: printed_discrep[k].value,
                unit: "%".into(),
                tolerance: Tolerance::absolute(
                    bound + printed_discrep[k].half_unit,
                    format!(
                        "±{} % from rounding of the two printed frequencies, ±{} % printed",
                        sig(bound, 2),
                        printed_discrep[k].half_unit
                    ),
                ),
                expected,
                ..Check::default()
            },
        );
    }
    recomputed
}
