//! A published worked failure example: the Tsai–Hill reserve factors of the plies of a
//! 20-ply T300/BSL914 laminate under in-plane loads, Aérospatiale's composite stress manual,
//! example C6 (second-hand, `reference/literature/README.md`), against the model's own
//! in-plane ply stresses (`membrane_stress_per_force`: ε⁰ = A⁻¹N, σ = Q̄ε⁰ in the ply's axes,
//! the path of the large-deflection membrane stresses) and its Tsai–Hill criterion
//! (`src/model/stress/failure.rs`). The reserve factor is the strength ratio, 1/index.

use super::*;
use crate::error::InputError;
use crate::harness::compare::Expected;
use crate::model::membrane::MembraneCompliance;
use crate::model::plate::laminate::Lamina;
use crate::model::stress::failure::{FailureCriterion, LaminaStrengths, PlyStress, failure_index};
use crate::model::stress::membrane_stress_per_force;

const LAMINATE_FILE: &str = "literature/aerospatiale_c6_laminate.csv";
const FACTORS_FILE: &str = "literature/aerospatiale_c6_reserve_factors.csv";
const MPA: f64 = 1e6;

/// The example's laminate, strengths and load, as the reference file gives them.
struct Example {
    laminate: Laminate,
    strengths: LaminaStrengths,
    /// (Nx, Ny, Nxy) \[N/m\].
    load_n_per_m: [f64; 3],
    compliance: MembraneCompliance,
}

fn example(store: &ReferenceStore) -> Result<Example, HarnessError> {
    let rows = store.table(LAMINATE_FILE)?;
    let positive = |column: &str| {
        rows.number_where(0, column, |v| v > 0.0 && v.is_finite(), "a positive number")
    };
    let mpa = |column: &str| positive(column).map(|v| v * MPA);
    let stack = rows.text(0, "angles_deg")?;
    let angles_deg = stack
        .split('/')
        .map(|a| a.trim().parse::<f64>().ok().filter(|a| a.abs() <= 90.0))
        .collect::<Option<Vec<f64>>>()
        .filter(|a| !a.is_empty())
        .ok_or_else(|| InputError::Cell {
            file: rows.file.clone(),
            line: 2,
            column: "angles_deg".into(),
            value: stack.into(),
            expected: "ply angles in degrees (|θ| ≤ 90) separated by '/'".into(),
        })?;
    let g12_pa = mpa("g12_mpa")?;
    let laminate = Laminate {
        lamina: Lamina {
            e1_pa: mpa("e11_mpa")?,
            e2_pa: mpa("e22_mpa")?,
            nu12: rows.number_where(0, "nu12", |v| (0.0..0.5).contains(&v), "0 ≤ ν12 < 0.5")?,
            g12_pa,
            // The in-plane example needs no transverse shear moduli; these are placeholders the
            // membrane stiffness never reads.
            g13_pa: g12_pa,
            g23_pa: g12_pa,
        },
        ply_thickness_m: positive("ply_thickness_mm")? * 1e-3,
        angles_deg,
    };
    let compliance =
        MembraneCompliance::of(&laminate.membrane_stiffness()).map_err(|e| InputError::Cell {
            file: rows.file.clone(),
            line: 2,
            column: "angles_deg".into(),
            value: stack.into(),
            expected: format!("a stack the in-plane solution takes ({e})"),
        })?;
    let load = |column: &str| {
        rows.number_where(0, column, f64::is_finite, "a finite number")
            .map(|v| v * 1e3)
    };
    Ok(Example {
        laminate,
        strengths: LaminaStrengths {
            xt_pa: mpa("f11t_mpa")?,
            xc_pa: mpa("f11c_mpa")?,
            yt_pa: mpa("f22t_mpa")?,
            yc_pa: mpa("f22c_mpa")?,
            s12_pa: mpa("f12s_mpa")?,
            s23_pa: None,
            interlaminar_shear_pa: None,
        },
        load_n_per_m: [
            load("nx_n_per_mm")?,
            load("ny_n_per_mm")?,
            load("nxy_n_per_mm")?,
        ],
        compliance,
    })
}

