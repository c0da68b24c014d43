//! In-plane ply stresses at a point from the modal deflections (Fig. 11), FSDT with the rotations
//! condensed as in Eq. (A1) (no in-plane displacement: symmetric laminate, |u|, |v| ≪ |w|):
//!
//! ```text
//! ψx = Σ Ψx cos(αx) sin(βy),  ψy = Σ Ψy sin(αx) cos(βy),  (Ψx, Ψy) = R_mn · W_mn
//! εx = z ∂ψx/∂x,  εy = z ∂ψy/∂y,  γxy = z (∂ψx/∂y + ∂ψy/∂x)
//! σ = Q̄(θ) ε  →  σ11, σ22 in the ply axes
//! ```
//! Every stress is linear in the W_mn, so it is returned as one weight per mode, which
//! [`crate::simulate::simulate`] accepts as an extra probe.

pub mod failure;
pub mod field;

use crate::model::plate::Plate;

/// The in-plane stresses at one point per unit modal amplitude \[Pa/m\], one weight per mode of
/// `plate.modes(per_direction)`, in the plate axes: σ(x, y, z) = Σ_mn weight_mn · W_mn.
#[derive(Debug, Clone, PartialEq)]
pub struct StressWeights {
    pub sigma_x: Vec<f64>,
    pub sigma_y: Vec<f64>,
    pub tau_xy: Vec<f64>,
}

/// The plate-axes stress weights at (x, y, z): σ = Q̄(θ) ε of the ply that holds z, the strains
/// of the condensed rotations (module doc). `None` if z lies outside the plate.
pub fn stress_weights(
    plate: &Plate,
    per_direction: u32,
    x_m: f64,
    y_m: f64,
    z_m: f64,
) -> Option<StressWeights> {
    let ply = ply_at(plate, z_m)?;
    Some(stress_weights_in_ply(
        plate,
        per_direction,
        x_m,
        y_m,
        z_m,
        ply,
    ))
}

/// [`stress_weights`] with the stiffness of ply `ply` (0-based from z = −h/2), so that each face
/// of a ply, interfaces included, is read with its own ply.
pub fn stress_weights_in_ply(
    plate: &Plate,
    per_direction: u32,
    x_m: f64,
    y_m: f64,
    z_m: f64,
    ply: usize,
) -> StressWeights {
    let theta = plate.laminate.angles_deg[ply].to_radians();
    let q = plate.laminate.lamina.rotated_reduced_stiffness(theta);
    let section = plate.section();
    let basis = plate.basis();
    let mut w = StressWeights {
        sigma_x: Vec::new(),
        sigma_y: Vec::new(),
        tau_xy: Vec::new(),
    };
    for mode in plate.modes(per_direction) {
        let rotations = plate.rotations_per_deflection(&section, mode);
        let curvature = basis.curvatures_at(mode, rotations, x_m, y_m);
        let strain = curvature.map(|kappa| z_m * kappa);
        let sigma = |i: usize| (0..3).map(|j| q[i][j] * strain[j]).sum::<f64>();
        w.sigma_x.push(sigma(0));
        w.sigma_y.push(sigma(1));
        w.tau_xy.push(sigma(2));
    }
    w
}

/// The weights of [`stress_weights_in_ply`] turned into the ply's axes: (σ1, σ2, τ12) per W,
/// σ1 along the fibres at `angles_deg[ply]` from x.
pub fn ply_axes_weights(plate: &Plate, weights: &StressWeights, ply: usize) -> PlyStressWeights {
    let theta = plate.laminate.angles_deg[ply].to_radians();
    let (s, c) = theta.sin_cos();
    let n = weights.sigma_x.len();
    let (mut w1, mut w2, mut w12) = (
        Vec::with_capacity(n),
        Vec::with_capacity(n),
        Vec::with_capacity(n),
    );
    for i in 0..n {
        let (sx, sy, txy) = (weights.sigma_x[i], weights.sigma_y[i], weights.tau_xy[i]);
        w1.push(c * c * sx + s * s * sy + 2.0 * c * s * txy);
        w2.push(s * s * sx + c * c * sy - 2.0 * c * s * txy);
        w12.push(-c * s * sx + c * s * sy + (c * c - s * s) * txy);
    }
    PlyStressWeights {
        sigma_1: w1,
        sigma_2: w2,
        tau_12: w12,
    }
}

