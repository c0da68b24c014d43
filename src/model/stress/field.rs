//! The stresses over the whole plate, beyond the paper's centre stresses of Fig. 11 (Sec. 6:
//! "the current formulations can be readily extended to analyze stresses and strains"): on a
//! grid of (K + 1) × (K + 1) points (K = [`GRID_INTERVALS`], edges, corners and the centre
//! included), on both faces of every ply (an interface between two plies of the same angle
//! once), with the transverse shear of FSDT. Each state W of a
//! run gives the in-plane stresses of every ply face, and [`StressPeaks`] keeps the largest von
//! Mises stress (isotropic) or failure index (laminate, [`crate::model::stress::failure`]), where and
//! when, and the first yield or failure.
//!
//! With the rotations condensed as in Eq. (A1) ((Ψx, Ψy) = R_mn·W_mn, [`crate::model::stress`]):
//! ```text
//! κx = ψx,x,  κy = ψy,y,  κxy = ψx,y + ψy,x        (curvatures, the same at every z)
//! σ_k(z) = Q̄_k z κ  (+ Q̄_k A⁻¹ N in large deflection, the membrane forces N of von Kármán)
//! τxz(z) = −∫_{−h/2}^{z} (σx,x + τxy,y) dz',  τyz(z) = −∫_{−h/2}^{z} (τxy,x + σy,y) dz'
//! ```
//! The transverse shear stresses come from equilibrium through the thickness (the bending
//! stresses' derivatives, integrated ply by ply from the free bottom face), not from FSDT's
//! constitutive law, whose value is constant through a ply: against the exact 3-D solution of
//! Pagano's cross-ply plate the constitutive value measured 17–47 % low at every a/h when that
//! solution was added (2026-12-22); the recovered one is what the `literature` case compares. They are evaluated at every ply face and at the
//! mid-plane (a ply's τ(z) is quadratic with its one extremum at z = 0), on a homogeneous plate
//! 1.5·Q/h there, and vanish at the top face of a symmetric laminate. The membrane's share in
//! large deflection is not in them (on an isotropic plate it is zero: ∂Nx/∂x + ∂Nxy/∂y = 0). The
//! plane-stress criteria of the faces do not use them; the summary reports their largest
//! resultant √(τ13² + τ23²) separately, and a laminate with an interlaminar shear strength is
//! also judged by its delamination index ([`crate::model::stress::failure::interlaminar_index`]) at
//! every shear height inside the plate, as one more failure mode of the same verdict.

use crate::model::membrane::{ForceTables, MembraneCompliance, VonKarman};
use crate::model::plate::Plate;
use crate::model::stress::failure::{
    FailureCriterion, FailureError, FailureIndex, FailureMode, LaminaStrengths, PlyStress,
    PreparedCriterion,
};
use std::sync::Arc;

/// Grid intervals per direction of the whole-plate stress grid: points every a/8 and b/8, so
/// the centre, the mid-edges, the corners and the quarter points are all on it.
pub const GRID_INTERVALS: usize = 8;

/// How the stresses are judged.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Verdict {
    /// An isotropic plate: the von Mises stress of the plate-axes stresses, and yield at
    /// `yield_stress_pa` when given.
    VonMises { yield_stress_pa: Option<f64> },
    /// A laminate: the ply-axes stresses, and the failure index of `criterion` when the
    /// strengths are given.
    Lamina {
        strengths: Option<LaminaStrengths>,
        criterion: FailureCriterion,
    },
}

impl Verdict {
    /// Whether the stresses can be judged (a yield stress or the lamina strengths given).
    pub fn judges(&self) -> bool {
        match self {
            Verdict::VonMises { yield_stress_pa } => yield_stress_pa.is_some(),
            Verdict::Lamina { strengths, .. } => strengths.is_some(),
        }
    }
}

/// A ply face: the ply (0-based from z = −h/2) and its height \[m\].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Face {
    pub ply: usize,
    pub z_m: f64,
}

/// The matrices of one face: curvature → stresses, membrane force → stresses; in the plate
/// axes for an isotropic plate (σx, σy, τxy), in the ply's axes for a laminate (σ1, σ2, τ12).
#[derive(Debug, Clone)]
struct FaceMaps {
    bending: [[f64; 3]; 3],
    membrane: Option<[[f64; 3]; 3]>,
}

