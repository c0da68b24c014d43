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

use crate::model::navier::{navier_matrix, rotations_per_deflection};
use crate::model::plate::{Plate, odd_modes};

/// Weights (σ11 per W, σ22 per W) \[Pa/m\], one per mode of `odd_modes(per_direction)`, at (x, y, z).
/// `None` if z lies outside the plate.
pub fn ply_stress_weights(
    plate: &Plate,
    per_direction: u32,
    x_m: f64,
    y_m: f64,
    z_m: f64,
) -> Option<(Vec<f64>, Vec<f64>)> {
    let z_if = plate.laminate.interfaces_m();
    let ply =
        (0..plate.laminate.angles_deg.len()).find(|&k| z_m >= z_if[k] && z_m <= z_if[k + 1])?;
    let theta = plate.laminate.angles_deg[ply].to_radians();
    let q = plate.laminate.lamina.rotated_reduced_stiffness(theta);
    let (s, c) = theta.sin_cos();
    let section = plate.section();
    let (mut s11, mut s22) = (Vec::new(), Vec::new());
    let basis = plate.basis();
    for mode in odd_modes(per_direction) {
        let (alpha, beta) = basis.wavenumbers(mode);
        let k = navier_matrix(
            &section,
            plate.length_x_m,
            plate.length_y_m,
            mode.m,
            mode.n,
            plate.reading.twist_coupling,
        );
        let (rx, ry) = rotations_per_deflection(&k);
        let at = basis.shape_at(mode, x_m, y_m);
        let (ss, cc) = (at.sin_sin, at.cos_cos);
        let strain = [
            -z_m * alpha * rx * ss,
            -z_m * beta * ry * ss,
            z_m * (beta * rx + alpha * ry) * cc,
        ];
        let sg: Vec<f64> = (0..3)
            .map(|i| (0..3).map(|j| q[i][j] * strain[j]).sum())
            .collect();
        s11.push(c * c * sg[0] + s * s * sg[1] + 2.0 * c * s * sg[2]);
        s22.push(s * s * sg[0] + c * c * sg[1] - 2.0 * c * s * sg[2]);
    }
    Some((s11, s22))
}

#[cfg(test)]
mod tests {
    use super::*;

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
}
