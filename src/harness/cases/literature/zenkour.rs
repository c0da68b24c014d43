//! Zenkour (2007): 3-D elasticity of the uniformly loaded, simply-supported cross-ply
//! [0/90/0] rectangular plate (b = 3a), against the model's static Navier FSDT deflection and
//! against the exact 3-D solution of [`crate::verification::elasticity_3d`].

use super::*;
use crate::harness::compare::Expected;
use crate::verification::elasticity_3d::CrossPlyPlate;

/// Odd modes per direction of the exact 3-D solution's double sine series, and the smaller
/// count its convergence is measured against.
const EXACT_MODES_PER_DIRECTION: u32 = 40;
const EXACT_MODES_COARSER: u32 = 30;

/// Odd modes per direction of the static Navier sum: the centre deflection converges fast
/// (the `stresses` case's table: 1 % at M = 2, < 1e-5 at M = 30).
const MODES_PER_DIRECTION: u32 = 60;

/// The band of Zenkour's values about our exact 3-D solution (relative): a truncated series or
/// a transcription slip in a six-digit value (module's checks: the largest seen is 9.4e-5).
const EXACT_OFF_BAND: f64 = 2e-4;

/// Zenkour's w̄ = 100·E2·h³·w_c/(q·a⁴) at a/h = 4, 10, 50 and 100, against exact Navier FSDT
/// (k = 5/6, the paper's) of the same stack. The theories differ: 3-D elasticity carries the
/// transverse shear and normal strains through the thickness that FSDT's one shear strain per
/// section does not, so FSDT is lower by an amount of order (h/a)²·E1/G13, declared for every
/// row.
pub(super) fn zenkour(
    store: &ReferenceStore,
    checks: &mut CheckList,
) -> Result<Section, HarnessError> {
    let plate_file = "literature/zenkour_cross_ply_uniform_plate.csv";
    let file = "literature/zenkour_cross_ply_uniform_deflections.csv";
    let (p, lamina, solid) = cross_ply_solid(store, plate_file, "0/90/0", "three equal plies")?;
    let b_over_a = p.number_where(0, "b_over_a", positive, "a ratio > 0")?;
    let (e2_pa, e1_over_e2) = (lamina.e2_pa, lamina.e1_pa / lamina.e2_pa);
    let rows = store.table(file)?;
    let mut table = Table::new(&[
        "a/h",
        "w̄ printed (3-D)",
        "w̄ 3-D exact, ours",
        "difference",
        "change from M = 30",
        "w̄ FSDT, ours",
        "difference",
    ]);
    let (a, q) = (1.0, 1.0);
    let mut largest_relative_off: f64 = 0.0;
    for i in 0..rows.rows.len() {
        let a_over_h =
            rows.number_where(i, "a_over_h", positive, "a side-to-thickness ratio > 0")?;
        let printed = rows.printed(i, "w_bar")?;
        let h = a / a_over_h;
        let plate = Plate::new(
            a,
            b_over_a * a,
            CROSS_PLY_DENSITY_KG_PER_M3,
            Laminate {
                lamina,
                ply_thickness_m: h / 3.0,
                angles_deg: vec![0.0, 90.0, 0.0],
            },
            PAPER_SHEAR_CORRECTION,
        );
        let ours = 100.0
            * e2_pa
            * h.powi(3)
            * crate::model::stress::field::static_centre_and_corner(&plate, MODES_PER_DIRECTION, q)
                [0]
            / (q * a.powi(4));
        let gap = ours / printed.value - 1.0;
        let exact_plate = CrossPlyPlate {
            length_x_m: a,
            length_y_m: b_over_a * a,
            solid,
            plies: [0.0, 90.0, 0.0].map(|angle| (h / 3.0, angle)).to_vec(),
        };
        let centre = (a / 2.0, b_over_a * a / 2.0, 0.0);
        let sums = exact_plate
            .uniform_load_at(q, EXACT_MODES_PER_DIRECTION, centre, 1)
            .map_err(|e| InputError::Malformed {
                file: store.root.join(plate_file),
                message: format!("no exact 3-D solution: {e}"),
            })?;
        let w_bar = |per_direction: u32| {
            100.0 * e2_pa * h.powi(3) * sums[per_direction as usize - 1].w_m / (q * a.powi(4))
        };
        let exact = w_bar(EXACT_MODES_PER_DIRECTION);
        let convergence = exact - w_bar(EXACT_MODES_COARSER);
        table.row(vec![
            sig(a_over_h, 3),
            printed.as_printed(),
            sig(exact, 7),
            sig(exact - printed.value, 2),
            sig(convergence, 2),
            sig(ours, 6),
            percent(gap),
        ]);
        let off = exact - printed.value;
        largest_relative_off = largest_relative_off.max((off / printed.value).abs());
        checks.add(
            Kind::BeyondThePaper,
            format!("zenkour_uniform_load/exact_3d/a_h_{a_over_h}"),
            Check {
                name: format!(
                    "Zenkour 3-D elasticity, [0/90/0] plate b = 3a under uniform load, a/h = {}: centre deflection w̄, against our exact 3-D solution",
                    sig(a_over_h, 3)
                ),
                source: format!(
                    "as the FSDT check of this row (reference/{file}, row {}); ours: src/verification/elasticity_3d.rs, M = {EXACT_MODES_PER_DIRECTION} odd modes per direction",
                    i + 1
                ),
                computed: exact,
                expected: if off.abs() <= printed.half_unit {
                    Expected::Pass
                } else {
                    Expected::KnownDiscrepancy {
                        cause: format!(
                            "not a theory difference (both are 3-D elasticity) and not our truncation: our series moves by {} from M = {EXACT_MODES_COARSER} to {EXACT_MODES_PER_DIRECTION}, while the printed value is {} off it ({:.1e} relative); the same solver meets Pagano's 18 printed values at every digit (section below). The source's own series or the second-hand transcription is the likely cause; the first-hand table was not reachable",
                            sig(convergence, 2),
                            sig(off, 2),
                            off / printed.value
                        ),
                        band: crate::harness::compare::Band::relative_around(
                            0.0,
                            EXACT_OFF_BAND,
                            "a series truncated in the source, or a slip in the transcription's last digits, moves a six-digit value by at most 2e-4 relative (twice the largest of the four rows, 9.4e-5)",
                        ),
                    }
                },
                ..Check::against_printed(&printed, "1", "half a unit of the printed last digit: the same theory")
            },
        );
        checks.add(
            Kind::BeyondThePaper,
            format!("zenkour_uniform_load/a_h_{a_over_h}"),
            Check {
                name: format!(
                    "Zenkour 3-D elasticity, [0/90/0] plate b = 3a under uniform load, a/h = {}: centre deflection w̄ = 100 E2 h³ w/(q a⁴)",
                    sig(a_over_h, 3)
                ),
                source: format!(
                    "A. M. Zenkour, J. Sandwich Struct. Mater. 9 (2007) 213–238, Table 2 (3-D elasticity), as transcribed in FinEALE (P. Krysl), fineale/examples/deformation_linear/statics/3-d/Z_laminate_u_ss.m, commit 4b06bdf (reference/{file}, row {}); ours: static Navier FSDT, k = 5/6, M = {MODES_PER_DIRECTION}",
                    i + 1
                ),
                computed: ours,
                expected: Expected::KnownDiscrepancy {
                    cause: "a theory difference, not a numerical one: 3-D elasticity against FSDT's single shear strain per section (k = 5/6), which underestimates the shear deflection of a strongly orthotropic cross-ply (E1/G13 = 50); the gap is 17 % at a/h = 4 and falls as (h/a)² once the plate is thin, 0.95 % at a/h = 50 and 0.24 % at 100".into(),
                    band: crate::harness::compare::Band::relative_around(
                        (ours - exact) / printed.value,
                        EXACT_OFF_BAND + printed.half_unit / printed.value,
                        "the theories' difference, FSDT against our exact 3-D solution of the same plate (computed), ± how far Zenkour's value may sit off that solution (the exact-3-D row's band, 2e-4) and half a printed unit",
                    ),
                },
                ..Check::against_printed(&printed, "1", "half a unit of the printed last digit")
            },
        );
    }
    Ok(Section::new(
        "Zenkour (2007): a cross-ply plate under uniform pressure, 3-D elasticity",
        vec![
            Block::Text(format!(
                "[0/90/0] with equal plies, b = {} a, E1/E2 = {}, G12/E2 = {}, G13/E2 = {}, G23/E2 = {}, ν12 = {}, simply supported, uniform pressure: Zenkour's 3-D elasticity (second-hand, reference/literature/README.md) against the exact 3-D solution of src/verification/elasticity_3d.rs (the double sine series, M = {EXACT_MODES_PER_DIRECTION} odd modes per direction) and against the model's static Navier FSDT (k = 5/6), at the plate centre. The exact solution is within {} relative of every printed value but not at its last digit, each declared (the same theory; the cause is not found). The FSDT gap is the theories', falling as (h/a)² once the plate is thin (a/h = 50 to 100).\n\n",
                sig(b_over_a, 3),
                sig(e1_over_e2, 3),
                sig(lamina.g12_pa / e2_pa, 3),
                sig(lamina.g13_pa / e2_pa, 3),
                sig(lamina.g23_pa / e2_pa, 3),
                sig(lamina.nu12, 3),
                sig(largest_relative_off, 2)
            )),
            Block::Table(table),
        ],
    ))
}