/// Rows of the field per grid point: (κx, κy, κxy), then (κx,x, κy,x, κxy,x, κx,y, κy,y,
/// κxy,y) for the equilibrium of the transverse shear.
const FIELD_ROWS: usize = crate::model::plate::basis::BENDING_ROWS;

/// The map from the curvature derivatives (κx,x, κy,x, κxy,x, κx,y, κy,y, κxy,y) to the
/// transverse shear at `face` by equilibrium through the thickness (module doc), in the plate
/// axes (τxz, τyz) for an isotropic plate, in the face's ply axes (τ13, τ23) for a laminate.
fn recovered_shear_map(
    laminate: &crate::model::plate::laminate::Laminate,
    interfaces_m: &[f64],
    face: &Face,
    ply_axes: bool,
) -> [[f64; 6]; 2] {
    let mut map = [[0.0; 6]; 2];
    for (j, &angle) in laminate.angles_deg.iter().enumerate() {
        let (bottom, top) = (interfaces_m[j], interfaces_m[j + 1].min(face.z_m));
        if top <= bottom {
            break;
        }
        // ∫ z dz over the ply's part below the face.
        let moment = 0.5 * (top * top - bottom * bottom);
        let q = laminate
            .lamina
            .rotated_reduced_stiffness(angle.to_radians());
        // σx,x + τxy,y and τxy,x + σy,y of σ = Q̄ z κ, per unit z.
        let x_row = [q[0][0], q[0][1], q[0][2], q[2][0], q[2][1], q[2][2]];
        let y_row = [q[2][0], q[2][1], q[2][2], q[1][0], q[1][1], q[1][2]];
        for i in 0..6 {
            map[0][i] -= moment * x_row[i];
            map[1][i] -= moment * y_row[i];
        }
    }
    if ply_axes {
        let (s, c) = laminate.angles_deg[face.ply].to_radians().sin_cos();
        let [x, y] = map;
        map = [
            std::array::from_fn(|i| c * x[i] + s * y[i]),
            std::array::from_fn(|i| -s * x[i] + c * y[i]),
        ];
    }
    map
}

/// The stress field of one plate and mode set on the whole-plate grid.
#[derive(Debug, Clone)]
pub struct StressField {
    xs_m: Vec<f64>,
    ys_m: Vec<f64>,
    modes: usize,
    /// Per grid point (x-major), the weights on W of the [`FIELD_ROWS`] rows of the field:
    /// `modes` each.
    weights: Vec<f64>,
    faces: Vec<Face>,
    maps: Vec<FaceMaps>,
    /// The heights of the transverse shear: the faces and the mid-plane.
    shear_faces: Vec<Face>,
    shear_maps: Vec<[[f64; 6]; 2]>,
    verdict: Verdict,
    /// The laminate's criterion, prepared once (with strengths).
    prepared: Option<PreparedCriterion>,
    /// In large deflection, the membrane and its synthesis tables at the grid points.
    membrane: Option<(Arc<VonKarman>, ForceTables)>,
    /// [`StressField::mode_bounds`], computed at its first use.
    mode_bounds: std::sync::OnceLock<Option<Vec<f64>>>,
}

/// The stresses of one state on the grid: per point (x-major) and face, the three in-plane
/// stresses \[Pa\], in the axes of [`FaceMaps`]; per point and shear height
/// ([`StressField::shear_faces`]) the two transverse shear stresses \[Pa\] in the same axes.
#[derive(Debug, Clone, PartialEq)]
pub struct FieldStresses {
    pub in_plane_pa: Vec<[f64; 3]>,
    pub transverse_pa: Vec<[f64; 2]>,
}