/// The membrane's share of the plane stresses in ply `ply` in large deflection: the mid-plane
/// strain ε⁰ = A⁻¹·N (von Kármán, [`crate::model::membrane`]) carried uniformly through the
/// thickness, σ = Q̄_ply·A⁻¹·N. The matrix maps (Nx, Ny, Nxy) \[N/m\] to (σx, σy, τxy) \[Pa\],
/// or with `ply_axes` to (σ1, σ2, τ12) in the ply's axes. For an isotropic plate it is I/h.
pub fn membrane_stress_per_force(
    plate: &Plate,
    compliance: &crate::model::membrane::MembraneCompliance,
    ply: usize,
    ply_axes: bool,
) -> [[f64; 3]; 3] {
    let theta = plate.laminate.angles_deg[ply].to_radians();
    let q = plate.laminate.lamina.rotated_reduced_stiffness(theta);
    let c = compliance;
    let a = [
        [c.a11_m_per_n, c.a12_m_per_n, 0.0],
        [c.a12_m_per_n, c.a22_m_per_n, 0.0],
        [0.0, 0.0, c.a66_m_per_n],
    ];
    let qa: [[f64; 3]; 3] =
        std::array::from_fn(|i| std::array::from_fn(|j| (0..3).map(|k| q[i][k] * a[k][j]).sum()));
    if !ply_axes {
        return qa;
    }
    let (s, c) = theta.sin_cos();
    let t = [
        [c * c, s * s, 2.0 * c * s],
        [s * s, c * c, -2.0 * c * s],
        [-c * s, c * s, c * c - s * s],
    ];
    std::array::from_fn(|i| std::array::from_fn(|j| (0..3).map(|k| t[i][k] * qa[k][j]).sum()))
}

/// The stresses of one ply in its own axes per unit modal amplitude \[Pa/m\], one weight per
/// mode: σ1 along the fibres, σ2 across them, τ12.
#[derive(Debug, Clone, PartialEq)]
pub struct PlyStressWeights {
    pub sigma_1: Vec<f64>,
    pub sigma_2: Vec<f64>,
    pub tau_12: Vec<f64>,
}

/// The ply that holds height z (the lower one on an interface), if z lies in the plate.
fn ply_at(plate: &Plate, z_m: f64) -> Option<usize> {
    let z_if = plate.laminate.interfaces_m();
    (0..plate.laminate.angles_deg.len()).find(|&k| z_m >= z_if[k] && z_m <= z_if[k + 1])
}

/// Weights (σ11 per W, σ22 per W) \[Pa/m\] in the axes of the ply that holds z, one per mode of
/// `plate.modes(per_direction)`, at (x, y, z). `None` if z lies outside the plate.
pub fn ply_stress_weights(
    plate: &Plate,
    per_direction: u32,
    x_m: f64,
    y_m: f64,
    z_m: f64,
) -> Option<(Vec<f64>, Vec<f64>)> {
    let ply = ply_at(plate, z_m)?;
    let weights = stress_weights_in_ply(plate, per_direction, x_m, y_m, z_m, ply);
    let in_ply = ply_axes_weights(plate, &weights, ply);
    Some((in_ply.sigma_1, in_ply.sigma_2))
}

/// The von Mises equivalent of a plane stress state \[Pa\]:
/// √(σx² − σx σy + σy² + 3 τxy²).
pub fn von_mises_pa(sigma_x_pa: f64, sigma_y_pa: f64, tau_xy_pa: f64) -> f64 {
    (sigma_x_pa * sigma_x_pa - sigma_x_pa * sigma_y_pa
        + sigma_y_pa * sigma_y_pa
        + 3.0 * tau_xy_pa * tau_xy_pa)
        .sqrt()
}

/// The static modal amplitudes W_mn \[m\] of the plate in air under a uniform pressure q:
/// W_mn = c_mn q / K_mn (Eqs. (23)–(24) and (A1) with no inertia), one per mode of
/// `plate.modes(per_direction)`: the Navier solution.
pub fn static_uniform_pressure_amplitudes_m(
    plate: &Plate,
    per_direction: u32,
    pressure_pa: f64,
) -> Vec<f64> {
    let basis = plate.basis();
    plate
        .modes(per_direction)
        .into_iter()
        .map(|mode| {
            basis.uniform_load_coefficient(mode) * pressure_pa
                / plate.modal_stiffness_n_per_m3(mode)
        })
        .collect()
}

