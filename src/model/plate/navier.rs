//! Navier modal stiffness of a simply-supported FSDT plate, Appendix A, Eqs. (A1)–(A7).
//!
//! ```text
//! Kmn = K11 + (2 K12 K23 K13 − K12² K33 − K13² K22) / (K22 K33 − K23²)      (A1)
//! K11 = A44 (nπ/b)² + A55 (mπ/a)²                                           (A2)
//! K12 = A55 (mπ/a)      K13 = A44 (nπ/b)                                    (A3), (A4)
//! K22 = D11 (mπ/a)² + D66 (nπ/b)² + A55                                     (A5)
//! K23 = (mnπ²/ab)(D11 + D66)   as printed; Reddy (2004): (D12 + D66)         (A6)
//! K33 = D22 (nπ/b)² + D66 (mπ/a)² + A44                                     (A7)
//! ```
//! (A1) is the static condensation of the rotations Ψx, Ψy out of the 3×3 FSDT system (no
//! rotatory inertia); Kmn is a stiffness per unit area \[N/m³\], so ωmn = √(Kmn/ms), Eq. (18).
//! The printed (A6) is evaluated as an interpretation; Table 3 supports the D12 reading.

use crate::model::plate::laminate::SectionStiffness;
use crate::model::readings::TwistCoupling;
use std::f64::consts::PI;

/// The wavenumbers (α, β) = (mπ/a, nπ/b) \[1/m\] of a sine mode (m, n) of an a × b plate, what
/// the Navier stiffness of Eqs. (A2)–(A7) depends on ([`crate::model::plate::basis::Basis`]
/// gives them for the plate's modes).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Wavenumbers {
    pub alpha_per_m: f64,
    pub beta_per_m: f64,
}

impl Wavenumbers {
    /// (mπ/a, nπ/b).
    pub fn of(length_x_m: f64, length_y_m: f64, m: u32, n: u32) -> Wavenumbers {
        Wavenumbers {
            alpha_per_m: m as f64 * PI / length_x_m,
            beta_per_m: n as f64 * PI / length_y_m,
        }
    }
}

/// The 3×3 FSDT Navier stiffness of mode (m, n), rows (W, Ψx, Ψy).
pub fn navier_matrix(
    s: &SectionStiffness,
    k: Wavenumbers,
    coupling: TwistCoupling,
) -> [[f64; 3]; 3] {
    let (alpha, beta) = (k.alpha_per_m, k.beta_per_m);
    let k11 = s.a44_n_per_m * beta * beta + s.a55_n_per_m * alpha * alpha;
    let k12 = s.a55_n_per_m * alpha;
    let k13 = s.a44_n_per_m * beta;
    let k22 = s.d11_n_m * alpha * alpha + s.d66_n_m * beta * beta + s.a55_n_per_m;
    let d_couple = match coupling {
        TwistCoupling::AsPrinted => s.d11_n_m,
        TwistCoupling::Reddy => s.d12_n_m,
    };
    let k23 = alpha * beta * (d_couple + s.d66_n_m);
    let k33 = s.d22_n_m * beta * beta + s.d66_n_m * alpha * alpha + s.a44_n_per_m;
    [[k11, k12, k13], [k12, k22, k23], [k13, k23, k33]]
}

/// Modal stiffness per unit area Kmn \[N/m³\], Eq. (A1), evaluated in a numerically stable but
/// algebraically identical form. With the bending block B = [\[K22 − A55, K23\], \[K23, K33 − A44\]],
/// the shear block G = diag(A55, A44) and d = (mπ/a, nπ/b), (A1) is the Schur complement
/// K11 − (Gd)ᵀ(B + G)⁻¹(Gd) = dᵀ(B⁻¹ + G⁻¹)⁻¹d (Woodbury identity). As printed, (A1) subtracts
/// two nearly equal terms of order A·(π/a)² for thin plates and loses about log10((a/h)²) digits;
/// the form used here does not (see the tests).
pub fn modal_stiffness_n_per_m3(
    s: &SectionStiffness,
    k: Wavenumbers,
    coupling: TwistCoupling,
) -> f64 {
    condensed_stiffness_n_per_m3(s, k, coupling, 0.0)
}

