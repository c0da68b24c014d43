//! NAFEMS' simply-supported square plates: FV52 (thick, a/h = 10, 3-D elasticity reference) and the thin plate (a/h = 200, classical-plate reference).

use super::*;

/// Accuracy expected of FSDT with rotatory inertia and k = π²/12 against the 3-D FV52 values at
/// a/h = 10, declared before the run.
const FV52_FSDT_ACCURACY: f64 = 5e-4;
/// FV52 modes whose 3-D value differs from FSDT (rotary inertia, k = π²/12) by more than its
/// printed digits: declared after the first run, with the measured difference as the cause.
const FV52_BEYOND_PRINT: [&str; 1] = ["4"];

pub(super) fn fv52(
    store: &ReferenceStore,
    checks: &mut CheckList,
) -> Result<Section, HarnessError> {
    let file = "literature/nafems_fv52_frequencies.csv";
    let bench = Benchmark::load(store, "literature/nafems_fv52_plate.csv")?;
    let rows = printed_rows(&store.table(file)?)?;
    let mindlin = bench.plate(MINDLIN_SHEAR_CORRECTION, true);
    let paper = bench.plate(PAPER_SHEAR_CORRECTION, false);
    let mut table = Table::new(&[
        "NAFEMS mode",
        "(m, n)",
        "3-D reference [Hz]",
        "FSDT, rotary inertia, k = π²/12 [Hz]",
        "gap",
        "paper's theory, k = 5/6 [Hz]",
        "gap",
        "classical [Hz]",
        "gap",
    ]);
    // The mode farthest from its 3-D value: (mode number, ours [Hz], 3-D [Hz], |gap|).
    let mut worst = (String::new(), f64::NAN, f64::NAN, 0.0f64);
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for r in &rows {
        let ours = mindlin.frequency_in_air_hz(r.mode);
        let gap = (ours - r.f_hz.value) / r.f_hz.value;
        if gap.abs() > worst.3 {
            worst = (r.mode_number.clone(), ours, r.f_hz.value, gap.abs());
        }
        checks.add(Kind::BeyondThePaper, format!("fv52/mode_{}", r.mode_number), Check {
            name: format!(
                "FV52 mode {} ({},{}): FSDT with rotary inertia, k = π²/12",
                r.mode_number, r.mode.m, r.mode.n
            ),
            source: format!(
                "NAFEMS FV52 (reference/{file}, mode {}), a 3-D elasticity reference",
                r.mode_number
            ),
            computed: ours,
            expected: if FV52_BEYOND_PRINT.contains(&r.mode_number.as_str()) {
                Expected::KnownDiscrepancy {
                    cause: format!(
                        "theory: FV52 is 3-D elasticity and the model is FSDT (plane sections, a shear factor); with rotatory inertia and k = π²/12 the difference is {}, which the printed five digits resolve",
                        percent(gap)
                    ),
                    band: crate::harness::compare::Band::relative_around(
                        0.0,
                        FV52_FSDT_ACCURACY,
                        "the accuracy expected of FSDT with rotatory inertia and Mindlin's k = π²/12 at a/h = 10, declared before the run (the worst-gap check's tolerance)",
                    ),
                }
            } else {
                Expected::Pass
            },
            ..Check::against_printed(&r.f_hz, "Hz", format!("printed to ±{} Hz", r.f_hz.half_unit))
        });
        let without = paper.frequency_in_air_hz(r.mode);
        let paper_gap = (without - r.f_hz.value) / r.f_hz.value;
        (lo, hi) = (lo.min(paper_gap), hi.max(paper_gap));
        let classical = bench.classical_hz(r.mode);
        table.row(vec![
            r.mode_number.clone(),
            format!("({},{})", r.mode.m, r.mode.n),
            r.f_hz.as_printed(),
            sig(ours, 6),
            percent(gap),
            sig(without, 6),
            percent(paper_gap),
            sig(classical, 6),
            percent((classical - r.f_hz.value) / r.f_hz.value),
        ]);
    }
    checks.add(Kind::BeyondThePaper, "fv52/worst_gap", Check {
        name: "FV52: FSDT with rotary inertia and k = π²/12 within 0.05 % of 3-D".into(),
        source: format!(
            "NAFEMS FV52 (reference/{file}, mode {}), a 3-D elasticity reference: the mode of the largest relative gap of its {} out-of-plane modes",
            worst.0,
            rows.len()
        ),
        computed: worst.1,
        reference: worst.2,
        unit: "Hz".into(),
        tolerance: Tolerance::relative(
            FV52_FSDT_ACCURACY,
            "the accuracy expected of FSDT with rotatory inertia and Mindlin's k = π²/12 at a/h = 10, declared before the run",
        ),
        ..Check::default()
    });
    Ok(Section::new(
        "NAFEMS FV52: thick simply-supported square plate (a/h = 10)",
        vec![
            Block::Table(table),
            Block::Text(format!(
                "\nThe paper's theory (no rotatory inertia, k = 5/6) is {} to {} from the 3-D reference on this thick plate; with rotatory inertia and Mindlin's k = π²/12 the largest gap is {}.\n",
                percent(lo),
                percent(hi),
                percent(worst.3)
            )),
        ],
    ))
}

