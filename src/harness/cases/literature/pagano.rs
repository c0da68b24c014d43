//! Pagano (1970): exact 3-D elasticity of the simply-supported cross-ply [0/90/90/0] square
//! plate under a doubly sinusoidal pressure. The exact solution of
//! [`crate::verification::elasticity_3d`] is held against Pagano's printed values first; it then
//! measures what the model's FSDT stresses (`src/model/stress/field.rs`) cost against 3-D
//! elasticity from a/h = 2 to 100.

use super::*;
use crate::model::stress::failure::FailureCriterion;
use crate::model::stress::field::{FieldStresses, GRID_INTERVALS, StressField, Verdict};
use crate::verification::elasticity_3d::{Amplitudes, CrossPlyPlate};

/// The side-to-thickness ratios of the FSDT comparison.
const A_OVER_H: [f64; 6] = [2.0, 4.0, 10.0, 20.0, 50.0, 100.0];

/// One of Pagano's normalized quantities: where it is read and how it is scaled
/// (σ̄ = σ/(q S²), τ̄xz,yz = τ/(q S), w̄ = 100 E2 w/(q h S⁴), S = a/h).
#[derive(Debug, Clone, Copy)]
struct Quantity {
    name: &'static str,
    label: &'static str,
    /// (x/a, y/b) and z/h.
    at: (f64, f64, f64),
    /// The ply (0 = bottom) whose in-plane stresses are read at an interface.
    ply: usize,
}

const QUANTITIES: [Quantity; 9] = [
    Quantity {
        name: "sigma_x_top",
        label: "σ̄x (a/2, b/2, +h/2)",
        at: (0.5, 0.5, 0.5),
        ply: 3,
    },
    Quantity {
        name: "sigma_x_bottom",
        label: "σ̄x (a/2, b/2, −h/2)",
        at: (0.5, 0.5, -0.5),
        ply: 0,
    },
    Quantity {
        name: "sigma_y_upper_quarter",
        label: "σ̄y (a/2, b/2, +h/4)",
        at: (0.5, 0.5, 0.25),
        ply: 2,
    },
    Quantity {
        name: "sigma_y_lower_quarter",
        label: "σ̄y (a/2, b/2, −h/4)",
        at: (0.5, 0.5, -0.25),
        ply: 1,
    },
    Quantity {
        name: "tau_xy_top",
        label: "τ̄xy (0, 0, +h/2)",
        at: (0.0, 0.0, 0.5),
        ply: 3,
    },
    Quantity {
        name: "tau_xy_bottom",
        label: "τ̄xy (0, 0, −h/2)",
        at: (0.0, 0.0, -0.5),
        ply: 0,
    },
    Quantity {
        name: "tau_xz_mid",
        label: "τ̄xz (0, b/2, 0)",
        at: (0.0, 0.5, 0.0),
        ply: 1,
    },
    Quantity {
        name: "tau_yz_mid",
        label: "τ̄yz (a/2, 0, 0)",
        at: (0.5, 0.0, 0.0),
        ply: 1,
    },
    Quantity {
        name: "w_mid",
        label: "w̄ (a/2, b/2, 0)",
        at: (0.5, 0.5, 0.0),
        ply: 1,
    },
];

impl Quantity {
    /// The normalized value of the sine-load field `f` (amplitudes at the quantity's z) at
    /// the quantity's (x, y).
    fn of_3d(&self, f: &Amplitudes, s: f64, e2_pa: f64, h: f64, q: f64) -> f64 {
        let (x, y) = (self.at.0 * PI, self.at.1 * PI);
        let (sx, cx, sy, cy) = (x.sin(), x.cos(), y.sin(), y.cos());
        let ss = sx * sy;
        match self.name {
            "sigma_x_top" | "sigma_x_bottom" => f.sigma_x_pa * ss / (q * s * s),
            "sigma_y_upper_quarter" | "sigma_y_lower_quarter" => f.sigma_y_pa * ss / (q * s * s),
            "tau_xy_top" | "tau_xy_bottom" => f.tau_xy_pa * cx * cy / (q * s * s),
            "tau_xz_mid" => f.tau_xz_pa * cx * sy / (q * s),
            "tau_yz_mid" => f.tau_yz_pa * sx * cy / (q * s),
            _ => 100.0 * e2_pa * f.w_m * ss / (q * h * s.powi(4)),
        }
    }
}

/// The plate of Pagano's case and its exact 3-D solution.
struct PaganoPlate {
    lamina: Lamina,
    solid: OrthotropicSolid,
    /// The plate file, for the error of a load without an exact solution.
    plate_file: std::path::PathBuf,
}

