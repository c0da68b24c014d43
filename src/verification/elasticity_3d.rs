//! Exact 3-D elasticity of a simply-supported cross-ply plate, the reference the FSDT plate of
//! the paper (Sec. 2.2, Appendix A) is measured against for its static deflection and
//! stresses, as [`crate::model::fluid::retarded`] measures DAA1. It is Pagano's solution (N. J. Pagano,
//! "Exact solutions for rectangular bidirectional composites and sandwich plates", J. Compos.
//! Mater. 4 (1970) 20–34), written in the state-space form of Zenkour (2007) and solved by a
//! stable impedance (Riccati) sweep instead of one transfer matrix.
//!
//! Each ply is orthotropic with its axes at 0° or 90° to x (nine constants in the ply axes).
//! On the simply-supported edges (σx = v = w = 0 at x = 0, a; σy = u = w = 0 at y = 0, b) the
//! load q_mn sin αx sin βy (α = mπ/a, β = nπ/b) on the face z = +h/2 is carried exactly by
//! ```text
//! u = U(z) cos αx sin βy,  v = V(z) sin αx cos βy,  w = W(z) sin αx sin βy,
//! σx, σy, σz ∝ sin sin,  τxy ∝ cos cos,  τxz = Txz(z) cos sin,  τyz = Tyz(z) sin cos,
//! ```
//! and in each ply the six amplitudes y = (U, V, W, Txz, Tyz, Sz) obey y' = A y:
//! ```text
//! U' = Txz/C55 − αW,   V' = Tyz/C44 − βW,   W' = (Sz + C13 αU + C23 βV)/C33,
//! Txz' = −α Sx + β Txy,   Tyz' = α Txy − β Sy,   Sz' = α Txz + β Tyz,
//! Sx = −C11 αU − C12 βV + C13 W',  Sy = −C12 αU − C22 βV + C23 W',  Txy = C66 (βU + αV)
//! ```
//! (equilibrium without body forces, and Hooke's law in the plate axes). The displacements and
//! the tractions (Txz, Tyz, Sz) are continuous across the interfaces; the faces are free except
//! for Sz = q_mn on the top one. A single transfer matrix over a thick stack at a high mode
//! carries e^{±αh·√(C11/C55)} and loses every digit, so the sweep carries instead the impedance
//! Z (tractions = Z · displacements), from Z = 0 at the free bottom face, through sub-layers
//! short enough that each step's growth stays below e²: Z ← (P21 + P22 Z)(P11 + P12 Z)⁻¹ for the
//! step's transfer matrix P = e^{A dz}. The top face gives the displacements, and the steps
//! back down give them at every sub-layer boundary.
//!
//! A uniform pressure is the double sine series q = Σ 16q/(π² m n) sin αx sin βy over odd m, n
//! (the Navier load of the paper's Eqs. (23)–(24)).

use crate::model::plate::laminate::Lamina;
use nalgebra::{Matrix3, Matrix6, Vector3};
use std::f64::consts::PI;

/// The nine elastic constants of an orthotropic ply in its own axes (1 along the fibre, 3
/// through the thickness).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct OrthotropicSolid {
    pub e1_pa: f64,
    pub e2_pa: f64,
    pub e3_pa: f64,
    pub nu12: f64,
    pub nu13: f64,
    pub nu23: f64,
    pub g12_pa: f64,
    pub g13_pa: f64,
    pub g23_pa: f64,
}

impl OrthotropicSolid {
    /// The plate's lamina completed by the three constants plane stress does not need: the
    /// through-thickness modulus E3 and Poisson ratios ν13, ν23.
    pub fn from_lamina(lamina: &Lamina, e3_pa: f64, nu13: f64, nu23: f64) -> OrthotropicSolid {
        OrthotropicSolid {
            e1_pa: lamina.e1_pa,
            e2_pa: lamina.e2_pa,
            e3_pa,
            nu12: lamina.nu12,
            nu13,
            nu23,
            g12_pa: lamina.g12_pa,
            g13_pa: lamina.g13_pa,
            g23_pa: lamina.g23_pa,
        }
    }

