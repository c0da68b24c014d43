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

mod exact_added_mass;
mod navier_cost;
mod rotary_inertia;
mod row_checks;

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

/// Table 3 as three tables a reader can take in (the paper's 18 columns side by side are too
/// wide to read): the analytical frequencies, printed and ours; the in-air column against
/// LS-DYNA/USA; the in-water columns against LS-DYNA/USA.
struct Layout {
    frequencies: Table,
    in_air: Table,
    in_water: Table,
}

fn layout_tables() -> Layout {
    let keys = ["Material", "a/h", "Mode"];
    let with_keys = |rest: &[&str]| {
        let mut columns = keys.to_vec();
        columns.extend_from_slice(rest);
        Table::new(&columns)
    };
    Layout {
        frequencies: with_keys(&[
            "in air: paper [Hz]",
            "ours [Hz]",
            "in water, original²: paper [Hz]",
            "ours [Hz]",
            "in water, improved³: paper [Hz]",
            "ours [Hz]",
        ]),
        in_air: with_keys(&[
            "in air: LS-DYNA/USA [Hz]",
            "Discrep.¹ paper [%]",
            "recomputed [%]",
            "ours vs LS-DYNA/USA [%]",
        ]),
        in_water: with_keys(&[
            "in water: LS-DYNA/USA [Hz]",
            "Discrep. original paper [%]",
            "recomputed (ours) [%]",
            "Discrep. improved paper [%]",
            "recomputed (ours) [%]",
        ]),
    }
}

impl Layout {
    fn row(&mut self, row: &Row, ours: &[f64; 3], recomputed: &[f64; 3]) {
        let ours_vs = |k: usize, numerical: f64| (ours[k] - numerical) / ours[k] * 100.0;
        let keys = || {
            vec![
                row.material.clone(),
                row.a_over_h.clone(),
                format!("[{},{}]", row.mode.m, row.mode.n),
            ]
        };
        let mut frequencies = keys();
        frequencies.extend([
            row.air.as_printed(),
            format!("{:.1}", ours[0]),
            row.water_original.as_printed(),
            format!("{:.1}", ours[1]),
            row.water_improved.as_printed(),
            format!("{:.1}", ours[2]),
        ]);
        self.frequencies.row(frequencies);
        let mut in_air = keys();
        in_air.extend([
            row.air_numerical.as_printed(),
            row.discrep_air.as_printed(),
            format!("{:.2}", recomputed[0]),
            format!("{:.1}", ours_vs(0, row.air_numerical.value)),
        ]);
        self.in_air.row(in_air);
        let mut in_water = keys();
        in_water.extend([
            row.water_numerical.as_printed(),
            row.discrep_original.as_printed(),
            format!(
                "{:.1} ({:.1})",
                recomputed[1],
                ours_vs(1, row.water_numerical.value)
            ),
            row.discrep_improved.as_printed(),
            format!(
                "{:.1} ({:.1})",
                recomputed[2],
                ours_vs(2, row.water_numerical.value)
            ),
        ]);
        self.in_water.row(in_water);
    }
}

