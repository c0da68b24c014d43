//! Table 3 (Sec. 4.2): natural frequencies of the first four bi-symmetric modes, in air and in
//! water with the original (Eq. 26) and improved (Eq. 28) added mass, steel and CFRP plates,
//! a/h = 69 (a = 400 mm) and 17 (a = 100 mm).
//!
//! Reproduction: our analytical frequencies against the paper's analytical columns, tolerance =
//! printed rounding (½ unit of the last digit) plus, for CFRP, the propagated rounding of the
//! Table 2 lamina constants (measured values printed to 3 significant digits). Validation: our
//! values against the LS-DYNA/USA columns with the paper's own ±15 % validity claim (Sec. 6).
//! The printed discrepancy columns are recomputed from the printed frequencies.

use crate::error::InputError;
use crate::harness::HarnessError;
use crate::harness::claims::Claim;
use crate::harness::compare::{Check, CheckList, Expected, Kind, Relation, Tolerance, slug};
use crate::harness::prose::Prose;
use crate::harness::rounding::{frequencies, lamina_rounding_hz};
use crate::harness::slots::LSDYNA_REL_TOL;
use crate::harness::{
    Block, CaseOutput, Interpretation, ReadingScore, Section, Table, rms_and_max,
};
use crate::model::fluid::Fluid;
use crate::model::fluid::added_mass::AddedMassModel;
use crate::model::plate::{Mode, Plate};
use crate::model::readings::{
    AspectCorrection, CfrpStacking, ImprovedModeFactor, Reading, TwistCoupling,
};
use crate::numfmt::{percent, sig};
use crate::paper::{self, Paper};
use crate::reference::{PrintedValue, ReferenceStore, ReferenceTable};

mod claims;
mod exact_added_mass;
mod layout;
mod navier_cost;
mod rotary_inertia;
mod row_checks;

use claims::claim_checks;
use layout::layout_tables;

use row_checks::row_checks;

pub const NAME: &str = "table3";
pub const TITLE: &str = "Table 3: natural frequencies in air and in water";
const FILE: &str = "paper/table3_frequencies.csv";

/// One Table 3 row as transcribed.
struct Row {
    material: String,
    a_over_h: String,
    mode: Mode,
    air: PrintedValue,
    air_numerical: PrintedValue,
    discrep_air: PrintedValue,
    water_numerical: PrintedValue,
    water_original: PrintedValue,
    water_improved: PrintedValue,
    discrep_original: PrintedValue,
    discrep_improved: PrintedValue,
}

impl Row {
    fn label(&self) -> String {
        format!(
            "{} a/h={} [{},{}]",
            self.material, self.a_over_h, self.mode.m, self.mode.n
        )
    }
    /// The row in a check id: `steel_a_h_17_mode_1_1`.
    fn key(&self) -> String {
        slug(&format!(
            "{} a/h {} mode {} {}",
            self.material, self.a_over_h, self.mode.m, self.mode.n
        ))
    }
    fn provenance(&self, column: &str) -> String {
        format!(
            "Table 3, {} a/h = {}, mode [{},{}], column \"{column}\"",
            self.material, self.a_over_h, self.mode.m, self.mode.n
        )
    }
    /// The paper's three analytical columns (in air, original, improved).
    fn analytical(&self) -> [PrintedValue; 3] {
        [self.air, self.water_original, self.water_improved]
    }
    fn is_cfrp(&self) -> bool {
        self.material == "cfrp"
    }
}

fn read_rows(table: &ReferenceTable) -> Result<Vec<Row>, HarnessError> {
    (0..table.rows.len())
        .map(|i| {
            let p = |c: &str| table.printed(i, c);
            let mode_index = |c: &str| -> Result<u32, HarnessError> {
                let v = table.number(i, c)?;
                if v >= 1.0 && v.fract() == 0.0 && v as u32 % 2 == 1 {
                    Ok(v as u32)
                } else {
                    Err(InputError::Cell {
                        file: table.file.clone(),
                        line: table.rows[i].0,
                        column: c.into(),
                        value: table.text(i, c)?.into(),
                        expected: "an odd mode number 1, 3, 5, ...".into(),
                    }
                    .into())
                }
            };
            Ok(Row {
                material: table.text(i, "material")?.to_string(),
                a_over_h: table.text(i, "a_over_h")?.to_string(),
                mode: Mode {
                    m: mode_index("m")?,
                    n: mode_index("n")?,
                },
                air: p("f_air_analytical_hz")?,
                air_numerical: p("f_air_numerical_hz")?,
                discrep_air: p("discrep_air_pct")?,
                water_numerical: p("f_water_numerical_hz")?,
                water_original: p("f_water_original_hz")?,
                water_improved: p("f_water_improved_hz")?,
                discrep_original: p("discrep_original_pct")?,
                discrep_improved: p("discrep_improved_pct")?,
            })
        })
        .collect()
}

/// The paper's plates of Table 3, built from its tables, under a stacking and a set of readings.
struct Plates<'a> {
    paper: &'a Paper,
}

