//! Reddy & Chao (1981), Table 6: the symmetric cross-ply [0/90/0] square plate.

use super::*;

/// Reddy & Chao a/h whose transcribed value differs from FSDT with rotatory inertia by more than
/// its printed digits: declared after the first run, with the measured gap as the cause.
const REDDY_CHAO_BEYOND_PRINT: [f64; 4] = [5.0, 10.0, 25.0, 50.0];

pub(super) fn reddy_chao(
    store: &ReferenceStore,
    checks: &mut CheckList,
    exact_fsdt: &[(f64, PrintedValue)],
) -> Result<Section, HarnessError> {
    let file = "literature/reddy_chao_cross_ply_frequencies.csv";
    let plate_file = "literature/reddy_chao_cross_ply_plate.csv";
    let mut table = Table::new(&[
        "a/h",
        "ω̄ transcribed",
        "ω̄ FSDT, rotary inertia, k = 5/6",
        "gap",
        "ω̄ paper's theory (no rotary inertia)",
        "gap",
        "ω̄ rotary inertia, k = π²/12",
        "gap",
    ]);
    let rows = read_rows(store, file, plate_file)?;
    let gap = |r: &ReddyChaoRow| (r.ours - r.printed.value) / r.printed.value;
    let (Some(thick), Some(thin)) = (
        rows.iter().min_by(|x, y| x.a_over_h.total_cmp(&y.a_over_h)),
        rows.iter().max_by(|x, y| x.a_over_h.total_cmp(&y.a_over_h)),
    ) else {
        return Err(InputError::Malformed {
            file: store.root.join(file),
            message: "no rows".into(),
        }
        .into());
    };
    let against_exact = against_exact(&rows, exact_fsdt);
    let trend = format!(
        "{} at a/h = {} and {} at a/h = {}",
        percent(-gap(thick)),
        thick.a_over_h,
        percent(-gap(thin)),
        thin.a_over_h
    );
    for r in &rows {
        checks.add(Kind::BeyondThePaper, format!("reddy_chao/a_h_{}", r.a_over_h), Check {
            name: format!(
                "Reddy & Chao [0/90/0] a/h = {}: ω̄ = ωa²/h·√(ρ/E2), FSDT with rotary inertia",
                r.a_over_h
            ),
            source: format!(
                "Reddy & Chao (1981) Table 6 as transcribed by FinEtoolsFlexStructures.jl (reference/{file}, a/h = {})",
                r.a_over_h
            ),
            computed: r.ours,
            expected: if REDDY_CHAO_BEYOND_PRINT.contains(&r.a_over_h) {
                Expected::KnownDiscrepancy {
                    cause: format!(
                        "source: the transcribed values are above exact Navier FSDT with rotatory inertia by a gap that grows as the plate thins ({trend}), which no shear or rotatory-inertia difference does (both fade as a/h grows){against_exact}: the transcribed column is not exact FSDT, likely Reddy & Chao's finite-element one; the original table was not consulted"
                    ),
                    band: crate::harness::compare::Band::relative(
                        -3e-3,
                        0.0,
                        "a displacement finite-element solution is stiffer than the exact one, so the printed values lie above ours, by the few tenths of a percent of a converged mesh: 0 to 0.3 % (0.06–0.13 % measured)",
                    ),
                }
            } else {
                Expected::Pass
            },
            ..Check::against_printed(&r.printed, "–", format!("printed to ±{}", r.printed.half_unit))
        });
        table.row(vec![
            format!("{}", r.a_over_h),
            r.printed.as_printed(),
            format!("{:.3}", r.ours),
            percent(gap(r)),
            format!("{:.3}", r.paper),
            percent((r.paper - r.printed.value) / r.printed.value),
            format!("{:.3}", r.other_shear_factor),
            percent((r.other_shear_factor - r.printed.value) / r.printed.value),
        ]);
    }
    Ok(Section::new(
        "Reddy & Chao (1981): symmetric cross-ply [0/90/0] square plate, E1/E2 = 40",
        vec![
            Block::Table(table),
            Block::Text(format!(
                "\nFSDT with rotatory inertia lies below the transcribed values by {}. Without rotatory inertia (the paper's Appendix A) the thickest plate (a/h = {}) is {} above FSDT with it. With k = π²/12 in place of 5/6 the gap widens to {} at a/h = {} and {} at a/h = {}, so the shear factor does not explain it either{}. The transcription is second-hand (reference/literature/README.md): the checks are kept, with the gap declared, until the printed table can be consulted.\n",
                trend,
                thick.a_over_h,
                percent((thick.paper - thick.ours) / thick.ours),
                percent((thick.printed.value - thick.other_shear_factor) / thick.printed.value),
                thick.a_over_h,
                percent((thin.printed.value - thin.other_shear_factor) / thin.printed.value),
                thin.a_over_h,
                against_exact
            )),
        ],
    ))
}

/// One a/h of the table: the transcribed ω̄, ours with rotatory inertia, the paper's theory
/// (without it), and ours with NAFEMS FV52's shear factor.
struct ReddyChaoRow {
    a_over_h: f64,
    printed: PrintedValue,
    ours: f64,
    paper: f64,
    /// With rotary inertia and NAFEMS FV52's k = π²/12: does the shear factor explain the gap?
    other_shear_factor: f64,
}

/// The rows of the transcription, each with our three values.
fn read_rows(
    store: &ReferenceStore,
    file: &str,
    plate_file: &str,
) -> Result<Vec<ReddyChaoRow>, HarnessError> {
    let rows = store.table(file)?;
    let side_m = 1.0;
    let omega_bar = cross_ply_omega_bar;
    (0..rows.rows.len())
        .map(|i| {
            let a_over_h =
                rows.number_where(i, "a_over_h", positive, "a side-to-thickness ratio > 0")?;
            Ok(ReddyChaoRow {
                a_over_h,
                printed: rows.printed(i, "omega_bar")?,
                ours: omega_bar(&cross_ply_plate(
                    store,
                    plate_file,
                    side_m,
                    a_over_h,
                    true,
                    PAPER_SHEAR_CORRECTION,
                )?),
                paper: omega_bar(&cross_ply_plate(
                    store,
                    plate_file,
                    side_m,
                    a_over_h,
                    false,
                    PAPER_SHEAR_CORRECTION,
                )?),
                other_shear_factor: omega_bar(&cross_ply_plate(
                    store,
                    plate_file,
                    side_m,
                    a_over_h,
                    true,
                    PI * PI / 12.0,
                )?),
            })
        })
        .collect::<Result<_, HarnessError>>()
}

/// The a/h both tables print, and how far the transcription is above Whitney & Pagano's exact
/// FSDT of the same stack (empty when none is shared).
fn against_exact(rows: &[ReddyChaoRow], exact_fsdt: &[(f64, PrintedValue)]) -> String {
    // The a/h both tables print, and how far the transcription is above Whitney & Pagano's
    // exact FSDT of the same stack.
    let shared: Vec<String> = rows
        .iter()
        .filter_map(|r| {
            exact_fsdt
                .iter()
                .find(|(a_over_h, _)| *a_over_h == r.a_over_h)
                .map(|(_, exact)| {
                    format!(
                        "{} at a/h = {}",
                        percent((r.printed.value - exact.value) / exact.value),
                        r.a_over_h
                    )
                })
        })
        .collect();
    if shared.is_empty() {
        String::new()
    } else {
        format!(
            "; at the a/h Whitney & Pagano (1970) also print for this stack, the transcription is above their exact FSDT values by {}, which the model meets to their printed digits",
            shared.join(" and ")
        )
    }
}