/// The side \[m\] and the sine load's amplitude \[Pa\] (the normalization makes both 1).
const SIDE_M: f64 = 1.0;
const LOAD_PA: f64 = 1.0;

impl PaganoPlate {
    /// The square [0/90/90/0] plate at `a_over_h`.
    fn stack(&self, a_over_h: f64) -> CrossPlyPlate {
        let h = SIDE_M / a_over_h;
        CrossPlyPlate {
            length_x_m: SIDE_M,
            length_y_m: SIDE_M,
            solid: self.solid,
            plies: [0.0, 90.0, 90.0, 0.0]
                .map(|angle| (h / 4.0, angle))
                .to_vec(),
        }
    }

    /// The exact 3-D value of `quantity` at `a_over_h`, normalized as Pagano.
    fn exact(&self, a_over_h: f64, quantity: &Quantity) -> Result<f64, HarnessError> {
        let plate = self.stack(a_over_h);
        let h = plate.thickness_m();
        let response = plate
            .sine_load(1, 1, LOAD_PA)
            .map_err(|e| InputError::Malformed {
                file: self.plate_file.clone(),
                message: format!("no exact 3-D solution: {e}"),
            })?;
        let f = response.at(quantity.at.2 * h, quantity.ply);
        Ok(quantity.of_3d(&f, a_over_h, self.lamina.e2_pa, h, LOAD_PA))
    }
}

/// One FSDT − 3-D gap: (a/h, quantity, relative gap).
type Gap = (f64, &'static str, f64);

/// The exact solution against Pagano's printed values (second-hand), then the model's FSDT
/// against the exact solution; returns the section.
pub(super) fn pagano(
    store: &ReferenceStore,
    checks: &mut CheckList,
) -> Result<Section, HarnessError> {
    let plate_file = "literature/pagano_cross_ply_sine_plate.csv";
    let (_, lamina, solid) = cross_ply_solid(store, plate_file, "0/90/90/0", "four equal plies")?;
    let e2_pa = lamina.e2_pa;
    let plate = PaganoPlate {
        lamina,
        solid,
        plate_file: store.root.join(plate_file),
    };
    let printed_at = printed_checks(store, &plate, checks)?;
    let (table, gaps) = fsdt_table(&plate, &printed_at)?;
    gap_order_checks(&gaps, checks);
    let shear_gap_range = |from_a_over_h: f64| {
        gaps.iter()
            .filter(|(s, name, _)| {
                *s >= from_a_over_h && (name.starts_with("tau_xz") || name.starts_with("tau_yz"))
            })
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), g| {
                (lo.min(g.2), hi.max(g.2))
            })
    };
    let (shear_range, thin_shear_range) = (shear_gap_range(0.0), shear_gap_range(10.0));
    Ok(Section::new(
        "Pagano (1970): exact 3-D elasticity of a cross-ply plate under a sine load, and what FSDT's stresses cost",
        vec![
            Block::Text(format!(
                "[0/90/90/0] with four equal plies, square, simply supported, q sin(πx/a) sin(πy/a) on the top face; E1/E2 = {}, E3/E2 = {}, G12/E2 = {}, G13/E2 = {}, G23/E2 = {}, ν12 = {}, ν13 = {}, ν23 = {}. Normalized as Pagano: σ̄ = σ/(q S²), τ̄xz,yz = τ/(q S), w̄ = 100 E2 w/(q h S⁴), S = a/h. The exact 3-D solution (src/verification/elasticity_3d.rs: Pagano's state space, solved by an impedance sweep) meets Pagano's printed values (second-hand, reference/literature/README.md) at every digit. Against it the model's FSDT (k = 5/6, one mode: the load is the (1,1) mode exactly) is low by a theory difference that falls as (h/a)²: the in-plane stresses and the deflection are within {} at a/h = 100 and {} to {} off at a/h = 2. FSDT's transverse shear stresses are recovered by equilibrium through the thickness (src/model/stress/field.rs), as the run's stress summary reports them: at the mid-plane they are {} to {} off the exact values at a/h = 2 to 100, and {} to {} from a/h = 10 on, the gap falling as (h/a)² like the others (checked).\n\n",
                sig(plate.lamina.e1_pa / e2_pa, 3),
                sig(plate.solid.e3_pa / e2_pa, 3),
                sig(plate.lamina.g12_pa / e2_pa, 3),
                sig(plate.lamina.g13_pa / e2_pa, 3),
                sig(plate.lamina.g23_pa / e2_pa, 3),
                sig(plate.lamina.nu12, 3),
                sig(plate.solid.nu13, 3),
                sig(plate.solid.nu23, 3),
                percent(
                    gap_range(&gaps, 100.0)
                        .1
                        .abs()
                        .max(gap_range(&gaps, 100.0).0.abs())
                ),
                percent(gap_range(&gaps, 2.0).1),
                percent(gap_range(&gaps, 2.0).0),
                percent(shear_range.0),
                percent(shear_range.1),
                percent(thin_shear_range.0),
                percent(thin_shear_range.1),
            )),
            Block::Table(table),
        ],
    ))
}