    /// An isotropic solid.
    pub fn isotropic(youngs_modulus_pa: f64, poisson_ratio: f64) -> OrthotropicSolid {
        let g = youngs_modulus_pa / (2.0 * (1.0 + poisson_ratio));
        OrthotropicSolid {
            e1_pa: youngs_modulus_pa,
            e2_pa: youngs_modulus_pa,
            e3_pa: youngs_modulus_pa,
            nu12: poisson_ratio,
            nu13: poisson_ratio,
            nu23: poisson_ratio,
            g12_pa: g,
            g13_pa: g,
            g23_pa: g,
        }
    }

    /// The stiffness in the plate axes of a ply at 0° or 90°, scaled by `modulus_scale_pa`;
    /// `None` when the compliance is not positive definite.
    fn stiffness(&self, fibre_along_x: bool, modulus_scale_pa: f64) -> Option<Stiffness> {
        let s = self;
        let compliance = Matrix3::new(
            1.0 / s.e1_pa,
            -s.nu12 / s.e1_pa,
            -s.nu13 / s.e1_pa,
            -s.nu12 / s.e1_pa,
            1.0 / s.e2_pa,
            -s.nu23 / s.e2_pa,
            -s.nu13 / s.e1_pa,
            -s.nu23 / s.e2_pa,
            1.0 / s.e3_pa,
        ) * modulus_scale_pa;
        let positive = [s.g12_pa, s.g13_pa, s.g23_pa, s.e1_pa, s.e2_pa, s.e3_pa]
            .iter()
            .all(|g| *g > 0.0 && g.is_finite());
        if !positive || compliance.determinant() <= 0.0 {
            return None;
        }
        let c = compliance.try_inverse()?;
        let (g12, g13, g23) = (
            s.g12_pa / modulus_scale_pa,
            s.g13_pa / modulus_scale_pa,
            s.g23_pa / modulus_scale_pa,
        );
        Some(if fibre_along_x {
            Stiffness {
                c11: c[(0, 0)],
                c12: c[(0, 1)],
                c13: c[(0, 2)],
                c22: c[(1, 1)],
                c23: c[(1, 2)],
                c33: c[(2, 2)],
                c44: g23,
                c55: g13,
                c66: g12,
            }
        } else {
            Stiffness {
                c11: c[(1, 1)],
                c12: c[(0, 1)],
                c13: c[(1, 2)],
                c22: c[(0, 0)],
                c23: c[(0, 2)],
                c33: c[(2, 2)],
                c44: g13,
                c55: g23,
                c66: g12,
            }
        })
    }
}

/// The stiffness of a ply in the plate axes (x, y, z; Voigt 4 = yz, 5 = xz, 6 = xy), scaled.
#[derive(Debug, Clone, Copy)]
struct Stiffness {
    c11: f64,
    c12: f64,
    c13: f64,
    c22: f64,
    c23: f64,
    c33: f64,
    c44: f64,
    c55: f64,
    c66: f64,
}

/// A simply-supported rectangular cross-ply plate: the plies from z = −h/2 up.
#[derive(Debug, Clone, PartialEq)]
pub struct CrossPlyPlate {
    pub length_x_m: f64,
    pub length_y_m: f64,
    pub solid: OrthotropicSolid,
    /// (thickness \[m\], fibre angle \[°\], 0 or 90), bottom ply first.
    pub plies: Vec<(f64, f64)>,
}

/// Why a plate has no solution here.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum Elasticity3dError {
    #[error("ply {ply}: fibre angle {angle_deg}° (the exact solution takes 0° or 90° plies only)")]
    NotCrossPly { ply: usize, angle_deg: f64 },
    #[error("the plate's sides and ply thicknesses must be finite and > 0")]
    Geometry,
    #[error("the elastic constants do not make a positive-definite stiffness")]
    Stiffness,
}

/// The amplitudes of one sine load's field at a height: multiply by the shape functions of the
/// module doc (displacements \[m\], stresses \[Pa\]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Amplitudes {
    pub u_m: f64,
    pub v_m: f64,
    pub w_m: f64,
    pub sigma_x_pa: f64,
    pub sigma_y_pa: f64,
    pub sigma_z_pa: f64,
    pub tau_xy_pa: f64,
    pub tau_xz_pa: f64,
    pub tau_yz_pa: f64,
}