/// The reserve factor 1/index of `criterion` for `stress`.
fn reserve_factor(criterion: FailureCriterion, s: &LaminaStrengths, stress: &PlyStress) -> f64 {
    1.0 / failure_index(criterion, s, stress)
        .expect("no criterion here needs s23")
        .index
}

pub(super) fn aerospatiale_c6(
    store: &ReferenceStore,
    checks: &mut CheckList,
) -> Result<Section, HarnessError> {
    let ex = example(store)?;
    // The in-plane solution reads only the stack: the sides, density and shear correction of
    // this carrier plate enter no number of the section.
    let plate = Plate::new(0.1, 0.1, 1600.0, ex.laminate.clone(), 5.0 / 6.0);
    let factors = store.table(FACTORS_FILE)?;
    let mut table = Table::new(&[
        "ply angle (°)",
        "σ1 (MPa)",
        "σ2 (MPa)",
        "τ12 (MPa)",
        "RF printed (Tsai–Hill)",
        "RF ours (Tsai–Hill)",
        "difference",
        "RF ours, Tsai–Wu",
        "RF ours, maximum stress",
    ]);
    for i in 0..factors.rows.len() {
        let angle = factors.number_where(
            i,
            "ply_angle_deg",
            |a| a.abs() <= 90.0,
            "a ply angle in degrees, |θ| ≤ 90",
        )?;
        let ply = ex
            .laminate
            .angles_deg
            .iter()
            .position(|a| (a - angle).abs() < 1e-9)
            .ok_or_else(|| InputError::Cell {
                file: factors.file.clone(),
                line: i + 2,
                column: "ply_angle_deg".into(),
                value: format!("{angle}"),
                expected: "the angle of a ply of the example's stack".into(),
            })?;
        let m = membrane_stress_per_force(&plate, &ex.compliance, ply, true);
        let sigma: [f64; 3] =
            std::array::from_fn(|r| (0..3).map(|c| m[r][c] * ex.load_n_per_m[c]).sum());
        let stress = PlyStress {
            sigma_1_pa: sigma[0],
            sigma_2_pa: sigma[1],
            tau_12_pa: sigma[2],
        };
        let printed = factors.printed(i, "reserve_factor")?;
        let ours = reserve_factor(FailureCriterion::TsaiHill, &ex.strengths, &stress);
        checks.add(
            Kind::BeyondThePaper,
            format!("aerospatiale_c6/ply_{angle}/tsai_hill_reserve_factor"),
            Check {
                name: format!(
                    "Aérospatiale example C6: Tsai–Hill reserve factor of the {angle}° plies"
                ),
                source: format!(
                    "Aérospatiale composite stress manual, example C6, as transcribed in okoham/composites (reference/{FACTORS_FILE}, row {}; the laminate, strengths and load in reference/{LAMINATE_FILE}); ours: the in-plane ply stresses of src/model/stress/mod.rs and Tsai–Hill of src/model/stress/failure.rs",
                    i + 1
                ),
                computed: ours,
                expected: Expected::Pass,
                ..Check::against_printed(&printed, "1", "the factor is printed to 2 decimals: ± half a unit; the computation is exact (the in-plane laminate solution and the criterion, no series)")
            },
        );
        table.row(vec![
            format!("{angle}"),
            format!("{:.2}", stress.sigma_1_pa / MPA),
            format!("{:.2}", stress.sigma_2_pa / MPA),
            format!("{:.2}", stress.tau_12_pa / MPA),
            printed.as_printed(),
            format!("{ours:.4}"),
            sig(ours - printed.value, 2),
            format!(
                "{:.4}",
                reserve_factor(FailureCriterion::TsaiWu, &ex.strengths, &stress)
            ),
            format!(
                "{:.4}",
                reserve_factor(FailureCriterion::MaxStress, &ex.strengths, &stress)
            ),
        ]);
    }
    let [nx, ny, nxy] = ex.load_n_per_m.map(|n| n / 1e3);
    Ok(Section::new(
        "A published worked failure example: Aérospatiale's Tsai–Hill reserve factors (example C6)",
        vec![
            Block::Text(format!(
                "{} plies of {} mm, [{}], T300/BSL914 (E11 = {} MPa, E22 = {} MPa, G12 = {} MPa, ν12 = {}; Xt = {}, Xc = {}, Yt = {}, Yc = {}, S12 = {} MPa) under Nx = {nx} N/mm, Ny = {ny} N/mm, Nxy = {nxy} N/mm. Each ply orientation's stresses from the model's in-plane laminate solution (ε⁰ = A⁻¹N, σ = Q̄ε⁰ in the ply's axes), its reserve factor 1/index from the model's Tsai–Hill, (σ1/X)² − σ1σ2/X² + (σ2/Y)² + (τ12/S12)² with X, Y by the stresses' signs; the manual prints the factors to 2 decimals. The Tsai–Wu and maximum-stress factors of the same stresses are shown beside them; the example does not print them.\n\n",
                ex.laminate.angles_deg.len(),
                ex.laminate.ply_thickness_m * 1e3,
                ex.laminate
                    .angles_deg
                    .iter()
                    .map(|a| format!("{a}"))
                    .collect::<Vec<_>>()
                    .join("/"),
                ex.laminate.lamina.e1_pa / MPA,
                ex.laminate.lamina.e2_pa / MPA,
                ex.laminate.lamina.g12_pa / MPA,
                ex.laminate.lamina.nu12,
                ex.strengths.xt_pa / MPA,
                ex.strengths.xc_pa / MPA,
                ex.strengths.yt_pa / MPA,
                ex.strengths.yc_pa / MPA,
                ex.strengths.s12_pa / MPA,
            )),
            Block::Table(table),
        ],
    ))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A bad stack, a negative strength, an angle the stack lacks and an unbalanced stack (its
    /// extension–shear coupling) are refused naming the file and the value.
    #[test]
    fn a_malformed_example_names_file_and_value() {
        let dir = tempfile::tempdir().unwrap();
        std::fs::create_dir_all(dir.path().join("literature")).unwrap();
        let header = "e11_mpa,e22_mpa,g12_mpa,nu12,ply_thickness_mm,f11t_mpa,f11c_mpa,f22t_mpa,f22c_mpa,f12s_mpa,nx_n_per_mm,ny_n_per_mm,nxy_n_per_mm,angles_deg\n";
        let good_factors = "ply_angle_deg,reserve_factor\n0,1.40\n";
        for (laminate, factors, needle) in [
            (
                "130000.,4650.,4650.,0.35,0.13,1200.,1000.,50.,120.,75.,308.3,-22.2,449.2,0/x/0",
                good_factors,
                "0/x/0",
            ),
            (
                "130000.,4650.,4650.,0.35,0.13,-1200.,1000.,50.,120.,75.,308.3,-22.2,449.2,0/90/0",
                good_factors,
                "-1200",
            ),
            (
                "130000.,4650.,4650.,0.35,0.13,1200.,1000.,50.,120.,75.,308.3,-22.2,449.2,0/90/0",
                "ply_angle_deg,reserve_factor\n45,1.40\n",
                "45",
            ),
            (
                "130000.,4650.,4650.,0.35,0.13,1200.,1000.,50.,120.,75.,308.3,-22.2,449.2,0/45/0",
                good_factors,
                "0/45/0",
            ),
        ] {
            std::fs::write(
                dir.path().join(LAMINATE_FILE),
                format!("{header}{laminate}\n"),
            )
            .unwrap();
            std::fs::write(dir.path().join(FACTORS_FILE), factors).unwrap();
            let store = ReferenceStore::new(dir.path());
            let e = match aerospatiale_c6(&store, &mut CheckList::default()) {
                Err(e) => format!("{e:#}"),
                Ok(_) => panic!("{laminate} / {factors}: accepted"),
            };
            assert!(
                e.contains("aerospatiale_c6_") && e.contains(needle),
                "{laminate} / {factors}: {e}"
            );
        }
    }
}