/// Pagano's printed values against the exact solution; returns them by (a/h, quantity).
#[allow(clippy::type_complexity)]
fn printed_checks(
    store: &ReferenceStore,
    plate: &PaganoPlate,
    checks: &mut CheckList,
) -> Result<Vec<(f64, &'static str, PrintedValue)>, HarnessError> {
    let file = "literature/pagano_cross_ply_sine_values.csv";
    let rows = store.table(file)?;
    let mut printed_at: Vec<(f64, &'static str, PrintedValue)> = Vec::new();
    for i in 0..rows.rows.len() {
        let a_over_h =
            rows.number_where(i, "a_over_h", positive, "a side-to-thickness ratio > 0")?;
        let name = rows.text(i, "quantity")?;
        let quantity =
            QUANTITIES
                .iter()
                .find(|q| q.name == name)
                .ok_or_else(|| InputError::Malformed {
                    file: store.root.join(file),
                    message: format!(
                        "row {}: quantity {name:?} is not one of {:?}",
                        i + 1,
                        QUANTITIES.map(|q| q.name)
                    ),
                })?;
        let printed = rows.printed(i, "value")?;
        let ours = plate.exact(a_over_h, quantity)?;
        printed_at.push((a_over_h, quantity.name, printed));
        checks.add(
            Kind::BeyondThePaper,
            format!("pagano_sine_load/a_h_{a_over_h}/{}", quantity.name),
            Check {
                name: format!(
                    "Pagano 3-D elasticity, [0/90/90/0] square plate under a sine load, a/h = {}: {}, against our exact 3-D solution",
                    sig(a_over_h, 3),
                    quantity.label
                ),
                source: format!(
                    "N. J. Pagano, J. Compos. Mater. 4 (1970) 20–34, as quoted in Table 1.1 of a least-squares finite-element study (stored copy newlib.net/nw_rd962305/p12; reference/{file}, row {}); ours: src/verification/elasticity_3d.rs",
                    i + 1
                ),
                computed: ours,
                ..Check::against_printed(&printed, "1", "half a unit of the printed last digit: the same theory, solved exactly")
            },
        );
    }
    Ok(printed_at)
}

/// The model's FSDT against the exact solution: the table and every gap.
fn fsdt_table(
    plate: &PaganoPlate,
    printed_at: &[(f64, &'static str, PrintedValue)],
) -> Result<(Table, Vec<Gap>), HarnessError> {
    let (lamina, e2_pa, side, q) = (&plate.lamina, plate.lamina.e2_pa, SIDE_M, LOAD_PA);
    let mut table = Table::new(&[
        "a/h",
        "quantity",
        "3-D exact, ours",
        "Pagano, printed",
        "FSDT, ours",
        "FSDT − 3-D",
    ]);
    let mut gaps: Vec<Gap> = Vec::new();
    for a_over_h in A_OVER_H {
        let fsdt = fsdt_sine_load(lamina, side, a_over_h, q);
        for quantity in QUANTITIES
            .iter()
            .filter(|q| !q.name.ends_with("bottom") && !q.name.ends_with("lower_quarter"))
        {
            let three_d = plate.exact(a_over_h, quantity)?;
            let model = fsdt.value(quantity, a_over_h, e2_pa, q);
            let gap = model / three_d - 1.0;
            gaps.push((a_over_h, quantity.name, gap));
            let printed = printed_at
                .iter()
                .find(|(s, n, _)| *s == a_over_h && *n == quantity.name)
                .map_or("—".to_string(), |(_, _, p)| p.as_printed());
            table.row(vec![
                sig(a_over_h, 3),
                quantity.label.to_string(),
                sig(three_d, 6),
                printed,
                sig(model, 5),
                percent(gap),
            ]);
        }
    }
    Ok((table, gaps))
}

/// The theory difference falls as (h/a)² in the thin limit: the gap at a/h = 50 over that at
/// a/h = 100, per quantity.
fn gap_order_checks(gaps: &[Gap], checks: &mut CheckList) {
    for name in [
        "sigma_x_top",
        "sigma_y_upper_quarter",
        "tau_xy_top",
        "tau_xz_mid",
        "tau_yz_mid",
        "w_mid",
    ] {
        let gap = |s: f64| {
            gaps.iter()
                .find(|(a, n, _)| *a == s && *n == name)
                .map(|g| g.2)
                .expect("every quantity at every a/h")
        };
        let quantity = QUANTITIES.iter().find(|q| q.name == name).expect("listed");
        checks.add(
            Kind::BeyondThePaper,
            format!("pagano_sine_load/fsdt_gap_order/{name}"),
            Check {
                name: format!(
                    "FSDT against exact 3-D elasticity, {}: the gap at a/h = 50 over the gap at a/h = 100 (a theory difference of order (h/a)² gives 4)",
                    quantity.label
                ),
                source: "exact 3-D solution (src/verification/elasticity_3d.rs) against the static Navier FSDT (k = 5/6) of src/model/stress/field.rs, both ours".into(),
                computed: gap(50.0) / gap(100.0),
                reference: 4.0,
                unit: "1".into(),
                tolerance: Tolerance::relative(
                    0.1,
                    "each gap carries the next term of the expansion, (h/a)⁴, whose share at a/h = 50 is of order (h/a)²·E1/G13 = 2 %; twice that for a ratio of two gaps, with margin",
                ),
                ..Check::default()
            },
        );
    }
}

/// The smallest and largest FSDT − 3-D gap at `a_over_h` over the in-plane stresses and the
/// deflection.
fn gap_range(gaps: &[(f64, &'static str, f64)], a_over_h: f64) -> (f64, f64) {
    gaps.iter()
        .filter(|(s, name, _)| {
            *s == a_over_h && !name.starts_with("tau_xz") && !name.starts_with("tau_yz")
        })
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), g| {
            (lo.min(g.2), hi.max(g.2))
        })
}

/// The model's FSDT under q sin(πx/a) sin(πy/b): the (1,1) mode alone carries the load exactly,
/// W11 = q / K11, and the stresses come from the stress field of the run's stress output.
struct FsdtSineLoad {
    field: StressField,
    stresses: FieldStresses,
    w11_m: f64,
    thickness_m: f64,
}

fn fsdt_sine_load(lamina: &Lamina, side_m: f64, a_over_h: f64, q: f64) -> FsdtSineLoad {
    let h = side_m / a_over_h;
    let plate = Plate::new(
        side_m,
        side_m,
        CROSS_PLY_DENSITY_KG_PER_M3,
        Laminate {
            lamina: *lamina,
            ply_thickness_m: h / 4.0,
            angles_deg: vec![0.0, 90.0, 90.0, 0.0],
        },
        PAPER_SHEAR_CORRECTION,
    );
    let w11_m = q / plate.modal_stiffness_n_per_m3(Mode { m: 1, n: 1 });
    let field = StressField::new(
        &plate,
        1,
        Verdict::Lamina {
            strengths: None,
            criterion: FailureCriterion::TsaiWu,
        },
        None,
    )
    .expect("a laminate without rotary inertia or membrane has a stress field");
    let stresses = field.stresses(&[w11_m]);
    FsdtSineLoad {
        field,
        stresses,
        w11_m,
        thickness_m: h,
    }
}

impl FsdtSineLoad {
    /// The quantity's normalized FSDT value. The field's stresses are in ply axes: the 0° plies'
    /// (σ1, τ12, τ13) are (σx, τxy, τxz), the 90° plies' σ1 is σy and (τ13, τ23) are (τyz, −τxz);
    /// the transverse shear is the field's, recovered by equilibrium.
    fn value(&self, quantity: &Quantity, s: f64, e2_pa: f64, q: f64) -> f64 {
        let h = self.thickness_m;
        let k = GRID_INTERVALS as f64;
        let point = self.field.grid_point(
            (quantity.at.0 * k).round() as usize,
            (quantity.at.1 * k).round() as usize,
        );
        let index = |faces: &[crate::model::stress::field::Face]| {
            let face = faces
                .iter()
                .position(|f| f.ply == quantity.ply && (f.z_m - quantity.at.2 * h).abs() < 1e-9 * h)
                .expect("each quantity sits on a ply face or the mid-plane of the field");
            point * faces.len() + face
        };
        let in_plane = self.stresses.in_plane_pa[index(self.field.faces())];
        let transverse = self.stresses.transverse_pa[index(self.field.shear_faces())];
        match quantity.name {
            "sigma_x_top" | "sigma_y_upper_quarter" => in_plane[0] / (q * s * s),
            "tau_xy_top" => in_plane[2] / (q * s * s),
            // The mid-plane ply is at 90°.
            "tau_xz_mid" => transverse[1].abs() / (q * s),
            "tau_yz_mid" => transverse[0].abs() / (q * s),
            _ => 100.0 * e2_pa * self.w11_m / (q * h * s.powi(4)),
        }
    }
}