/// One ply of the sweep: its stiffness, state matrix and span (scaled units).
#[derive(Debug, Clone)]
struct PlyState {
    stiffness: Stiffness,
    a: Matrix6<f64>,
    z_bottom: f64,
    z_top: f64,
    /// The states at the ply's sub-layer boundaries, bottom first (both ends included).
    boundaries: Vec<(f64, [f64; 6])>,
}

/// The exact field of the plate under q sin αx sin βy on its top face.
#[derive(Debug, Clone)]
pub struct SineLoadResponse {
    alpha: f64,
    beta: f64,
    plies: Vec<PlyState>,
    length_scale_m: f64,
    modulus_scale_pa: f64,
}

/// Largest growth e^{|λ| dz} allowed per sub-layer step.
const STEP_EXPONENT: f64 = 2.0;

impl CrossPlyPlate {
    /// The thickness h \[m\].
    pub fn thickness_m(&self) -> f64 {
        self.plies.iter().map(|(t, _)| t).sum()
    }

    /// The exact field under the pressure `pressure_pa` · sin(mπx/a) sin(nπy/b) on the top face
    /// (a traction +z: the plate deflects towards +z).
    pub fn sine_load(
        &self,
        m: u32,
        n: u32,
        pressure_pa: f64,
    ) -> Result<SineLoadResponse, Elasticity3dError> {
        let h = self.thickness_m();
        let geometry_ok = [self.length_x_m, self.length_y_m, h]
            .iter()
            .chain(self.plies.iter().map(|(t, _)| t))
            .all(|x| x.is_finite() && *x > 0.0);
        if !geometry_ok || m == 0 || n == 0 {
            return Err(Elasticity3dError::Geometry);
        }
        // Scaled units: lengths by h, moduli by E2.
        let modulus_scale_pa = self.solid.e2_pa;
        let alpha = m as f64 * PI * h / self.length_x_m;
        let beta = n as f64 * PI * h / self.length_y_m;
        let q = pressure_pa / modulus_scale_pa;
        let mut plies = Vec::with_capacity(self.plies.len());
        let mut z = -0.5;
        for (ply, &(thickness_m, angle_deg)) in self.plies.iter().enumerate() {
            let fibre_along_x = if angle_deg == 0.0 {
                true
            } else if angle_deg == 90.0 {
                false
            } else {
                return Err(Elasticity3dError::NotCrossPly { ply, angle_deg });
            };
            let stiffness = self
                .solid
                .stiffness(fibre_along_x, modulus_scale_pa)
                .ok_or(Elasticity3dError::Stiffness)?;
            let t = thickness_m / h;
            plies.push(PlyState {
                stiffness,
                a: state_matrix(&stiffness, alpha, beta),
                z_bottom: z,
                z_top: z + t,
                boundaries: Vec::new(),
            });
            z += t;
        }
        // The sweep up: impedance Z and the step maps G = P11 + P12 Z, per sub-layer.
        let mut z_imp = Matrix3::<f64>::zeros();
        let mut steps: Vec<(usize, f64, Matrix3<f64>, Matrix3<f64>)> = Vec::new();
        for (k, ply) in plies.iter().enumerate() {
            let s = &ply.stiffness;
            // The growth rates of y' = A y: about k·√(C11/C55) along x and k·√(C22/C44) along y.
            let rate = (alpha * alpha + beta * beta).sqrt()
                * (s.c11 / s.c55)
                    .max(s.c22 / s.c44)
                    .max(s.c33 / s.c55.min(s.c44))
                    .sqrt();
            let t = ply.z_top - ply.z_bottom;
            let count = ((rate * t / STEP_EXPONENT).ceil() as usize).max(1);
            let dz = t / count as f64;
            let p = (ply.a * dz).exp();
            let (p11, p12, p21, p22) = blocks(&p);
            for i in 0..count {
                let g = p11 + p12 * z_imp;
                let g_inv = g.try_inverse().ok_or(Elasticity3dError::Stiffness)?;
                z_imp = (p21 + p22 * z_imp) * g_inv;
                steps.push((k, ply.z_bottom + dz * (i + 1) as f64, g, z_imp));
            }
        }
        // The top face: Z·D = (0, 0, q).
        let mut d =
            z_imp.try_inverse().ok_or(Elasticity3dError::Stiffness)? * Vector3::new(0.0, 0.0, q);
        // Back down: D below a step = G⁻¹ D above; T = Z D at each boundary.
        let mut states: Vec<(usize, f64, [f64; 6])> = Vec::with_capacity(steps.len() + 1);
        for (index, (k, z_top, g, z_at)) in steps.iter().enumerate().rev() {
            let t = z_at * d;
            states.push((*k, *z_top, [d[0], d[1], d[2], t[0], t[1], t[2]]));
            d = g.try_inverse().ok_or(Elasticity3dError::Stiffness)? * d;
            if index == 0 {
                states.push((0, -0.5, [d[0], d[1], d[2], 0.0, 0.0, 0.0]));
            }
        }
        states.reverse();
        // Each ply's boundaries: the state at its bottom (the previous ply's top) and its own.
        for (i, (k, z, y)) in states.iter().enumerate() {
            plies[*k].boundaries.push((*z, *y));
            if i > 0 && states[i - 1].0 != *k {
                let (_, z_below, y_below) = states[i - 1];
                plies[*k].boundaries.insert(0, (z_below, y_below));
            }
        }
        Ok(SineLoadResponse {
            alpha,
            beta,
            plies,
            length_scale_m: h,
            modulus_scale_pa,
        })
    }