/// Why a stress field cannot be built.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum StressFieldError {
    #[error(
        "needs the rotations condensed out (structure.rotary_inertia = false): with rotary inertia they are states of their own, which the stress output does not read yet"
    )]
    RotaryInertia,
    #[error("the membrane of large deflection")]
    Membrane(#[from] crate::model::membrane::MembraneError),
    #[error("the failure criterion")]
    Criterion(#[from] FailureError),
}

impl StressField {
    /// The field of `plate` with the odd modes `per_direction` × `per_direction`
    /// ([`Plate::modes`], the order of the run's W), judged by `verdict`; in large deflection
    /// `membrane` is the run's von Kármán membrane (of the same plate and modes).
    pub fn new(
        plate: &Plate,
        per_direction: u32,
        verdict: Verdict,
        membrane: Option<Arc<VonKarman>>,
    ) -> Result<StressField, StressFieldError> {
        StressField::check(plate)?;
        let grid = |length: f64| -> Vec<f64> {
            (0..=GRID_INTERVALS)
                .map(|i| length * i as f64 / GRID_INTERVALS as f64)
                .collect()
        };
        let (xs_m, ys_m) = (grid(plate.length_x_m), grid(plate.length_y_m));
        let modes = plate.modes(per_direction);
        let section = plate.section();
        let rotations: Vec<_> = modes
            .iter()
            .map(|&mode| plate.rotations_per_deflection(&section, mode))
            .collect();
        let weights = plate.basis().bending_rows(&modes, &rotations, &xs_m, &ys_m);
        let laminate = &plate.laminate;
        let z = laminate.interfaces_m();
        // Both faces of every ply, but an interface between two plies of the same angle once
        // (the same Q̄ at the same z: the same stresses), as the lower ply's upper face.
        let angles = &laminate.angles_deg;
        let faces: Vec<Face> = (0..angles.len())
            .flat_map(|ply| {
                let bottom = (ply == 0 || angles[ply - 1] != angles[ply])
                    .then_some(Face { ply, z_m: z[ply] });
                bottom.into_iter().chain([Face {
                    ply,
                    z_m: z[ply + 1],
                }])
            })
            .collect();
        let compliance = match &membrane {
            Some(_) => Some(MembraneCompliance::of(&laminate.membrane_stiffness())?),
            None => None,
        };
        let ply_axes = matches!(verdict, Verdict::Lamina { .. });
        let lamina = &laminate.lamina;
        let maps = faces
            .iter()
            .map(|face| {
                let theta = laminate.angles_deg[face.ply].to_radians();
                let q = lamina.rotated_reduced_stiffness(theta);
                let (s, c) = theta.sin_cos();
                // Plate axes → ply axes of (σx, σy, τxy).
                let t = if ply_axes {
                    [
                        [c * c, s * s, 2.0 * c * s],
                        [s * s, c * c, -2.0 * c * s],
                        [-c * s, c * s, c * c - s * s],
                    ]
                } else {
                    [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]
                };
                let tq = multiply(&t, &q);
                let bending = std::array::from_fn(|i| std::array::from_fn(|j| face.z_m * tq[i][j]));
                let membrane = compliance.as_ref().map(|a| {
                    crate::model::stress::membrane_stress_per_force(plate, a, face.ply, ply_axes)
                });
                FaceMaps { bending, membrane }
            })
            .collect();
        // The transverse shear by equilibrium through the thickness: the ply faces and the
        // mid-plane, where a ply's quadratic τ(z) has its one extremum.
        let mut shear_faces = faces.clone();
        if !faces.iter().any(|f| f.z_m == 0.0) {
            let ply = (0..angles.len())
                .find(|&k| z[k] < 0.0 && z[k + 1] > 0.0)
                .expect("z = 0 lies in a ply when it is no interface");
            let at = shear_faces.partition_point(|f| f.z_m < 0.0);
            shear_faces.insert(at, Face { ply, z_m: 0.0 });
        }
        let shear_maps = shear_faces
            .iter()
            .map(|face| recovered_shear_map(laminate, &z, face, ply_axes))
            .collect();
        let membrane = membrane.map(|m| {
            let tables = m.force_tables(&xs_m, &ys_m);
            (m, tables)
        });
        let prepared = match verdict {
            Verdict::Lamina {
                strengths: Some(strengths),
                criterion,
            } => Some(PreparedCriterion::new(criterion, &strengths)?),
            _ => None,
        };
        Ok(StressField {
            xs_m,
            ys_m,
            modes: modes.len(),
            weights,
            faces,
            maps,
            shear_faces,
            shear_maps,
            verdict,
            prepared,
            membrane,
            mode_bounds: std::sync::OnceLock::new(),
        })
    }

    /// Per mode k, the largest judged value of the unit state ±e_k over the grid, every face
    /// and the transverse shear's delamination index where judged: M_k, so that the judged
    /// value of any state W is at most Σ |W_k|·M_k, when the judged value is sublinear in the
    /// stresses (von Mises; a laminate's largest |σ1| without strengths; maximum stress or
    /// Tsai–Wu, [`PreparedCriterion::is_sublinear`]; the delamination index) and the stresses
    /// are linear in W (no membrane). `None` otherwise. A sweep point skips the samples whose
    /// bound cannot raise its largest judged value ([`StressPeaks::may_rise`]).
    pub fn mode_bounds(&self) -> Option<&[f64]> {
        self.mode_bounds
            .get_or_init(|| {
                let sublinear = match (&self.verdict, &self.prepared) {
                    (Verdict::VonMises { .. }, _) => true,
                    (Verdict::Lamina { .. }, None) => true,
                    (Verdict::Lamina { .. }, Some(c)) => c.is_sublinear(),
                };
                if !sublinear || self.membrane.is_some() {
                    return None;
                }
                let interlaminar = self.interlaminar_shear_pa();
                let bounds = (0..self.modes)
                    .map(|k| {
                        let mut unit = vec![0.0; self.modes];
                        let mut largest = 0.0f64;
                        for sign in [1.0, -1.0] {
                            unit[k] = sign;
                            let st = self.stresses(&unit);
                            for sigma in &st.in_plane_pa {
                                if let Some(j) = self.judge_above(sigma, 0.0) {
                                    largest = largest.max(j.index);
                                }
                            }
                            if let Some(strength) = interlaminar {
                                for tau in &st.transverse_pa {
                                    largest = largest.max(
                                        crate::model::stress::failure::interlaminar_index(
                                            *tau, strength,
                                        ),
                                    );
                                }
                            }
                        }
                        largest
                    })
                    .collect();
                Some(bounds)
            })
            .as_deref()
    }

    /// [`work_mode_steps`] of this field: one evaluation of every grid point and ply face.
    pub fn work_mode_steps(&self) -> f64 {
        let points = self.points() as f64;
        points * (FIELD_ROWS as f64 * self.modes as f64 + 30.0 * self.faces.len() as f64)
            + self
                .membrane
                .as_ref()
                .map_or(0.0, |(m, _)| m.work_mode_steps())
    }

    /// Whether the stresses of `plate` can be computed, before anything is built.
    pub fn check(plate: &Plate) -> Result<(), StressFieldError> {
        if plate.rotary_inertia {
            return Err(StressFieldError::RotaryInertia);
        }
        Ok(())
    }

    pub fn verdict(&self) -> Verdict {
        self.verdict
    }

    /// The interlaminar shear strength \[Pa\] the transverse shear is judged against, if given.
    pub fn interlaminar_shear_pa(&self) -> Option<f64> {
        match self.verdict {
            Verdict::Lamina {
                strengths: Some(s), ..
            } => s.interlaminar_shear_pa,
            _ => None,
        }
    }

    pub fn faces(&self) -> &[Face] {
        &self.faces
    }

    /// Grid points (x-major).
    pub fn points(&self) -> usize {
        self.xs_m.len() * self.ys_m.len()
    }

    /// (x, y) \[m\] of grid point `point`.
    pub fn point_m(&self, point: usize) -> (f64, f64) {
        let ny = self.ys_m.len();
        (self.xs_m[point / ny], self.ys_m[point % ny])
    }

    /// The grid point at the plate centre (a/2, b/2).
    pub fn centre_point(&self) -> usize {
        let half = GRID_INTERVALS / 2;
        self.grid_point(half, half)
    }

    /// The heights of [`FieldStresses::transverse_pa`]: the faces and the mid-plane.
    pub fn shear_faces(&self) -> &[Face] {
        &self.shear_faces
    }

    /// The grid point at (i·a/K, j·b/K), K = [`GRID_INTERVALS`].
    pub fn grid_point(&self, i: usize, j: usize) -> usize {
        i * self.ys_m.len() + j
    }

    /// The stresses of the state with modal deflections `w_m` on the grid.
    pub fn stresses(&self, w_m: &[f64]) -> FieldStresses {
        debug_assert_eq!(w_m.len(), self.modes);
        let forces = self
            .membrane
            .as_ref()
            .map(|(m, tables)| m.forces_at(tables, w_m));
        let faces = self.faces.len();
        let mut in_plane = Vec::with_capacity(self.points() * faces);
        let mut transverse = Vec::with_capacity(self.points() * self.shear_faces.len());
        let dot = |row: &[f64]| dot(row, w_m);
        let rows = FIELD_ROWS * self.modes;
        for point in 0..self.points() {
            let block = &self.weights[point * rows..(point + 1) * rows];
            let field: [f64; FIELD_ROWS] =
                std::array::from_fn(|r| dot(&block[r * self.modes..(r + 1) * self.modes]));
            let n = forces.as_ref().map(|f| {
                let (i, j) = (point / self.ys_m.len(), point % self.ys_m.len());
                [
                    f.nx_n_per_m[(i, j)],
                    f.ny_n_per_m[(i, j)],
                    f.nxy_n_per_m[(i, j)],
                ]
            });
            for map in &self.maps {
                let mut sigma: [f64; 3] = std::array::from_fn(|i| {
                    (0..3).map(|j| map.bending[i][j] * field[j]).sum::<f64>()
                });
                if let (Some(m), Some(n)) = (&map.membrane, &n) {
                    for (s, row) in sigma.iter_mut().zip(m) {
                        *s += row[0] * n[0] + row[1] * n[1] + row[2] * n[2];
                    }
                }
                in_plane.push(sigma);
            }
            for map in &self.shear_maps {
                transverse.push(std::array::from_fn(|i| {
                    (0..6).map(|j| map[i][j] * field[3 + j]).sum::<f64>()
                }));
            }
        }
        FieldStresses {
            in_plane_pa: in_plane,
            transverse_pa: transverse,
        }
    }

    /// The judged value of one face's in-plane stresses: the von Mises stress \[Pa\]
    /// (isotropic), or the failure index (laminate with strengths) and its mode; `None` for a
    /// laminate without strengths.
    pub fn judge(&self, stress: &[f64; 3]) -> Option<FailureIndex> {
        match self.verdict {
            Verdict::VonMises { .. } => Some(FailureIndex {
                index: crate::model::stress::von_mises_pa(stress[0], stress[1], stress[2]),
                mode: None,
            }),
            Verdict::Lamina { .. } => self.prepared.map(|c| {
                c.index(&PlyStress {
                    sigma_1_pa: stress[0],
                    sigma_2_pa: stress[1],
                    tau_12_pa: stress[2],
                })
            }),
        }
    }

    /// [`StressField::judge`] when the judged value is at least `floor` (≥ 0), else `None`,
    /// without its square root below the floor; a laminate without strengths is judged by
    /// |σ1|.
    pub fn judge_above(&self, stress: &[f64; 3], floor: f64) -> Option<FailureIndex> {
        match self.verdict {
            Verdict::VonMises { .. } => {
                let (x, y, t) = (stress[0], stress[1], stress[2]);
                let square = x * x - x * y + y * y + 3.0 * t * t;
                (square >= floor * floor).then(|| FailureIndex {
                    index: square.sqrt(),
                    mode: None,
                })
            }
            Verdict::Lamina { .. } => match &self.prepared {
                Some(c) => c.index_above(
                    &PlyStress {
                        sigma_1_pa: stress[0],
                        sigma_2_pa: stress[1],
                        tau_12_pa: stress[2],
                    },
                    floor,
                ),
                None => (stress[0].abs() >= floor).then(|| FailureIndex {
                    index: stress[0].abs(),
                    mode: None,
                }),
            },
        }
    }

    /// The judged value at which the plate fails: the yield stress \[Pa\] or an index of 1;
    /// `None` without strengths.
    pub fn failure_threshold(&self) -> Option<f64> {
        match self.verdict {
            Verdict::VonMises { yield_stress_pa } => yield_stress_pa,
            Verdict::Lamina { strengths, .. } => strengths.map(|_| 1.0),
        }
    }

    /// A judged value as a fraction of failure: von Mises / yield stress, or the failure index
    /// itself (NaN without strengths).
    pub fn failure_ratio(&self, judged: f64) -> f64 {
        match self.verdict {
            Verdict::VonMises { yield_stress_pa } => {
                yield_stress_pa.map_or(f64::NAN, |y| judged / y)
            }
            Verdict::Lamina { strengths, .. } => strengths.map_or(f64::NAN, |_| judged),
        }
    }

    /// Whether a judged value fails: von Mises ≥ yield stress, failure index ≥ 1.
    pub fn fails(&self, judged: f64) -> bool {
        match self.verdict {
            Verdict::VonMises { yield_stress_pa } => yield_stress_pa.is_some_and(|y| judged >= y),
            Verdict::Lamina { strengths, .. } => strengths.is_some() && judged >= 1.0,
        }
    }
}

/// The static Navier solution of `plate` under a uniform pressure `pressure_pa` at M =
/// `per_direction` odd modes: the centre deflection \[m\], the centre σx on the face z = +h/2
/// and the corner's τxy there \[Pa\] (for an isotropic plate: plate axes), the quantities whose
/// convergence in the modes the tests and the `stresses` case measure.
pub fn static_centre_and_corner(plate: &Plate, per_direction: u32, pressure_pa: f64) -> [f64; 3] {
    let verdict = Verdict::VonMises {
        yield_stress_pa: None,
    };
    let field = StressField::new(plate, per_direction, verdict, None)
        .expect("the static solution condenses the rotations");
    let w = crate::model::stress::static_uniform_pressure_amplitudes_m(
        plate,
        per_direction,
        pressure_pa,
    );
    let basis = plate.basis();
    let (a, b) = (plate.length_x_m / 2.0, plate.length_y_m / 2.0);
    let deflection: f64 = plate
        .modes(per_direction)
        .into_iter()
        .zip(&w)
        .map(|(mode, wi)| basis.shape(mode, a, b) * wi)
        .sum();
    let s = field.stresses(&w);
    let faces = field.faces().len();
    [
        deflection,
        s.in_plane_pa[field.centre_point() * faces + faces - 1][0],
        s.in_plane_pa[faces - 1][2],
    ]
}

/// The work of one whole-plate evaluation ([`StressField::stresses`] and
/// [`StressPeaks::observe`]) in mode-steps (the unit of [`crate::simulate::MAX_MODE_STEPS`],
/// about a nanosecond): [`FIELD_ROWS`] sums over the modes per grid point, and about 30
/// operations per point and ply face for its stresses, criterion and transverse shear.
pub fn work_mode_steps(per_direction: u32, plies: usize) -> f64 {
    let points = ((GRID_INTERVALS + 1) * (GRID_INTERVALS + 1)) as f64;
    points * (FIELD_ROWS as f64 * per_direction.pow(2) as f64 + 30.0 * (2 * plies) as f64)
}

/// Σ a_k b_k in four interleaved partial sums (independent chains the compiler vectorises).
fn dot(a: &[f64], b: &[f64]) -> f64 {
    let mut partial = [0.0; 4];
    let (a4, b4) = (a.chunks_exact(4), b.chunks_exact(4));
    let tail: f64 = a4
        .remainder()
        .iter()
        .zip(b4.remainder())
        .map(|(x, y)| x * y)
        .sum();
    for (x, y) in a4.zip(b4) {
        for i in 0..4 {
            partial[i] += x[i] * y[i];
        }
    }
    (partial[0] + partial[1]) + (partial[2] + partial[3]) + tail
}

fn multiply(a: &[[f64; 3]; 3], b: &[[f64; 3]; 3]) -> [[f64; 3]; 3] {
    std::array::from_fn(|i| std::array::from_fn(|j| (0..3).map(|k| a[i][k] * b[k][j]).sum()))
}

/// Where and when a largest value was found.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FieldPeak {
    pub value: f64,
    pub t_s: f64,
    pub x_m: f64,
    pub y_m: f64,
    pub face: Face,
    pub mode: Option<FailureMode>,
}

