//! Whitney & Pagano (1970): exact FSDT of the cross-ply [0/90/90/0] square plate.

use super::*;

/// Whitney & Pagano (1970): exact FSDT (rotatory inertia, k = 5/6) of the symmetric cross-ply
/// [0/90/90/0] square plate, ω̄ = ωa²/h·√(ρ/E2) from a/h = 2 to 100. Returns the section and the
/// printed values by a/h, against which the Reddy & Chao transcription (the same stack) is read.
pub(super) fn whitney_pagano(
    store: &ReferenceStore,
    checks: &mut CheckList,
) -> Result<(Section, Vec<(f64, PrintedValue)>), HarnessError> {
    let file = "literature/whitney_pagano_cross_ply_frequencies.csv";
    let plate_file = "literature/whitney_pagano_cross_ply_plate.csv";
    let rows = store.table(file)?;
    let shear_correction = store.table(plate_file)?.number_where(
        0,
        "shear_correction",
        shear_factor,
        SHEAR_FACTOR_RANGE,
    )?;
    let side_m = 1.0;
    let mut table = Table::new(&[
        "a/h",
        "ω̄ printed (FSDT)",
        "ω̄ FSDT, rotary inertia",
        "difference",
        "ω̄ paper's theory (no rotary inertia)",
        "gap",
    ]);
    let mut printed_by_a_over_h = Vec::new();
    let mut worst_in_half_units = 0.0f64;
    let (mut lo, mut hi, mut a_over_h_of_hi) = (f64::INFINITY, f64::NEG_INFINITY, f64::NAN);
    for i in 0..rows.rows.len() {
        let a_over_h =
            rows.number_where(i, "a_over_h", positive, "a side-to-thickness ratio > 0")?;
        let printed = rows.printed(i, "omega_bar")?;
        let ours = cross_ply_omega_bar(&cross_ply_plate(
            store,
            plate_file,
            side_m,
            a_over_h,
            true,
            shear_correction,
        )?);
        let paper = cross_ply_omega_bar(&cross_ply_plate(
            store,
            plate_file,
            side_m,
            a_over_h,
            false,
            shear_correction,
        )?);
        worst_in_half_units =
            worst_in_half_units.max((ours - printed.value).abs() / printed.half_unit);
        let paper_gap = (paper - printed.value) / printed.value;
        lo = lo.min(paper_gap);
        if paper_gap > hi {
            (hi, a_over_h_of_hi) = (paper_gap, a_over_h);
        }
        checks.add(Kind::BeyondThePaper, format!("whitney_pagano/a_h_{a_over_h}"), Check {
            name: format!(
                "Whitney & Pagano [0/90/90/0] a/h = {a_over_h}: ω̄ = ωa²/h·√(ρ/E2), FSDT with rotary inertia"
            ),
            source: format!(
                "Whitney & Pagano (1970), exact FSDT, as reproduced in Table 6 of Natarajan et al. (arXiv:1312.4032) and transcribed in saullocastro/panels (reference/{file}, a/h = {a_over_h})"
            ),
            computed: ours,
            ..Check::against_printed(&printed, "–", format!("printed to ±{}; the same theory (FSDT with rotatory inertia, k = 5/6), solved exactly by Navier", printed.half_unit))
        });
        table.row(vec![
            format!("{a_over_h}"),
            printed.as_printed(),
            format!("{ours:.4}"),
            sig(ours - printed.value, 2),
            format!("{paper:.4}"),
            percent(paper_gap),
        ]);
        printed_by_a_over_h.push((a_over_h, printed));
    }
    let section = Section::new(
        "Whitney & Pagano (1970): exact FSDT of the cross-ply [0/90/90/0] square plate, E1/E2 = 40",
        vec![
            Block::Table(table),
            Block::Text(format!(
                "\nThe printed values are exact FSDT with rotatory inertia, the theory of `rotary_inertia = true`: the largest difference is {} of the printed half unit. The paper's theory (Appendix A: no rotatory inertia) is {} to {} above them, the most at a/h = {}.\n",
                sig(worst_in_half_units, 2),
                percent(lo),
                percent(hi),
                a_over_h_of_hi
            )),
        ],
    );
    Ok((section, printed_by_a_over_h))
}