/// The rotations condensed out at a given rotatory inertia load: (A1) with the bending block B
/// shifted by −`rotary_shift_n_per_m` (= ω²·I2), so that `shift = 0` is Eq. (A1) itself.
fn condensed_stiffness_n_per_m3(
    s: &SectionStiffness,
    k: Wavenumbers,
    coupling: TwistCoupling,
    rotary_shift_n_per_m: f64,
) -> f64 {
    let d = [k.alpha_per_m, k.beta_per_m];
    let k = navier_matrix(s, k, coupling);
    let b = [
        [k[1][1] - s.a55_n_per_m - rotary_shift_n_per_m, k[1][2]],
        [k[1][2], k[2][2] - s.a44_n_per_m - rotary_shift_n_per_m],
    ];
    let det_b = b[0][0] * b[1][1] - b[0][1] * b[0][1];
    // C = B⁻¹ + G⁻¹, then Kmn = dᵀ C⁻¹ d.
    let c = [
        [b[1][1] / det_b + 1.0 / s.a55_n_per_m, -b[0][1] / det_b],
        [-b[0][1] / det_b, b[0][0] / det_b + 1.0 / s.a44_n_per_m],
    ];
    let det_c = c[0][0] * c[1][1] - c[0][1] * c[0][1];
    (d[0] * d[0] * c[1][1] - 2.0 * d[0] * d[1] * c[0][1] + d[1] * d[1] * c[0][0]) / det_c
}

/// The flexural ω² \[1/s²\] of mode (m, n) with rotatory inertia (Mindlin; Reddy 2004, Sec. 6.7:
/// the 3 × 3 Navier problem K x = ω² diag(m0, I2, I2) x, which Appendix A omits): the lowest
/// root, found as the fixed point λ = K(λ)/m0 of the rotations condensed out at the frequency
/// itself, K(λ) = (A1) with the bending block shifted by −λ·I2 (the same stable form as
/// [`modal_stiffness_n_per_m3`], so thin plates lose no digits). `translational_mass_kg_per_m2`
/// is m0 = ms (in air) or ms + Mf (in water, the added mass acting on w alone);
/// `rotary_inertia_kg` is I2 = ρh³/12 per unit area. The iteration starts from Eq. (A1)'s root
/// and contracts by about I2·k²/m0 ≈ (kh)²/12 per step.
pub fn flexural_omega_sq_with_rotary_inertia(
    s: &SectionStiffness,
    k: Wavenumbers,
    coupling: TwistCoupling,
    translational_mass_kg_per_m2: f64,
    rotary_inertia_kg: f64,
) -> f64 {
    let stiffness =
        |lambda: f64| condensed_stiffness_n_per_m3(s, k, coupling, lambda * rotary_inertia_kg);
    let mut lambda = stiffness(0.0) / translational_mass_kg_per_m2;
    for _ in 0..200 {
        let next = stiffness(lambda) / translational_mass_kg_per_m2;
        let done = (next - lambda).abs() <= 1e-15 * next.abs();
        lambda = next;
        if done {
            break;
        }
    }
    lambda
}

/// Eq. (A1) evaluated literally, kept to verify [`modal_stiffness_n_per_m3`].
pub fn modal_stiffness_a1_literal_n_per_m3(
    s: &SectionStiffness,
    k: Wavenumbers,
    coupling: TwistCoupling,
) -> f64 {
    let k = navier_matrix(s, k, coupling);
    let (k11, k12, k13, k22, k23, k33) = (k[0][0], k[0][1], k[0][2], k[1][1], k[1][2], k[2][2]);
    k11 + (2.0 * k12 * k23 * k13 - k12 * k12 * k33 - k13 * k13 * k22) / (k22 * k33 - k23 * k23)
}