    /// The exact field at (x, y, z) under a uniform pressure `pressure_pa` on the top face, as
    /// the double sine series over odd m, n ≤ 2M − 1, for every M from 1 to `per_direction`
    /// (element M − 1: the partial sums measure the series' convergence at no extra cost); at
    /// an interface z, the in-plane stresses are those of ply `ply`. Each element holds
    /// (u, v, w, σx, σy, σz, τxy, τxz, τyz) in the plate axes \[m, Pa\].
    pub fn uniform_load_at(
        &self,
        pressure_pa: f64,
        per_direction: u32,
        point_m: (f64, f64, f64),
        ply: usize,
    ) -> Result<Vec<Amplitudes>, Elasticity3dError> {
        let (x, y, z) = point_m;
        // The modes with max(i, j) = k, summed per k; then the running sum over k.
        let mut shells = vec![[0.0; 9]; per_direction as usize];
        for i in 0..per_direction {
            for j in 0..per_direction {
                let (m, n) = (2 * i + 1, 2 * j + 1);
                let q_mn = 16.0 * pressure_pa / (PI * PI * m as f64 * n as f64);
                let f = self.sine_load(m, n, q_mn)?.at(z, ply);
                let (sx, cx) = (m as f64 * PI * x / self.length_x_m).sin_cos();
                let (sy, cy) = (n as f64 * PI * y / self.length_y_m).sin_cos();
                let shaped = [
                    f.u_m * cx * sy,
                    f.v_m * sx * cy,
                    f.w_m * sx * sy,
                    f.sigma_x_pa * sx * sy,
                    f.sigma_y_pa * sx * sy,
                    f.sigma_z_pa * sx * sy,
                    f.tau_xy_pa * cx * cy,
                    f.tau_xz_pa * cx * sy,
                    f.tau_yz_pa * sx * cy,
                ];
                for (s, v) in shells[i.max(j) as usize].iter_mut().zip(shaped) {
                    *s += v;
                }
            }
        }
        let mut sum = [0.0; 9];
        Ok(shells
            .into_iter()
            .map(|shell| {
                for (s, v) in sum.iter_mut().zip(shell) {
                    *s += v;
                }
                Amplitudes {
                    u_m: sum[0],
                    v_m: sum[1],
                    w_m: sum[2],
                    sigma_x_pa: sum[3],
                    sigma_y_pa: sum[4],
                    sigma_z_pa: sum[5],
                    tau_xy_pa: sum[6],
                    tau_xz_pa: sum[7],
                    tau_yz_pa: sum[8],
                }
            })
            .collect())
    }
}

