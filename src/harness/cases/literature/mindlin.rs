//! Mindlin plates: FSDT with rotatory inertia of thick isotropic square plates, Liew, Xiang & Kitipornchai (1993) and Hashemi & Arsanjani (2005).

use super::*;

/// Mindlin-plate rows (`literature/mindlin_isotropic_frequencies.csv`, 1-based) whose printed λ
/// differs from exact Navier FSDT by more than its printed digits: declared after the first run.
/// Both are Liew, Xiang & Kitipornchai's (1993), one unit of the last digit off, in opposite
/// directions; an independent re-derivation (the 3 × 3 Navier problem, in Python) gave our
/// values, 19.06497 and 17.44859.
const MINDLIN_BEYOND_PRINT: [usize; 2] = [1, 2];

/// FSDT (Mindlin) frequencies of thick simply-supported isotropic square plates,
/// λ = ωa²√(ρh/D), from two sources with different shear factors.
pub(super) fn mindlin_isotropic(
    store: &ReferenceStore,
    checks: &mut CheckList,
) -> Result<Section, HarnessError> {
    let file = "literature/mindlin_isotropic_frequencies.csv";
    let rows = store.table(file)?;
    let (a, e, rho) = (1.0, 70e9, 2700.0);
    let mut table = Table::new(&[
        "source",
        "h/a",
        "k",
        "λ printed",
        "λ FSDT, rotary inertia",
        "difference",
        "λ paper's theory (no rotary inertia)",
        "gap",
    ]);
    for i in 0..rows.rows.len() {
        let source = rows.text(i, "source")?.to_string();
        let h_over_a = rows.number_where(
            i,
            "h_over_a",
            |r| r > 0.0 && r < 1.0,
            "a thickness-to-side ratio in (0, 1)",
        )?;
        let nu = rows.number_where(i, "poisson_ratio", isotropic_poisson, POISSON_RANGE)?;
        let k = rows.number_where(i, "shear_correction", shear_factor, SHEAR_FACTOR_RANGE)?;
        let printed = rows.printed(i, "lambda")?;
        let h = h_over_a * a;
        let d = e * h.powi(3) / (12.0 * (1.0 - nu * nu));
        let lambda = |rotary_inertia: bool| {
            let plate = Plate::new(a, a, rho, Laminate::isotropic(e, nu, h), k)
                .with_rotary_inertia(rotary_inertia);
            2.0 * PI * plate.frequency_in_air_hz(Mode { m: 1, n: 1 }) * a * a * (rho * h / d).sqrt()
        };
        let (ours, paper) = (lambda(true), lambda(false));
        checks.add(Kind::BeyondThePaper, format!("{}/h_a_{h_over_a}", slug(&source)), Check {
            name: format!("{source}, h/a = {h_over_a}, k = {}: λ = ωa²√(ρh/D), FSDT with rotary inertia", sig(k, 5)),
            source: format!(
                "{source} (FSDT), as reproduced in Table 2 of arXiv:2009.05597 and transcribed in saullocastro/panels (reference/{file}, row {})",
                i + 1
            ),
            computed: ours,
            expected: if MINDLIN_BEYOND_PRINT.contains(&(i + 1)) {
                Expected::KnownDiscrepancy {
                    cause: format!(
                        "source: {} from exact Navier FSDT with the same k, one unit of the last printed digit (the two rows of this source are off in opposite directions); Liew et al. (1993) solve by the pb-2 Ritz method, a numerical solution, and the transcription is second-hand; Hashemi & Arsanjani's exact values (k = 0.86667) are met to their digits",
                        sig(printed.value - ours, 2)
                    ),
                    band: crate::harness::compare::Band::absolute(
                        -4.0 * printed.half_unit,
                        4.0 * printed.half_unit,
                        "a numerical (Ritz) solution printed to its last digit is off the exact one by about a unit of it (one unit measured at both rows): two units either way",
                    ),
                }
            } else {
                Expected::Pass
            },
            ..Check::against_printed(&printed, "1", format!("printed to ±{}; the same theory (Mindlin plate: FSDT with rotatory inertia), solved exactly by Navier", printed.half_unit))
        });
        table.row(vec![
            source,
            format!("{h_over_a}"),
            sig(k, 5),
            printed.as_printed(),
            format!("{ours:.4}"),
            sig(ours - printed.value, 2),
            format!("{paper:.4}"),
            percent((paper - printed.value) / printed.value),
        ]);
    }
    Ok(Section::new(
        "Mindlin plates: thick simply-supported isotropic square plates (h/a = 0.1, 0.2)",
        vec![Block::Table(table)],
    ))
}
