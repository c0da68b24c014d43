//! Beyond the paper: published plate benchmarks (`reference/literature/`), so that the model is
//! held against evidence other than the paper's four square plates.
//!
//! - NAFEMS FV52, the simply-supported thick square plate (a/h = 10), a 3-D elasticity
//!   reference: FSDT with rotatory inertia and Mindlin's shear factor k = π²/12, and, for
//!   comparison, the paper's theory (Appendix A: no rotatory inertia, k = 5/6).
//! - NAFEMS' simply-supported thin square plate (a/h = 200), whose reference values are those
//!   of classical plate theory: the paper's FSDT, and the classical closed form itself.
//! - Mindlin plates: FSDT with rotatory inertia of thick isotropic square plates (h/a = 0.1,
//!   0.2), Liew, Xiang & Kitipornchai (1993) at k = 5/6 and Hashemi & Arsanjani (2005) at
//!   k = 0.86667.
//! - Whitney & Pagano (1970): exact FSDT (rotatory inertia, k = 5/6) of the cross-ply
//!   [0/90/90/0] square plate (E1/E2 = 40), ω̄ = ωa²/h·√(ρ/E2) at a/h = 2 to 100.
//! - Reddy & Chao (1981), Table 6: the symmetric cross-ply [0/90/0] square plate (plies h/4,
//!   h/2, h/4; E1/E2 = 40), ω̄ = ωa²/h·√(ρ/E2) at a/h = 5 to 50, against FSDT with rotatory
//!   inertia (k = 5/6), and the paper's theory beside it.
//! - The classical closed form of Leissa (1969), Eq. (4.20), λ = ωa²√(ρh/D) =
//!   π²(m² + (a/b)²n²), an exact solution, at Leissa's aspect ratios on a plate thin enough
//!   (a/h = 10⁵) that FSDT must meet it to Leissa's printed four decimals.
//!
//! A reference of another theory (3-D, classical) is compared with the theory we implement and
//! the difference is declared with its measured size, never absorbed in a tolerance.

use crate::error::{HarnessError, InputError};
use crate::harness::compare::{Check, CheckList, Expected, Relation, Tolerance};
use crate::harness::{Block, CaseOutput, Section, Table};
use crate::model::laminate::{Lamina, Laminate};
use crate::model::plate::{Mode, Plate};
use crate::numfmt::{percent, sig};
use crate::reference::{PrintedValue, ReferenceStore, ReferenceTable};
use std::f64::consts::PI;

pub const NAME: &str = "literature";
pub const TITLE: &str = "Published plate benchmarks (beyond the paper)";

/// Mindlin's shear correction factor, which makes FSDT's thickness-shear frequency that of 3-D
/// elasticity (Mindlin 1951); the FV52 comparison uses it.
pub const MINDLIN_SHEAR_CORRECTION: f64 = PI * PI / 12.0;
/// The paper's shear correction factor (Sec. 3.3).
const PAPER_SHEAR_CORRECTION: f64 = 5.0 / 6.0;
/// Accuracy expected of FSDT with rotatory inertia and k = π²/12 against the 3-D FV52 values at
/// a/h = 10, declared before the run.
const FV52_FSDT_ACCURACY: f64 = 5e-4;
/// FV52 modes whose 3-D value differs from FSDT (rotary inertia, k = π²/12) by more than its
/// printed digits: declared after the first run, with the measured difference as the cause.
const FV52_BEYOND_PRINT: [&str; 1] = ["4"];
/// Reddy & Chao a/h whose transcribed value differs from FSDT with rotatory inertia by more than
/// its printed digits: declared after the first run, with the measured gap as the cause.
const REDDY_CHAO_BEYOND_PRINT: [f64; 4] = [5.0, 10.0, 25.0, 50.0];
/// Mindlin-plate rows (`literature/mindlin_isotropic_frequencies.csv`, 1-based) whose printed λ
/// differs from exact Navier FSDT by more than its printed digits: declared after the first run.
/// Both are Liew, Xiang & Kitipornchai's (1993), one unit of the last digit off, in opposite
/// directions; an independent re-derivation (the 3 × 3 Navier problem, in Python) gave our
/// values, 19.06497 and 17.44859.
const MINDLIN_BEYOND_PRINT: [usize; 2] = [1, 2];
/// Leissa prints λ to four decimals.
const LEISSA_HALF_UNIT: f64 = 5e-5;
/// Leissa's aspect ratios a/b (Leissa 1973) and the first modes compared at each.
const LEISSA_ASPECT_RATIOS: [f64; 5] = [0.4, 2.0 / 3.0, 1.0, 1.5, 2.5];
const LEISSA_MODES: [(u32, u32); 4] = [(1, 1), (1, 2), (2, 1), (2, 2)];
/// a/h of the plate compared with the classical closed form: FSDT's shear correction to λ is
/// then of order (h/a)²·λ ≈ 1e-8 relative, far below Leissa's last digit.
const THIN_A_OVER_H: f64 = 1e5;