impl SineLoadResponse {
    /// The amplitudes at height `z_m` (−h/2 ≤ z ≤ h/2) in ply `ply` (0 = bottom; at an interface
    /// the in-plane stresses differ from ply to ply). `z_m` outside the ply is clamped to it.
    pub fn at(&self, z_m: f64, ply: usize) -> Amplitudes {
        let p = &self.plies[ply.min(self.plies.len() - 1)];
        let z = (z_m / self.length_scale_m).clamp(p.z_bottom, p.z_top);
        // The nearest boundary at or below z, stepped up by the rest (at most one sub-layer).
        let (z0, y0) = p
            .boundaries
            .iter()
            .rev()
            .find(|(zb, _)| *zb <= z)
            .copied()
            .unwrap_or(p.boundaries[0]);
        let y = if z > z0 {
            (p.a * (z - z0)).exp() * nalgebra::Vector6::from_row_slice(&y0)
        } else {
            nalgebra::Vector6::from_row_slice(&y0)
        };
        let s = &p.stiffness;
        let (alpha, beta) = (self.alpha, self.beta);
        let w_prime = (y[5] + s.c13 * alpha * y[0] + s.c23 * beta * y[1]) / s.c33;
        let sigma_x = -s.c11 * alpha * y[0] - s.c12 * beta * y[1] + s.c13 * w_prime;
        let sigma_y = -s.c12 * alpha * y[0] - s.c22 * beta * y[1] + s.c23 * w_prime;
        let tau_xy = s.c66 * (beta * y[0] + alpha * y[1]);
        let (l, e) = (self.length_scale_m, self.modulus_scale_pa);
        Amplitudes {
            u_m: y[0] * l,
            v_m: y[1] * l,
            w_m: y[2] * l,
            sigma_x_pa: sigma_x * e,
            sigma_y_pa: sigma_y * e,
            sigma_z_pa: y[5] * e,
            tau_xy_pa: tau_xy * e,
            tau_xz_pa: y[3] * e,
            tau_yz_pa: y[4] * e,
        }
    }
}

/// A of y' = A y for one ply (module doc), in scaled units.
fn state_matrix(s: &Stiffness, alpha: f64, beta: f64) -> Matrix6<f64> {
    // W' as a row on y = (U, V, W, Txz, Tyz, Sz).
    let w_prime = [
        s.c13 * alpha / s.c33,
        s.c23 * beta / s.c33,
        0.0,
        0.0,
        0.0,
        1.0 / s.c33,
    ];
    let combine = |base: [f64; 6], scale: f64| -> [f64; 6] {
        std::array::from_fn(|i| base[i] + scale * w_prime[i])
    };
    let sigma_x = combine([-s.c11 * alpha, -s.c12 * beta, 0.0, 0.0, 0.0, 0.0], s.c13);
    let sigma_y = combine([-s.c12 * alpha, -s.c22 * beta, 0.0, 0.0, 0.0, 0.0], s.c23);
    let tau_xy = [s.c66 * beta, s.c66 * alpha, 0.0, 0.0, 0.0, 0.0];
    let rows: [[f64; 6]; 6] = [
        [0.0, 0.0, -alpha, 1.0 / s.c55, 0.0, 0.0],
        [0.0, 0.0, -beta, 0.0, 1.0 / s.c44, 0.0],
        w_prime,
        std::array::from_fn(|i| -alpha * sigma_x[i] + beta * tau_xy[i]),
        std::array::from_fn(|i| alpha * tau_xy[i] - beta * sigma_y[i]),
        [0.0, 0.0, 0.0, alpha, beta, 0.0],
    ];
    Matrix6::from_fn(|i, j| rows[i][j])
}

/// The 3 × 3 blocks of a 6 × 6 matrix: (displacements, tractions) × (displacements, tractions).
fn blocks(p: &Matrix6<f64>) -> (Matrix3<f64>, Matrix3<f64>, Matrix3<f64>, Matrix3<f64>) {
    let block = |r: usize, c: usize| Matrix3::from_fn(|i, j| p[(r + i, c + j)]);
    (block(0, 0), block(0, 3), block(3, 0), block(3, 3))
}

#[cfg(test)]
mod tests;