/// Modal rotation amplitudes (Ψx, Ψy) per unit deflection amplitude Wmn, from the two rotation
/// rows of the Navier system (quasi-static rotations, no rotatory inertia, Sec. 2.2).
pub fn rotations_per_deflection(k: &[[f64; 3]; 3]) -> (f64, f64) {
    // [K22 K23; K23 K33] (Ψx, Ψy) = −(K12, K13) W
    let det = k[1][1] * k[2][2] - k[1][2] * k[1][2];
    let px = -(k[2][2] * k[0][1] - k[1][2] * k[0][2]) / det;
    let py = -(k[1][1] * k[0][2] - k[1][2] * k[0][1]) / det;
    (px, py)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::plate::laminate::Laminate;

    #[test]
    fn thin_isotropic_plate_tends_to_classical_frequency() {
        // Classical plate: ω = π²(m²/a² + n²/b²)·√(D/ms). FSDT tends to it as h/a → 0.
        // Table 1's steel, 0.1 mm thick.
        let steel = &crate::model::fixtures::paper().steel;
        let (e, nu, rho) = (
            steel.youngs_modulus_pa,
            steel.poisson_ratio,
            steel.density_kg_per_m3,
        );
        let (h, a, b) = (1e-4, 1.0, 0.7);
        let s = Laminate::isotropic(e, nu, h).section_stiffness(5.0 / 6.0);
        let ms = rho * h;
        let d = e * h.powi(3) / (12.0 * (1.0 - nu * nu));
        for (m, n) in [(1, 1), (1, 3), (3, 1), (3, 3)] {
            let k = modal_stiffness_n_per_m3(&s, Wavenumbers::of(a, b, m, n), TwistCoupling::Reddy);
            let omega = (k / ms).sqrt();
            let classical =
                PI * PI * ((m * m) as f64 / (a * a) + (n * n) as f64 / (b * b)) * (d / ms).sqrt();
            assert!((omega / classical - 1.0).abs() < 1e-6, "mode ({m},{n})");
        }
    }

    #[test]
    fn stable_form_equals_a1_as_printed() {
        use crate::model::readings::CfrpStacking;
        let cfrp = crate::paper::Paper::bundled()
            .unwrap()
            .cfrp_plate(0.1, CfrpStacking::default())
            .section();
        let steel = crate::model::fixtures::steel_section();
        for s in [cfrp, steel] {
            for (m, n) in [(1, 1), (1, 3), (3, 1), (3, 3), (7, 5)] {
                for coupling in [TwistCoupling::Reddy, TwistCoupling::AsPrinted] {
                    let a =
                        modal_stiffness_n_per_m3(&s, Wavenumbers::of(0.1, 0.13, m, n), coupling);
                    let b = modal_stiffness_a1_literal_n_per_m3(
                        &s,
                        Wavenumbers::of(0.1, 0.13, m, n),
                        coupling,
                    );
                    assert!(
                        (a / b - 1.0).abs() < 1e-10,
                        "({m},{n}) {coupling:?}: {a} vs {b}"
                    );
                }
            }
        }
    }

    #[test]
    fn stable_form_keeps_square_plate_symmetry_for_very_thin_plates() {
        // a/h = 763: the literal (A1) breaks this symmetry by 4e-12; the stable form by < 1e-13.
        let s = crate::model::fixtures::steel_laminate(0.0011995968713102757)
            .section_stiffness(5.0 / 6.0);
        let a = 0.9153989090257484;
        let k13 = modal_stiffness_n_per_m3(&s, Wavenumbers::of(a, a, 1, 3), TwistCoupling::Reddy);
        let k31 = modal_stiffness_n_per_m3(&s, Wavenumbers::of(a, a, 3, 1), TwistCoupling::Reddy);
        assert!((k13 / k31 - 1.0).abs() < 1e-13, "{}", k13 / k31 - 1.0);
    }

    #[test]
    fn static_condensation_equals_schur_complement_by_elimination() {
        let s = crate::model::fixtures::steel_section();
        let k = navier_matrix(&s, Wavenumbers::of(0.1, 0.13, 3, 1), TwistCoupling::Reddy);
        let (px, py) = rotations_per_deflection(&k);
        let by_elimination = k[0][0] + k[0][1] * px + k[0][2] * py;
        let kmn =
            modal_stiffness_n_per_m3(&s, Wavenumbers::of(0.1, 0.13, 3, 1), TwistCoupling::Reddy);
        crate::assert_rel!(by_elimination, kmn, 1e-12);
    }

    /// The condensed root equals the lowest eigenvalue of the full 3 × 3 problem, and lies below
    /// the root without rotatory inertia.
    #[test]
    fn rotary_inertia_root_is_the_lowest_eigenvalue_of_the_3x3_problem() {
        use nalgebra::{Matrix3, Vector3};
        for (h, m, n) in [(0.02, 1, 1), (0.02, 3, 5), (0.05, 1, 3), (0.002, 1, 1)] {
            let rho = crate::model::fixtures::paper().steel.density_kg_per_m3;
            let (a, b) = (0.1, 0.13);
            let s = crate::model::fixtures::steel_laminate(h).section_stiffness(5.0 / 6.0);
            let (m0, i2) = (rho * h, rho * h.powi(3) / 12.0);
            let k = navier_matrix(&s, Wavenumbers::of(a, b, m, n), TwistCoupling::Reddy);
            let root = flexural_omega_sq_with_rotary_inertia(
                &s,
                Wavenumbers::of(a, b, m, n),
                TwistCoupling::Reddy,
                m0,
                i2,
            );
            let scale = Vector3::new(m0, i2, i2).map(|x| 1.0 / x.sqrt());
            let kk = Matrix3::from_fn(|i, j| k[i][j] * scale[i] * scale[j]);
            let lowest = kk.symmetric_eigenvalues().min();
            crate::assert_rel!(root, lowest, 1e-9);
            let condensed =
                modal_stiffness_n_per_m3(&s, Wavenumbers::of(a, b, m, n), TwistCoupling::Reddy)
                    / m0;
            assert!(root < condensed, "h {h} ({m},{n}): {root} vs {condensed}");
        }
    }

    #[test]
    fn square_isotropic_plate_is_symmetric_in_mode_indices() {
        let s = crate::model::fixtures::steel_section();
        let k13 =
            modal_stiffness_n_per_m3(&s, Wavenumbers::of(0.1, 0.1, 1, 3), TwistCoupling::Reddy);
        let k31 =
            modal_stiffness_n_per_m3(&s, Wavenumbers::of(0.1, 0.1, 3, 1), TwistCoupling::Reddy);
        crate::assert_rel!(k13, k31, 1e-12);
    }
}