/// The claims of the prose about Table 3.
fn claim_checks(
    checks: &mut CheckList,
    rows: &[Row],
    plates: &Plates,
    paper: &Paper,
    stated_gap: &crate::harness::prose::ProseValue,
) -> Result<(), HarnessError> {
    let mut min_ratio = f64::INFINITY;
    let (mut err_orig, mut err_impr) = (Vec::new(), Vec::new());
    for row in rows {
        let f = frequencies(
            &plates.of(row, CfrpStacking::default(), Reading::default())?,
            &Fluid::SEA_WATER,
            row.mode,
        );
        min_ratio = min_ratio.min(f[1] / f[0]).min(f[2] / f[0]);
        err_orig.push((f[1] - row.water_numerical.value) / row.water_numerical.value);
        err_impr.push((f[2] - row.water_numerical.value) / row.water_numerical.value);
    }
    let halving = Claim::new(
        "Sec. 4.2",
        "the inclusion of water-added mass decreases the in-air natural frequencies to half or even more than half in some cases",
    );
    checks.add(
        Kind::Reproduction,
        "claim/added_mass_halves",
        Check {
            name: "water-added mass halves some in-air frequencies".into(),
            source: halving.cited(),
            computed: min_ratio,
            reference: 0.5,
            unit: "1".into(),
            relation: Relation::AtMost,
            tolerance: Tolerance::absolute(
                0.0,
                "a one-sided claim: the smallest in-water/in-air ratio must be ≤ 0.5",
            ),
            claim: Some(halving),
            ..Check::default()
        },
    );
    checks.add(Kind::Reproduction, "claim/improved_closer_to_lsdyna", Check {
        name: "improved added mass is closer to LS-DYNA/USA than Greenspon".into(),
        source: "Sec. 4.2: \"using the improved formulation of water-added mass, Eq. (28), could bring an improvement to the natural frequencies\"; RMS relative error against the 16 numerical in-water frequencies".into(),
        computed: rms_and_max(&err_impr).0,
        reference: rms_and_max(&err_orig).0,
        unit: "1".into(),
        relation: Relation::AtMost,
        tolerance: Tolerance::absolute(0.0, "a one-sided claim: RMS error with Eq. (28) must not exceed that with Eq. (26)"),
        claim: Some(Claim::new(
            "Sec. 4.2",
            "using the improved formulation of water-added mass, Eq. (28), could bring an improvement to the natural frequencies of the steel and composite plates",
        )),
        ..Check::default()
    });
    // "LS-DYNA ... larger water-added mass ... relative error of about 12% for mode [1,1]" (thick
    // CFRP): the added mass LS-DYNA implies, from its own in-air and in-water frequencies.
    let fundamental = Mode { m: 1, n: 1 };
    let thick_cfrp_11 = rows
        .iter()
        .find(|r| r.is_cfrp() && r.a_over_h == "17" && r.mode == fundamental)
        .ok_or_else(|| InputError::Malformed {
            file: FILE.into(),
            message: "no row cfrp a/h = 17 [1,1]".into(),
        })?;
    let cfrp_thick = paper.cfrp_plate(paper::THICK_SIDE_M, CfrpStacking::default());
    let ms = cfrp_thick.areal_mass_kg_per_m2();
    let (air, water) = (
        thick_cfrp_11.air_numerical.value,
        thick_cfrp_11.water_numerical.value,
    );
    let mf_lsdyna = ms * ((air / water).powi(2) - 1.0);
    let mf_greenspon =
        cfrp_thick.added_mass_kg_per_m2(&Fluid::SEA_WATER, fundamental, AddedMassModel::Greenspon);
    let gap = (mf_lsdyna - mf_greenspon) / mf_lsdyna * 100.0;
    let frequency_gap =
        (thick_cfrp_11.water_original.value - water) / thick_cfrp_11.water_original.value;
    let frequency_rounding_pp = 100.0
        * (thick_cfrp_11.water_numerical.half_unit / thick_cfrp_11.water_original.value
            + water / thick_cfrp_11.water_original.value.powi(2)
                * thick_cfrp_11.water_original.half_unit);
    checks.add(Kind::Reproduction, "claim/lsdyna_above_greenspon", Check {
        name: "LS-DYNA/USA added mass above Greenspon, thick CFRP [1,1]".into(),
        source: format!(
            "{}; LS-DYNA's added mass inferred from Table 3 as ms((f_air/f_water)² − 1) with its numerical frequencies",
            stated_gap.source()
        ),
        computed: gap,
        reference: stated_gap.si(1.0),
        unit: "%".into(),
        tolerance: Tolerance::absolute(1.0, "stated \"about 12%\": ±1 unit of the last digit"),
        expected: Expected::KnownDiscrepancy {
            cause: format!(
                "12 % is the in-water frequency discrepancy of Table 3 for this mode (({} − {})/{} = {:.0} %); the added-mass gap the same table implies is about {:.0} %",
                thick_cfrp_11.water_original.as_printed(),
                thick_cfrp_11.water_numerical.as_printed(),
                thick_cfrp_11.water_original.as_printed(),
                100.0 * frequency_gap,
                gap
            ),
            // The stated 12 % is the frequency discrepancy (cause): computed − stated is the
            // added-mass gap minus the frequency gap of the same printed row, within the stated
            // value's last digit and the frequencies' rounding.
            band: crate::harness::compare::Band::absolute(
                gap - 100.0 * frequency_gap - 1.0 - frequency_rounding_pp,
                gap - 100.0 * frequency_gap + 1.0 + frequency_rounding_pp,
                "the stated value is the row's in-water frequency discrepancy (computed from its printed frequencies), not the added-mass gap: computed − stated = added-mass gap − frequency gap, ± the stated value's last digit and the frequencies' rounding",
            ),
        },
        claim: Some(Claim::new(
            "Sec. 3.3",
            "LS-DYNA/USA (DAA1) is found to have a larger water-added mass compared to the water-added mass given by (Greenspon 1961), with a relative error of about 12% for mode [1,1]",
        )),
        ..Check::default()
    });
    Ok(())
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