impl Plates<'_> {
    /// The plate of a row: a/h 69 → a = 400 mm, 17 → a = 100 mm (Sec. 5).
    fn of(
        &self,
        row: &Row,
        stacking: CfrpStacking,
        reading: Reading,
    ) -> Result<Plate, HarnessError> {
        let side = match row.a_over_h.as_str() {
            "69" => paper::THIN_SIDE_M,
            "17" => paper::THICK_SIDE_M,
            other => {
                return Err(InputError::Malformed {
                    file: FILE.into(),
                    message: format!(
                        "a_over_h `{other}` is not one of the paper's plates (69, 17)"
                    ),
                }
                .into());
            }
        };
        let plate = match row.material.as_str() {
            "steel" => self.paper.steel_plate(side),
            "cfrp" => self.paper.cfrp_plate(side, stacking),
            other => {
                return Err(InputError::Malformed {
                    file: FILE.into(),
                    message: format!("material `{other}` is not one of the paper's (steel, cfrp)"),
                }
                .into());
            }
        };
        Ok(plate.with_reading(reading))
    }

    /// Relative errors of the reproduction columns selected by `columns` under a reading.
    fn errors(
        &self,
        rows: &[Row],
        reading: Reading,
        stacking: CfrpStacking,
        columns: &[usize],
        only_cfrp: bool,
    ) -> Result<Vec<f64>, HarnessError> {
        let mut errors = Vec::new();
        for row in rows.iter().filter(|r| !only_cfrp || r.is_cfrp()) {
            let f = frequencies(
                &self.of(row, stacking, reading)?,
                &Fluid::SEA_WATER,
                row.mode,
            );
            let printed = row.analytical().map(|p| p.value);
            for &c in columns {
                errors.push((f[c] - printed[c]) / printed[c]);
            }
        }
        Ok(errors)
    }
}

fn interpretations(rows: &[Row], plates: &Plates) -> Result<Vec<Interpretation>, HarnessError> {
    let d = Reading::default();
    let stack = CfrpStacking::default();
    let mut out = Vec::new();

    let twist = [
        (
            "K23 = (mnπ²/ab)(D11 + D66), as printed in (A6)",
            TwistCoupling::AsPrinted,
        ),
        (
            "K23 = (mnπ²/ab)(D12 + D66), Reddy (2004)",
            TwistCoupling::Reddy,
        ),
    ];
    let mut readings = Vec::new();
    for (label, t) in twist {
        let r = Reading {
            twist_coupling: t,
            ..d
        };
        readings.push(ReadingScore::new(
            label,
            &plates.errors(rows, r, stack, &[0, 1, 2], false)?,
        ));
    }
    out.push(Interpretation {
        question: "Eq. (A6) coupling term".into(),
        evidence: "all 48 analytical frequencies of Table 3".into(),
        readings,
        gated: 1,
    });

    let aspect = [
        (
            "f(a/b) polynomial as printed, f(1) = 0.9898",
            AspectCorrection::AsPrinted,
        ),
        (
            "f(a/b) normalized so that f(1) = 1",
            AspectCorrection::NormalizedToUnitSquare,
        ),
    ];
    let mut readings = Vec::new();
    for (label, a) in aspect {
        let r = Reading {
            aspect_correction: a,
            ..d
        };
        readings.push(ReadingScore::new(
            label,
            &plates.errors(rows, r, stack, &[1, 2], false)?,
        ));
    }
    out.push(Interpretation {
        question: "Eq. (26) aspect correction f(a/b) for a = b".into(),
        evidence: "the 32 in-water analytical frequencies of Table 3".into(),
        readings,
        gated: 1,
    });

    let improved = [
        (
            "Σ 64/(m n j² π⁴), as printed in (28)",
            ImprovedModeFactor::AsPrinted,
        ),
        (
            "Σ 64/(m² n² j² π⁴), the square of (27)",
            ImprovedModeFactor::SquaredLikeEq27,
        ),
    ];
    let mut readings = Vec::new();
    for (label, f) in improved {
        let r = Reading {
            improved_mode_factor: f,
            ..d
        };
        readings.push(ReadingScore::new(
            label,
            &plates.errors(rows, r, stack, &[2], false)?,
        ));
    }
    out.push(Interpretation {
        question: "Eq. (28) mode-index factor".into(),
        evidence: "the 16 improved in-water analytical frequencies of Table 3".into(),
        readings,
        gated: 0,
    });

    let mut readings = Vec::new();
    for s in CfrpStacking::ALL {
        readings.push(ReadingScore::new(
            s.label(),
            &plates.errors(rows, d, s, &[0, 1, 2], true)?,
        ));
    }
    out.push(Interpretation {
        question: "CFRP stacking [±45/0/0/0/±45/0/0/0/90/90]S, \"20 plies of about 0.288 mm\""
            .into(),
        evidence: "the 24 CFRP analytical frequencies of Table 3".into(),
        readings,
        gated: 0,
    });
    Ok(out)
}