/// An isotropic benchmark plate from its `*_plate.csv`.
struct Benchmark {
    side_m: f64,
    thickness_m: f64,
    youngs_modulus_pa: f64,
    poisson_ratio: f64,
    density_kg_per_m3: f64,
}

impl Benchmark {
    fn load(store: &ReferenceStore, file: &str) -> Result<Benchmark, HarnessError> {
        let t = store.table(file)?;
        let side_m = t.number_where(0, "length_m", positive, "a length > 0")?;
        Ok(Benchmark {
            side_m,
            thickness_m: t.number_where(
                0,
                "thickness_m",
                |h| h > 0.0 && h < side_m,
                "a thickness > 0 and below length_m",
            )?,
            youngs_modulus_pa: t.number_where(
                0,
                "youngs_modulus_gpa",
                positive,
                "a modulus > 0",
            )? * 1e9,
            poisson_ratio: t.number_where(0, "poisson_ratio", isotropic_poisson, POISSON_RANGE)?,
            density_kg_per_m3: t.number_where(0, "density_kg_per_m3", positive, "a density > 0")?,
        })
    }

    fn plate(&self, shear_correction: f64, rotary_inertia: bool) -> Plate {
        Plate::new(
            self.side_m,
            self.side_m,
            self.density_kg_per_m3,
            Laminate::isotropic(self.youngs_modulus_pa, self.poisson_ratio, self.thickness_m),
            shear_correction,
        )
        .with_rotary_inertia(rotary_inertia)
    }

    /// The classical (Kirchhoff) frequency of mode (m, n) \[Hz\], Leissa Eq. (4.20).
    fn classical_hz(&self, mode: Mode) -> f64 {
        let d = self.youngs_modulus_pa * self.thickness_m.powi(3)
            / (12.0 * (1.0 - self.poisson_ratio * self.poisson_ratio));
        let mass = self.density_kg_per_m3 * self.thickness_m;
        let k2 = ((mode.m * mode.m + mode.n * mode.n) as f64) * (PI / self.side_m).powi(2);
        k2 * (d / mass).sqrt() / (2.0 * PI)
    }
}

/// One printed frequency row of a `*_frequencies.csv`.
struct Printed {
    mode_number: String,
    mode: Mode,
    f_hz: PrintedValue,
}

fn printed_rows(table: &ReferenceTable) -> Result<Vec<Printed>, HarnessError> {
    (0..table.rows.len())
        .map(|i| {
            Ok(Printed {
                mode_number: table.text(i, "mode")?.to_string(),
                mode: Mode {
                    m: table.number_where(i, "m", half_wave_count, HALF_WAVES)? as u32,
                    n: table.number_where(i, "n", half_wave_count, HALF_WAVES)? as u32,
                },
                f_hz: table.printed(i, "f_hz")?,
            })
        })
        .collect()
}

