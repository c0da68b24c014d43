//! The wet modes of the plate with the exact added-mass matrix: the generalized symmetric
//! eigenproblem of the in-vacuo modal stiffness against the structural plus fluid mass,
//!
//! ```text
//! K q = ω² (ms I + 𝓜) q,     K = diag(Kmn)  [N/m³],  𝓜 = exact areal modal added mass [kg/m²]
//! ```
//! solved as a standard symmetric problem through the Cholesky factor L Lᵀ = ms I + 𝓜:
//! (L⁻¹ K L⁻ᵀ) y = ω² y, q = L⁻ᵀ y. Each wet mode is named after the in-vacuo mode with the
//! largest share of its eigenvector, weighted by the diagonal of the total mass,
//! share_k = (ms + 𝓜_kk) q_k² / Σ_j (ms + 𝓜_jj) q_j². Degenerate in-vacuo pairs (the square
//! isotropic plate's (1,3) and (3,1)) mix in water into a symmetric and an antisymmetric
//! combination, each with a share near ½.

use crate::model::fluid::Fluid;
use crate::model::fluid::rayleigh::{ModalAddedMass, modal_added_mass};
use crate::model::plate::Plate;
use crate::model::plate::basis::Mode;
use nalgebra::{DMatrix, DVector};
use std::f64::consts::PI;

/// One wet mode of the coupled eigenproblem.
#[derive(Debug, Clone, PartialEq)]
pub struct WetMode {
    pub frequency_hz: f64,
    /// The in-vacuo mode with the largest share of the eigenvector.
    pub dominant: Mode,
    /// That share, in (0, 1].
    pub participation: f64,
    /// The eigenvector in the in-vacuo modal coordinates (unit total-mass norm).
    pub shape: DVector<f64>,
}

/// The coupled wet modes of the M × M odd modes of `plate`, sorted by frequency. `None` if the
/// mass matrix is not positive definite (it is, for any physical plate).
pub fn coupled_wet_modes(plate: &Plate, fluid: &Fluid, per_direction: u32) -> Option<Vec<WetMode>> {
    let modes = plate.modes(per_direction);
    wet_modes_with(plate, &modal_added_mass(fluid, &plate.basis(), &modes))
}

/// The coupled wet modes for an added-mass matrix already computed (its modes are the basis).
/// With rotatory inertia ([`Plate::rotary_inertia`]) the rotations of every mode join the
/// eigenproblem ([`wet_modes_with_rotary_inertia`]).
pub fn wet_modes_with(plate: &Plate, added: &ModalAddedMass) -> Option<Vec<WetMode>> {
    if plate.rotary_inertia {
        return wet_modes_with_rotary_inertia(plate, added);
    }
    let modes = &added.modes;
    let n = modes.len();
    let ms = plate.areal_mass_kg_per_m2();
    let mass = DMatrix::identity(n, n) * ms + &added.areal_kg_per_m2;
    let l = mass.clone().cholesky()?.l();
    let l_inv = l.clone().try_inverse()?;
    let k = DMatrix::from_diagonal(&DVector::from_iterator(
        n,
        modes.iter().map(|&m| plate.modal_stiffness_n_per_m3(m)),
    ));
    let c = &l_inv * k * l_inv.transpose();
    // Symmetrize against rounding before the symmetric solver.
    let c = (&c + c.transpose()) * 0.5;
    let eig = c.symmetric_eigen();
    let mut out: Vec<WetMode> = (0..n)
        .map(|j| {
            let y = eig.eigenvectors.column(j).into_owned();
            let q = l_inv.transpose() * y;
            let weights: Vec<f64> = (0..n).map(|k| mass[(k, k)] * q[k] * q[k]).collect();
            let total: f64 = weights.iter().sum();
            let (best, share) = weights
                .iter()
                .enumerate()
                .fold((0, 0.0), |a, (k, w)| if *w > a.1 { (k, *w) } else { a });
            WetMode {
                frequency_hz: eig.eigenvalues[j].max(0.0).sqrt() / (2.0 * PI),
                dominant: modes[best],
                participation: share / total,
                shape: q,
            }
        })
        .collect();
    out.sort_by(|a, b| a.frequency_hz.total_cmp(&b.frequency_hz));
    Some(out)
}