pub(super) fn thin_plate(
    store: &ReferenceStore,
    checks: &mut CheckList,
) -> Result<Section, HarnessError> {
    let file = "literature/nafems_thin_ss_frequencies.csv";
    let bench = Benchmark::load(store, "literature/nafems_thin_ss_plate.csv")?;
    let rows = printed_rows(&store.table(file)?)?;
    let paper = bench.plate(PAPER_SHEAR_CORRECTION, false);
    let mut table = Table::new(&[
        "NAFEMS mode",
        "(m, n)",
        "reference [Hz]",
        "classical closed form [Hz]",
        "paper's FSDT [Hz]",
        "FSDT vs classical",
    ]);
    for r in &rows {
        let classical = bench.classical_hz(r.mode);
        let ours = paper.frequency_in_air_hz(r.mode);
        let tolerance = Tolerance::absolute(
            r.f_hz.half_unit,
            format!("printed to ±{} Hz", r.f_hz.half_unit),
        );
        let label = format!(
            "NAFEMS thin plate mode {} ({},{})",
            r.mode_number, r.mode.m, r.mode.n
        );
        let source = format!("reference/{file}, mode {}", r.mode_number);
        checks.add(
            Kind::Verification,
            format!("nafems_classical/mode_{}", r.mode_number),
            Check {
                name: format!("{label}: classical closed form"),
                source: format!(
                    "{source}; computed: Leissa (1969) Eq. (4.20), the theory of the reference"
                ),
                computed: classical,
                reference: r.f_hz.value,
                unit: "Hz".into(),
                tolerance: tolerance.clone(),
                ..Check::default()
            },
        );
        // Declared from the exact theory difference, FSDT against the classical closed form,
        // before the comparison with the printed value.
        let shear = (ours - classical) / classical;
        let expected = if (ours - classical).abs() > r.f_hz.half_unit {
            Expected::KnownDiscrepancy {
                cause: format!(
                    "theory: the reference is classical plate theory, and FSDT's transverse shear lowers this mode by {} at a/h = 200, more than the printed digits",
                    percent(-shear)
                ),
                band: crate::harness::compare::Band::relative_around(
                    (ours - classical) / r.f_hz.value,
                    r.f_hz.half_unit / r.f_hz.value,
                    "FSDT's shift from the classical closed form, computed, ± the reference's rounding (half a unit of its last digit): the gap is the theory difference and nothing else",
                ),
            }
        } else {
            Expected::Pass
        };
        checks.add(
            Kind::BeyondThePaper,
            format!("nafems_fsdt/mode_{}", r.mode_number),
            Check {
                name: format!("{label}: the paper's FSDT"),
                source,
                computed: ours,
                reference: r.f_hz.value,
                unit: "Hz".into(),
                tolerance,
                expected,
                ..Check::default()
            },
        );
        table.row(vec![
            r.mode_number.clone(),
            format!("({},{})", r.mode.m, r.mode.n),
            r.f_hz.as_printed(),
            sig(classical, 6),
            sig(ours, 6),
            percent(shear),
        ]);
    }
    Ok(Section::new(
        "NAFEMS simply-supported thin square plate (a/h = 200)",
        vec![Block::Table(table)],
    ))
}