fn fv52(store: &ReferenceStore, checks: &mut CheckList) -> Result<Section, HarnessError> {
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
    let mut worst = 0.0f64;
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for r in &rows {
        let ours = mindlin.frequency_in_air_hz(r.mode);
        let gap = (ours - r.f_hz.value) / r.f_hz.value;
        worst = worst.max(gap.abs());
        checks.add(Check {
            name: format!(
                "FV52 mode {} ({},{}): FSDT with rotary inertia, k = π²/12",
                r.mode_number, r.mode.m, r.mode.n
            ),
            source: format!(
                "NAFEMS FV52 (reference/{file}, mode {}), a 3-D elasticity reference",
                r.mode_number
            ),
            computed: ours,
            reference: r.f_hz.value,
            unit: "Hz".into(),
            tolerance: Tolerance::absolute(
                r.f_hz.half_unit,
                format!("printed to ±{} Hz", r.f_hz.half_unit),
            ),
            expected: if FV52_BEYOND_PRINT.contains(&r.mode_number.as_str()) {
                Expected::KnownDiscrepancy {
                    cause: format!(
                        "theory: FV52 is 3-D elasticity and the model is FSDT (plane sections, a shear factor); with rotatory inertia and k = π²/12 the difference is {}, which the printed five digits resolve",
                        percent(gap)
                    ),
                }
            } else {
                Expected::Pass
            },
            ..Check::default()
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
    checks.add(Check {
        name: "FV52: FSDT with rotary inertia and k = π²/12 within 0.05 % of 3-D".into(),
        source: format!(
            "NAFEMS FV52 (reference/{file}), the largest |relative gap| over its {} out-of-plane modes",
            rows.len()
        ),
        computed: worst,
        reference: 0.0,
        unit: "1".into(),
        relation: Relation::AtMost,
        tolerance: Tolerance::absolute(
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
                percent(worst)
            )),
        ],
    ))
}

fn thin_plate(store: &ReferenceStore, checks: &mut CheckList) -> Result<Section, HarnessError> {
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
        checks.add(Check {
            name: format!("{label}: classical closed form"),
            source: format!(
                "{source}; computed: Leissa (1969) Eq. (4.20), the theory of the reference"
            ),
            computed: classical,
            reference: r.f_hz.value,
            unit: "Hz".into(),
            tolerance: tolerance.clone(),
            ..Check::default()
        });
        // Declared from the exact theory difference, FSDT against the classical closed form,
        // before the comparison with the printed value.
        let shear = (ours - classical) / classical;
        let expected = if (ours - classical).abs() > r.f_hz.half_unit {
            Expected::KnownDiscrepancy {
                cause: format!(
                    "theory: the reference is classical plate theory, and FSDT's transverse shear lowers this mode by {} at a/h = 200, more than the printed digits",
                    percent(-shear)
                ),
            }
        } else {
            Expected::Pass
        };
        checks.add(Check {
            name: format!("{label}: the paper's FSDT"),
            source,
            computed: ours,
            reference: r.f_hz.value,
            unit: "Hz".into(),
            tolerance,
            expected,
            ..Check::default()
        });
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

/// The cross-ply laminate of a `literature/*_cross_ply_plate.csv` (Reddy & Chao's [0/90/0] with
/// plies h/4, h/2, h/4, or Whitney & Pagano's [0/90/90/0]: the same stack) as four equal plies
/// [0/90/90/0], on a square plate of side `side_m`.
fn cross_ply_plate(
    store: &ReferenceStore,
    file: &str,
    side_m: f64,
    a_over_h: f64,
    rotary_inertia: bool,
    shear_correction: f64,
) -> Result<Plate, HarnessError> {
    let t = store.table(file)?;
    let four_equal_plies = match t.text(0, "plies") {
        Ok(plies) => plies == "0/90/90/0",
        Err(_) => {
            t.number(0, "outer_ply_fraction_of_h")? == 0.25
                && t.number(0, "inner_ply_fraction_of_h")? == 0.5
        }
    };
    if !four_equal_plies {
        return Err(InputError::Malformed {
            file: store.root.join(file),
            message: "the case models the stack as four equal plies [0/90/90/0], which needs plies = 0/90/90/0, or outer_ply_fraction_of_h = 0.25 and inner_ply_fraction_of_h = 0.5".into(),
        }
        .into());
    }
    let e2_pa = CROSS_PLY_E2_PA;
    let ratio = |column: &str| t.number_where(0, column, positive, "a modulus ratio > 0");
    let e1_over_e2 = ratio("e1_over_e2")?;
    let lamina = Lamina {
        e1_pa: e1_over_e2 * e2_pa,
        e2_pa,
        // Positive-definite lamina compliance, as the scenario requires.
        nu12: t.number_where(
            0,
            "nu12",
            |nu| nu.abs() < e1_over_e2.sqrt(),
            "|nu12| < sqrt(e1_over_e2) for a physical lamina",
        )?,
        g12_pa: ratio("g12_over_e2")? * e2_pa,
        g13_pa: ratio("g13_over_e2")? * e2_pa,
        g23_pa: ratio("g23_over_e2")? * e2_pa,
    };
    let h = side_m / a_over_h;
    let laminate = Laminate {
        lamina,
        ply_thickness_m: h / 4.0,
        angles_deg: vec![0.0, 90.0, 90.0, 0.0],
    };
    Ok(Plate::new(
        side_m,
        side_m,
        CROSS_PLY_DENSITY_KG_PER_M3,
        laminate,
        shear_correction,
    )
    .with_rotary_inertia(rotary_inertia))
}

/// ω̄ = ωa²/h·√(ρ/E2) of the fundamental mode of a cross-ply plate built by `cross_ply_plate`.
fn cross_ply_omega_bar(plate: &Plate) -> f64 {
    let a = plate.length_x_m;
    2.0 * PI * plate.frequency_in_air_hz(Mode { m: 1, n: 1 }) * a * a / plate.thickness_m()
        * (plate.density_kg_per_m3 / plate.laminate.lamina.e2_pa).sqrt()
}

/// What the reference parameters must be: a plate the model can be asked about.
fn positive(x: f64) -> bool {
    x > 0.0
}
fn isotropic_poisson(nu: f64) -> bool {
    -1.0 < nu && nu < 0.5
}
const POISSON_RANGE: &str = "a Poisson ratio in (-1, 0.5)";
fn shear_factor(k: f64) -> bool {
    k > 0.0 && k <= 1.0
}
const SHEAR_FACTOR_RANGE: &str = "a shear correction factor in (0, 1]";
fn half_wave_count(x: f64) -> bool {
    (1.0..=1000.0).contains(&x) && x.fract() == 0.0
}
const HALF_WAVES: &str = "a whole number of half-waves from 1 to 1000";

/// E2 and ρ of the cross-ply plates: ω̄ is dimensionless, so any values give the same ω̄.
const CROSS_PLY_E2_PA: f64 = 1e10;
const CROSS_PLY_DENSITY_KG_PER_M3: f64 = 1500.0;

/// Whitney & Pagano (1970): exact FSDT (rotatory inertia, k = 5/6) of the symmetric cross-ply
/// [0/90/90/0] square plate, ω̄ = ωa²/h·√(ρ/E2) from a/h = 2 to 100. Returns the section and the
/// printed values by a/h, against which the Reddy & Chao transcription (the same stack) is read.
fn whitney_pagano(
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
        checks.add(Check {
            name: format!(
                "Whitney & Pagano [0/90/90/0] a/h = {a_over_h}: ω̄ = ωa²/h·√(ρ/E2), FSDT with rotary inertia"
            ),
            source: format!(
                "Whitney & Pagano (1970), exact FSDT, as reproduced in Table 6 of Natarajan et al. (arXiv:1312.4032) and transcribed in saullocastro/panels (reference/{file}, a/h = {a_over_h})"
            ),
            computed: ours,
            reference: printed.value,
            unit: "–".into(),
            tolerance: Tolerance::absolute(
                printed.half_unit,
                format!("printed to ±{}; the same theory (FSDT with rotatory inertia, k = 5/6), solved exactly by Navier", printed.half_unit),
            ),
            ..Check::default()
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

/// FSDT (Mindlin) frequencies of thick simply-supported isotropic square plates,
/// λ = ωa²√(ρh/D), from two sources with different shear factors.
fn mindlin_isotropic(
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
        checks.add(Check {
            name: format!("{source}, h/a = {h_over_a}, k = {}: λ = ωa²√(ρh/D), FSDT with rotary inertia", sig(k, 5)),
            source: format!(
                "{source} (FSDT), as reproduced in Table 2 of arXiv:2009.05597 and transcribed in saullocastro/panels (reference/{file}, row {})",
                i + 1
            ),
            computed: ours,
            reference: printed.value,
            unit: "1".into(),
            tolerance: Tolerance::absolute(
                printed.half_unit,
                format!("printed to ±{}; the same theory (Mindlin plate: FSDT with rotatory inertia), solved exactly by Navier", printed.half_unit),
            ),
            expected: if MINDLIN_BEYOND_PRINT.contains(&(i + 1)) {
                Expected::KnownDiscrepancy {
                    cause: format!(
                        "source: {} from exact Navier FSDT with the same k, one unit of the last printed digit (the two rows of this source are off in opposite directions); Liew et al. (1993) solve by the pb-2 Ritz method, a numerical solution, and the transcription is second-hand; Hashemi & Arsanjani's exact values (k = 0.86667) are met to their digits",
                        sig(printed.value - ours, 2)
                    ),
                }
            } else {
                Expected::Pass
            },
            ..Check::default()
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

fn reddy_chao(
    store: &ReferenceStore,
    checks: &mut CheckList,
    exact_fsdt: &[(f64, PrintedValue)],
) -> Result<Section, HarnessError> {
    let file = "literature/reddy_chao_cross_ply_frequencies.csv";
    let plate_file = "literature/reddy_chao_cross_ply_plate.csv";
    let rows = store.table(file)?;
    let side_m = 1.0;
    let omega_bar = cross_ply_omega_bar;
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
    struct Row {
        a_over_h: f64,
        printed: PrintedValue,
        ours: f64,
        paper: f64,
        /// With rotary inertia and NAFEMS FV52's k = π²/12: does the shear factor explain the gap?
        other_shear_factor: f64,
    }
    let rows: Vec<Row> = (0..rows.rows.len())
        .map(|i| {
            let a_over_h =
                rows.number_where(i, "a_over_h", positive, "a side-to-thickness ratio > 0")?;
            Ok(Row {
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
        .collect::<Result<_, HarnessError>>()?;
    let gap = |r: &Row| (r.ours - r.printed.value) / r.printed.value;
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
    let against_exact = if shared.is_empty() {
        String::new()
    } else {
        format!(
            "; at the a/h Whitney & Pagano (1970) also print for this stack, the transcription is above their exact FSDT values by {}, which the model meets to their printed digits",
            shared.join(" and ")
        )
    };
    let trend = format!(
        "{} at a/h = {} and {} at a/h = {}",
        percent(-gap(thick)),
        thick.a_over_h,
        percent(-gap(thin)),
        thin.a_over_h
    );
    for r in &rows {
        checks.add(Check {
            name: format!(
                "Reddy & Chao [0/90/0] a/h = {}: ω̄ = ωa²/h·√(ρ/E2), FSDT with rotary inertia",
                r.a_over_h
            ),
            source: format!(
                "Reddy & Chao (1981) Table 6 as transcribed by FinEtoolsFlexStructures.jl (reference/{file}, a/h = {})",
                r.a_over_h
            ),
            computed: r.ours,
            reference: r.printed.value,
            unit: "–".into(),
            tolerance: Tolerance::absolute(
                r.printed.half_unit,
                format!("printed to ±{}", r.printed.half_unit),
            ),
            expected: if REDDY_CHAO_BEYOND_PRINT.contains(&r.a_over_h) {
                Expected::KnownDiscrepancy {
                    cause: format!(
                        "source: the transcribed values are above exact Navier FSDT with rotatory inertia by a gap that grows as the plate thins ({trend}), which no shear or rotatory-inertia difference does (both fade as a/h grows){against_exact}: the transcribed column is not exact FSDT, likely Reddy & Chao's finite-element one; the original table was not consulted"
                    ),
                }
            } else {
                Expected::Pass
            },
            ..Check::default()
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

fn leissa(checks: &mut CheckList) -> Section {
    let (e, nu, rho) = (200e9, 0.3, 7800.0);
    let a = 1.0;
    let h = a / THIN_A_OVER_H;
    let d = e * h.powi(3) / (12.0 * (1.0 - nu * nu));
    let mut table = Table::new(&[
        "a/b",
        "(m, n)",
        "λ exact",
        "λ FSDT, a/h = 1e5",
        "difference",
    ]);
    for ratio in LEISSA_ASPECT_RATIOS {
        let plate = Plate::new(
            a,
            a / ratio,
            rho,
            Laminate::isotropic(e, nu, h),
            PAPER_SHEAR_CORRECTION,
        );
        for (m, n) in LEISSA_MODES {
            let exact = PI * PI * ((m * m) as f64 + ratio * ratio * (n * n) as f64);
            let omega = 2.0 * PI * plate.frequency_in_air_hz(Mode { m, n });
            let ours = omega * a * a * (rho * h / d).sqrt();
            checks.add(Check {
                name: format!("Leissa a/b = {} ({m},{n}): λ = ωa²√(ρh/D)", sig(ratio, 3)),
                source: "exact solution: Leissa (1969) Eq. (4.20), λ = π²(m² + (a/b)²n²), the simply-supported classical plate (tabulated at these a/b by Leissa 1973)".into(),
                computed: ours,
                reference: exact,
                unit: "1".into(),
                tolerance: Tolerance::absolute(
                    LEISSA_HALF_UNIT,
                    "Leissa prints λ to four decimals; at a/h = 1e5 FSDT's shear correction is ≈ 1e-8 of λ",
                ),
                ..Check::default()
            });
            table.row(vec![
                sig(ratio, 3),
                format!("({m},{n})"),
                format!("{exact:.4}"),
                format!("{ours:.4}"),
                sig(ours - exact, 2),
            ]);
        }
    }
    Section::new(
        "Classical closed form (Leissa 1969) on a very thin plate",
        vec![Block::Table(table)],
    )
}

pub fn run(store: &ReferenceStore) -> Result<CaseOutput, HarnessError> {
    let mut checks = CheckList::new(NAME);
    let fv52 = fv52(store, &mut checks)?;
    let thin = thin_plate(store, &mut checks)?;
    let mindlin = mindlin_isotropic(store, &mut checks)?;
    let (whitney_pagano, exact_fsdt) = whitney_pagano(store, &mut checks)?;
    let sections = vec![
        fv52,
        thin,
        mindlin,
        whitney_pagano,
        reddy_chao(store, &mut checks, &exact_fsdt)?,
        leissa(&mut checks),
    ];
    Ok(CaseOutput {
        name: NAME.into(),
        title: TITLE.into(),
        reproduces: "The model's in-air frequencies against published plate benchmarks: NAFEMS FV52 (thick plate, 3-D), NAFEMS' thin simply-supported plate, Mindlin plates (Liew et al. 1993; Hashemi & Arsanjani 2005), Whitney & Pagano's exact FSDT of a cross-ply laminate, Reddy & Chao's laminate, and Leissa's classical closed form; rotatory inertia (`rotary_inertia = true`) on the thick plates."
            .into(),
        checks: checks.records,
        sections,
        notes: vec![
            "Both laminated tables are second-hand (reference/literature/README.md). Whitney & Pagano's exact FSDT values come from a published table that reproduces them (Natarajan et al., arXiv:1312.4032, Table 6), as transcribed in the test suite of saullocastro/panels; the model meets all six to their printed digits. The Reddy & Chao transcription, of the same stack, is not met and is declared.".into(),
        ],
        ..CaseOutput::default()
    })
}