/// The wet modes with rotatory inertia: the degrees of freedom are (W_k, Ψx,k, Ψy,k) of every
/// mode, the stiffness is each mode's 3 × 3 Navier matrix (Appendix A before condensation), and
/// the mass is ms I + 𝓜 on the W block and I2 = ρh³/12 on the rotations:
///
/// ```text
/// K x = ω² M x,   K = blockdiag(K_k),   M_WW = ms I + 𝓜,   M_ΨΨ = I2 I
/// ```
/// The roots whose kinetic energy is mostly in W are returned, at most n (the flexural family;
/// the thickness-shear roots carry theirs in the rotations), each named after the in-vacuo mode
/// with the largest share of its W-weighted kinetic energy; `shape` holds the W coordinates.
pub fn wet_modes_with_rotary_inertia(
    plate: &Plate,
    added: &ModalAddedMass,
) -> Option<Vec<WetMode>> {
    let modes = &added.modes;
    let n = modes.len();
    let ms = plate.areal_mass_kg_per_m2();
    let i2 = plate.rotary_inertia_kg();
    // DOF order: W_1..W_n, Ψx_1..Ψx_n, Ψy_1..Ψy_n.
    let mut mass = DMatrix::zeros(3 * n, 3 * n);
    let mut k = DMatrix::zeros(3 * n, 3 * n);
    for (a, &mode) in modes.iter().enumerate() {
        for b in 0..n {
            mass[(a, b)] = added.areal_kg_per_m2[(a, b)];
        }
        mass[(a, a)] += ms;
        mass[(n + a, n + a)] = i2;
        mass[(2 * n + a, 2 * n + a)] = i2;
        let kk = plate.navier_matrix(mode);
        for r in 0..3 {
            for c in 0..3 {
                k[(r * n + a, c * n + a)] = kk[r][c];
            }
        }
    }
    let l = mass.clone().cholesky()?.l();
    let l_inv = l.try_inverse()?;
    let c = &l_inv * k * l_inv.transpose();
    let c = (&c + c.transpose()) * 0.5;
    let eig = c.symmetric_eigen();
    let mut out: Vec<WetMode> =
        (0..3 * n)
            .filter_map(|j| {
                let y = eig.eigenvectors.column(j).into_owned();
                let x = l_inv.transpose() * y;
                let weights: Vec<f64> = (0..n).map(|a| mass[(a, a)] * x[a] * x[a]).collect();
                let total: f64 = (0..3 * n).map(|a| mass[(a, a)] * x[a] * x[a]).sum();
                // The flexural family: most of the kinetic energy in W (a thickness-shear root
                // has it in the rotations, and with many modes may lie below the highest
                // flexural roots).
                if weights.iter().sum::<f64>() <= 0.5 * total {
                    return None;
                }
                let (best, share) = weights.iter().enumerate().fold((0, 0.0), |acc, (a, w)| {
                    if *w > acc.1 { (a, *w) } else { acc }
                });
                Some(WetMode {
                    frequency_hz: eig.eigenvalues[j].max(0.0).sqrt() / (2.0 * PI),
                    dominant: modes[best],
                    participation: share / total,
                    shape: x.rows(0, n).into_owned(),
                })
            })
            .collect();
    out.sort_by(|a, b| a.frequency_hz.total_cmp(&b.frequency_hz));
    out.truncate(n);
    Some(out)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::fluid::added_mass::AddedMassModel;

    #[test]
    fn one_mode_wet_frequency_equals_the_uncoupled_one() {
        let plate = crate::model::fixtures::steel_plate(0.1, 0.1);
        let wet = coupled_wet_modes(&plate, &Fluid::SEA_WATER, 1).unwrap();
        let uncoupled = plate.frequency_in_water_hz(
            &Fluid::SEA_WATER,
            Mode { m: 1, n: 1 },
            AddedMassModel::Rayleigh,
        );
        crate::assert_rel!(wet[0].frequency_hz, uncoupled, 1e-6);
        crate::assert_abs!(wet[0].participation, 1.0, 1e-12);
    }

    #[test]
    fn the_degenerate_pair_of_a_square_plate_mixes_in_water() {
        let plate = crate::model::fixtures::steel_plate(0.1, 0.1);
        let wet = coupled_wet_modes(&plate, &Fluid::SEA_WATER, 2).unwrap();
        // The (1,3)/(3,1) pair: two wet modes dominated by one of them, each near half.
        let pair: Vec<&WetMode> = wet
            .iter()
            .filter(|w| matches!((w.dominant.m, w.dominant.n), (1, 3) | (3, 1)))
            .collect();
        assert_eq!(pair.len(), 2, "{wet:?}");
        for w in pair {
            assert!((0.4..0.6).contains(&w.participation), "{w:?}");
        }
    }

    /// With rotatory inertia and a diagonal added mass, each wet mode is the per-mode lowest
    /// root of the 3 × 3 Navier problem with the mass ms + 𝓜_kk (`Plate::flexural_omega_sq`);
    /// with the full matrix, every wet frequency lies below the one without rotatory inertia.
    #[test]
    fn rotary_inertia_in_the_coupled_eigenproblem() {
        let paper = crate::paper::Paper::bundled().unwrap();
        let plate = paper.steel_plate(crate::paper::THICK_SIDE_M);
        let rotary = plate.clone().with_rotary_inertia(true);
        let fluid = Fluid::SEA_WATER;
        let modes = crate::model::plate::odd_modes(3);
        let full = modal_added_mass(&fluid, &plate.basis(), &modes);
        let mut diagonal = full.clone();
        for i in 0..modes.len() {
            for j in 0..modes.len() {
                if i != j {
                    diagonal.areal_kg_per_m2[(i, j)] = 0.0;
                }
            }
        }
        let wet = wet_modes_with(&rotary, &diagonal).unwrap();
        let ms = plate.areal_mass_kg_per_m2();
        let mut expected: Vec<f64> = modes
            .iter()
            .enumerate()
            .map(|(k, &m)| {
                rotary
                    .flexural_omega_sq(m, ms + diagonal.diagonal(k))
                    .sqrt()
                    / (2.0 * PI)
            })
            .collect();
        expected.sort_by(f64::total_cmp);
        for (w, e) in wet.iter().zip(&expected) {
            crate::assert_rel!(w.frequency_hz, *e, 1e-9);
        }
        let with = wet_modes_with(&rotary, &full).unwrap();
        let without = wet_modes_with(&plate, &full).unwrap();
        assert_eq!(with.len(), without.len());
        for (a, b) in with.iter().zip(&without) {
            assert!(
                a.frequency_hz < b.frequency_hz,
                "{} vs {}",
                a.frequency_hz,
                b.frequency_hz
            );
            assert!(a.frequency_hz > 0.9 * b.frequency_hz);
        }
    }
}