/// The largest values of a run's stresses over the whole plate, and the first failure.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct StressPeaks {
    /// The largest judged value (von Mises \[Pa\] or failure index); for a laminate without
    /// strengths the largest |σ1| \[Pa\].
    pub judged: Option<FieldPeak>,
    /// The first instant and place of yield or failure.
    pub first_failure: Option<FieldPeak>,
    /// The largest transverse shear resultant √(τ13² + τ23²) \[Pa\].
    pub transverse_shear: Option<FieldPeak>,
}

impl StressPeaks {
    /// Take the stresses `stresses` of `field` at time `t_s` into the peaks.
    pub fn observe(&mut self, field: &StressField, t_s: f64, stresses: &FieldStresses) {
        let faces = field.faces.len();
        let threshold = field.failure_threshold();
        let mut first_here: Option<FieldPeak> = None;
        for (k, sigma) in stresses.in_plane_pa.iter().enumerate() {
            let (point, face) = (k / faces, field.faces[k % faces]);
            let (x_m, y_m) = field.point_m(point);
            let at = |value: f64, mode: Option<FailureMode>| FieldPeak {
                value,
                t_s,
                x_m,
                y_m,
                face,
                mode,
            };
            // Only a value that may beat the largest so far, or be this instant's largest
            // failure while none is known, is evaluated in full.
            let floor_judged = self.judged.map_or(0.0, |p| p.value);
            let floor_failure = match (self.first_failure, threshold) {
                (None, Some(threshold)) => first_here.map_or(threshold, |p| p.value),
                _ => f64::INFINITY,
            };
            if let Some(judged) = field.judge_above(sigma, floor_judged.min(floor_failure)) {
                if self.judged.is_none_or(|p| judged.index > p.value) {
                    self.judged = Some(at(judged.index, judged.mode));
                }
                if self.first_failure.is_none()
                    && field.fails(judged.index)
                    && first_here.is_none_or(|p| judged.index > p.value)
                {
                    first_here = Some(at(judged.index, judged.mode));
                }
            }
        }
        let shear_faces = field.shear_faces.len();
        let interlaminar = field.interlaminar_shear_pa();
        for (k, tau) in stresses.transverse_pa.iter().enumerate() {
            let shear_sq = tau[0] * tau[0] + tau[1] * tau[1];
            let (x_m, y_m) = field.point_m(k / shear_faces);
            let at = |value: f64, mode: Option<FailureMode>| FieldPeak {
                value,
                t_s,
                x_m,
                y_m,
                face: field.shear_faces[k % shear_faces],
                mode,
            };
            if self
                .transverse_shear
                .is_none_or(|p| shear_sq > p.value * p.value)
            {
                self.transverse_shear = Some(at(shear_sq.sqrt(), None));
            }
            // Delamination: one more mode of the laminate's verdict. Only a shear that may beat
            // the largest index so far, or fail while no failure is known, is judged in full
            // (the squares compared with a margin above rounding, so no candidate is missed).
            if let Some(strength) = interlaminar {
                let loose_sq = shear_sq * (1.0 + 1e-9);
                let above = |index: f64| loose_sq >= (index * strength).powi(2);
                let may_beat = self.judged.is_none_or(|p| above(p.value));
                let may_fail = self.first_failure.is_none()
                    && above(1.0)
                    && first_here.is_none_or(|p| above(p.value));
                if !(may_beat || may_fail) {
                    continue;
                }
                let index = crate::model::stress::failure::interlaminar_index(*tau, strength);
                let delamination = Some(FailureMode::Delamination);
                if self.judged.is_none_or(|p| index > p.value) {
                    self.judged = Some(at(index, delamination));
                }
                if self.first_failure.is_none()
                    && field.fails(index)
                    && first_here.is_none_or(|p| index > p.value)
                {
                    first_here = Some(at(index, delamination));
                }
            }
        }
        if self.first_failure.is_none() {
            self.first_failure = first_here;
        }
    }

    /// Whether the run yields or fails anywhere on the grid.
    pub fn fails(&self) -> bool {
        self.first_failure.is_some()
    }

    /// Whether the state `w_m` may raise the largest judged value (and so also fail where
    /// none is known: a failure is at least the threshold, and a largest value at or above it
    /// has failed): false when its bound Σ |W_k|·M_k ([`StressField::mode_bounds`]), with a
    /// margin of 1e-9 above rounding, is below the largest so far. Without bounds, true. The
    /// transverse shear's own largest is not kept by a state skipped this way.
    pub fn may_rise(&self, field: &StressField, w_m: &[f64]) -> bool {
        match (field.mode_bounds(), self.judged) {
            (Some(bounds), Some(largest)) => {
                let bound: f64 = w_m.iter().zip(bounds).map(|(w, m)| w.abs() * m).sum();
                bound * (1.0 + 1e-9) >= largest.value || bound.is_nan()
            }
            _ => true,
        }
    }
}

#[cfg(test)]
mod tests;