/// The couplings the Navier solution neglects, for the gated CFRP stacking.
fn couplings_text(paper: &Paper) -> String {
    let cfrp = paper
        .cfrp_plate(paper::THICK_SIDE_M, CfrpStacking::default())
        .section();
    format!(
        "The Navier solution assumes D16 = D26 = 0. For the gated CFRP stacking ({}): \
         D11 = {} N·m, D22 = {} N·m, D12 = {} N·m, D66 = {} N·m, D16 = {} N·m ({} of D11), \
         D26 = {} N·m ({} of D22); A44 = {} N/m, A55 = {} N/m (k = 5/6). \
         The neglected couplings are a few per cent of the principal stiffnesses; the Ritz \
         comparison above measures the error they introduce in the in-air frequencies.\n",
        CfrpStacking::default().label(),
        sig(cfrp.d11_n_m, 4),
        sig(cfrp.d22_n_m, 4),
        sig(cfrp.d12_n_m, 4),
        sig(cfrp.d66_n_m, 4),
        sig(cfrp.d16_n_m, 4),
        percent(cfrp.d16_n_m / cfrp.d11_n_m),
        sig(cfrp.d26_n_m, 4),
        percent(cfrp.d26_n_m / cfrp.d22_n_m),
        sig(cfrp.a44_n_per_m, 4),
        sig(cfrp.a55_n_per_m, 4),
    )
}

/// The Table 3 rows (see [`crate::harness::Case::inputs`]).
pub fn read_inputs(store: &ReferenceStore) -> Result<(), HarnessError> {
    read_rows(&store.table(FILE)?)?;
    Ok(())
}

pub fn run(store: &ReferenceStore) -> Result<CaseOutput, HarnessError> {
    let rows = read_rows(&store.table(FILE)?)?;
    let paper = Paper::load(store)?;
    let plates = Plates { paper: &paper };
    let mut checks = CheckList::new(NAME);

    let interpretations = interpretations(&rows, &plates)?;
    for i in &interpretations {
        i.gate(
            &mut checks,
            &slug(&i.question),
            &format!("reading gated for {} is the best supported", i.question),
        );
    }

    let mut layout = layout_tables();
    for row in &rows {
        let plate = plates.of(row, CfrpStacking::default(), Reading::default())?;
        let ours = frequencies(&plate, &Fluid::SEA_WATER, row.mode);
        let lamina = if row.is_cfrp() {
            lamina_rounding_hz(
                &plate,
                &Fluid::SEA_WATER,
                row.mode,
                &paper.cfrp_lamina_half_units,
            )
        } else {
            [0.0; 3]
        };
        let recomputed = row_checks(&mut checks, row, &ours, &lamina);
        layout.row(row, &ours, &recomputed);
    }
    let stated_gap = Prose::load(store)?.get("cfrp_added_mass_gap_11")?;
    claim_checks(&mut checks, &rows, &plates, &paper, &stated_gap)?;
    let exact = exact_added_mass::exact_added_mass(&mut checks, &rows, &plates, &stated_gap)?;
    let rotary = rotary_inertia::rotary_inertia(&rows, &plates)?;
    let navier_cost = navier_cost::navier_cost(&mut checks, &rows, &plates)?;

    Ok(CaseOutput {
        name: NAME.into(),
        title: TITLE.into(),
        reproduces: "The 48 analytical natural frequencies of Table 3 (FSDT Navier stiffness, Appendix A; \
                     Greenspon Eq. (26) and improved Eq. (28) added mass), their validation against the \
                     LS-DYNA/USA columns, and the printed discrepancy columns."
            .into(),
        checks: checks.records,
        sections: vec![
            Section::new(
                "Table 3 in the paper's layout",
                vec![
                    Block::Text("The analytical frequencies, as printed and ours:\n\n".into()),
                    Block::Table(layout.frequencies),
                    Block::Text("\nIn air, against LS-DYNA/USA (DAA1):\n\n".into()),
                    Block::Table(layout.in_air),
                    Block::Text("\nIn water, against LS-DYNA/USA (DAA1):\n\n".into()),
                    Block::Table(layout.in_water),
                    Block::Text(
                        "\n¹ (Analytical − Numerical)/Analytical × 100 %. ² Greenspon Eq. (26). ³ Improved Eq. (28), J = 6. \
                         \"recomputed\" uses the paper's printed frequencies; the value in parentheses uses ours.\n"
                            .into(),
                    ),
                ],
            ),
            exact,
            rotary,
            navier_cost,
            Section::new("Neglected bending–twisting couplings", vec![Block::Text(couplings_text(&paper))]),
        ],
        interpretations,
        notes: vec![
            "Validation columns compare with LS-DYNA/USA, an independent numerical model: agreement there is validation of the model, not reproduction of the paper.".into(),
            "ν23 of Table 2 does not enter FSDT with k = 5/6: G23 is used directly.".into(),
        ],
        ..CaseOutput::default()
    })
}