/// Σ weight_i · amplitude_i.
pub fn combine(weights: &[f64], amplitudes: &[f64]) -> f64 {
    weights.iter().zip(amplitudes).map(|(w, a)| w * a).sum()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// An isotropic plate's membrane stress is N/h; on a laminate the plies share N by their
    /// stiffness, Σ_k h_k·σ_k = N.
    #[test]
    fn membrane_stresses_are_n_over_h_and_sum_to_the_force() {
        let paper = crate::paper::Paper::bundled().unwrap();
        let steel = paper.steel_plate(0.4);
        let c =
            crate::model::membrane::MembraneCompliance::of(&steel.laminate.membrane_stiffness())
                .unwrap();
        let m = membrane_stress_per_force(&steel, &c, 0, false);
        let h = steel.thickness_m();
        for (i, row) in m.iter().enumerate() {
            for (j, v) in row.iter().enumerate() {
                let expected = if i == j { 1.0 / h } else { 0.0 };
                crate::assert_abs!(*v, expected, 1e-9 / h);
            }
        }
        let cfrp = paper.cfrp_plate(0.1, crate::model::readings::CfrpStacking::default());
        let c = crate::model::membrane::MembraneCompliance::of(&cfrp.laminate.membrane_stiffness())
            .unwrap();
        let n = [1.0e5, -2.0e4, 3.0e4];
        let mut total = [0.0; 3];
        for ply in 0..cfrp.laminate.angles_deg.len() {
            let m = membrane_stress_per_force(&cfrp, &c, ply, false);
            for i in 0..3 {
                total[i] +=
                    cfrp.laminate.ply_thickness_m * (0..3).map(|j| m[i][j] * n[j]).sum::<f64>();
            }
        }
        for i in 0..3 {
            crate::assert_abs!(total[i], n[i], 1e-9 * 1.0e5);
        }
    }

    #[test]
    fn thin_isotropic_plate_matches_classical_bending_stress() {
        // Classical plate, one mode: σx = −E z/(1−ν²)(w,xx + ν w,yy) = E z/(1−ν²)(α² + ν β²) W at the centre.
        // Table 1's steel, 0.1 mm thick, 1 m × 0.8 m.
        let h = 1e-4;
        let plate = Plate {
            laminate: crate::model::fixtures::steel_laminate(h),
            ..crate::model::fixtures::steel_plate(1.0, 0.8)
        };
        let steel = &crate::model::fixtures::paper().steel;
        let (e, nu) = (steel.youngs_modulus_pa, steel.poisson_ratio);
        let z = h / 2.0;
        let (s11, s22) = ply_stress_weights(&plate, 1, 0.5, 0.4, z).unwrap();
        let (a, b) = (std::f64::consts::PI / 1.0, std::f64::consts::PI / 0.8);
        let sx = e * z / (1.0 - nu * nu) * (a * a + nu * b * b);
        let sy = e * z / (1.0 - nu * nu) * (b * b + nu * a * a);
        assert!((s11[0] / sx - 1.0).abs() < 1e-5, "{} vs {sx}", s11[0]);
        crate::assert_rel!(s22[0], sy, 1e-5);
        assert!(
            ply_stress_weights(&plate, 1, 0.5, 0.4, h).is_none(),
            "a probe height outside the plate has no ply"
        );
    }

    #[test]
    fn von_mises_by_hand() {
        // Uniaxial: σ; equi-biaxial: σ; pure shear τ: √3 τ.
        crate::assert_rel!(von_mises_pa(100.0, 0.0, 0.0), 100.0, 1e-15);
        crate::assert_rel!(von_mises_pa(100.0, 100.0, 0.0), 100.0, 1e-15);
        crate::assert_rel!(von_mises_pa(0.0, 0.0, 10.0), 10.0 * 3f64.sqrt(), 1e-15);
        crate::assert_rel!(von_mises_pa(3.0, -4.0, 0.0), 37f64.sqrt(), 1e-15);
    }

    /// The Navier solution of a square plate under uniform pressure: σx = σy at the centre
    /// (symmetry), τxy = 0 there (cos·cos vanishes at a/2), and the static amplitudes are
    /// c q / K mode by mode (one mode by hand).
    #[test]
    fn square_plate_under_uniform_pressure_has_equal_centre_stresses() {
        let h = 5e-3;
        let plate = Plate {
            laminate: crate::model::fixtures::steel_laminate(h),
            ..crate::model::fixtures::steel_plate(1.0, 1.0)
        };
        let m = 10;
        let w = static_uniform_pressure_amplitudes_m(&plate, m, 1e4);
        let k11 = plate.modal_stiffness_n_per_m3(crate::model::plate::Mode { m: 1, n: 1 });
        crate::assert_rel!(
            w[0],
            16.0 / (std::f64::consts::PI.powi(2)) * 1e4 / k11,
            1e-14
        );
        let s = stress_weights(&plate, m, 0.5, 0.5, h / 2.0).unwrap();
        let (sx, sy, txy) = (
            combine(&s.sigma_x, &w),
            combine(&s.sigma_y, &w),
            combine(&s.tau_xy, &w),
        );
        assert!(
            sx > 0.0,
            "tension on the face z = +h/2 under a positive pressure: {sx}"
        );
        crate::assert_rel!(sx, sy, 1e-12);
        assert!(txy.abs() < 1e-9 * sx, "{txy}");
    }
}
