//! Large deflection of the simply-supported plate in von Kármán's sense (moderate rotations):
//! what the paper names as the model's first extension (Secs. 5.1, 6 and 7: "the geometric
//! nonlinear effects caused by moderate or large rotation (von Karman's sense)"). The bending
//! part stays the present FSDT modal model (Sec. 2.2, Appendix A); the mid-plane stretches with
//! the von Kármán strains and the laminate's membrane stiffness A (symmetric stacks, B = 0; the
//! extension–shear couplings A16 = A26 = 0, as for every balanced stack).
//!
//! ```text
//! ε⁰ = (u,x + ½w,x²,  v,y + ½w,y²,  u,y + v,x + w,x w,y),   N = A ε⁰
//! Nx = F,yy,  Ny = F,xx,  Nxy = −F,xy                                  (Airy stress function)
//! a22 F,xxxx + (2a12 + a66) F,xxyy + a11 F,yyyy = w,xy² − w,xx w,yy    (compatibility, a = A⁻¹)
//! transverse equilibrium: the linear plate + q + Nx w,xx + 2Nxy w,xy + Ny w,yy
//! ```
//! With w = Σ W_k ψ_k (the sine modes of [`crate::model::plate::basis`]) the right-hand side of the
//! compatibility equation is a cosine series in (pπx/a, qπy/b), p, q even, and so is F:
//! ```text
//! F = Σ_(p,q)≠(0,0) F_pq cos(pπx/a) cos(qπy/b) + Nx0 y²/2 + Ny0 x²/2
//! F_pq = R_pq / (a22 (pπ/a)⁴ + (2a12 + a66)(pπ/a)²(qπ/b)² + a11 (qπ/b)⁴),   R = w,xy² − w,xx w,yy
//! ```
//! Every term keeps Nxy = 0 on the edges and the edges straight (u(a, y) − u(0, y) does not
//! depend on y: the x-integral of the compatibility equation is the y-derivative of ∫½w,x² dx).
//! The in-plane edge condition fixes the uniform part:
//! ```text
//! movable:    Nx0 = Ny0 = 0                                  (straight edges, zero mean edge force)
//! immovable:  a11 Nx0 + a12 Ny0 = ⟨½w,x²⟩,  a12 Nx0 + a22 Ny0 = ⟨½w,y²⟩  (u = 0 on x = 0, a;
//!             v = 0 on y = 0, b; the tangential displacement free, shear-free edges)
//! ```
//! (⟨·⟩ the mean over the plate). In the modal equations the membrane enters as a restoring
//! pressure on each mode,
//! ```text
//! ms Ẅ_k + K_k W_k + g_k(W) = c_k q + p_k,
//! g_k(W) = −(4/ab) ∫∫ (Nx w,xx + 2Nxy w,xy + Ny w,yy) ψ_k dA  [Pa],   g_k = (4/ab) ∂U_m/∂W_k
//! U_m = ½ ∫∫ Nᵀ a N dA                                             (the membrane strain energy)
//! ```
//! cubic in W. It is computed on a grid, not as a quartic tensor: the mode fields on an
//! (Kx + 1) × (Ky + 1) grid by separable transforms (dense products with sine and cosine tables,
//! O(K²M) per field for M modes per direction), the cosine coefficients of R by the discrete
//! cosine transform on the same grid, F by the division above, the membrane forces back on the
//! grid and the projection by the trapezoidal rule. With Kx = 2·m_max + 2 every sum is exact for
//! the trigonometric polynomials involved (the projection's integrand has degree 4·m_max < 2Kx),
//! so the grid adds no discretization error: the force is the Galerkin force of the modes.

use crate::model::plate::basis::{Basis, Mode};
use crate::model::plate::laminate::MembraneStiffness;
use nalgebra::DMatrix;
use std::f64::consts::PI;

/// The largest slope |∇w| \[rad\] within which this model's results are reported as valid:
/// the von Kármán strains keep the rotations to first order (sin θ ≈ θ, cos θ ≈ 1), so at θ =
/// 0.25 rad (14°) the neglected terms are 1 % (θ²/6) of the rotation and 3 % (θ²/2) of unity.
/// This is the project's reading of "moderate rotations", not a bound quoted from a source.
pub const MODERATE_ROTATION_LIMIT_RAD: f64 = 0.25;

/// [`VonKarman::work_mode_steps`] of the odd modes M × M ([`crate::model::plate::basis::odd_modes`]),
/// before the membrane is built: m_max = 2M − 1, so the grid has 4M + 1 points a side.
pub fn work_mode_steps_of_odd_modes(per_direction: u32) -> f64 {
    let points = (4 * per_direction + 1) as f64;
    5.0 * points * points * (2 * per_direction) as f64
}

/// The in-plane condition of the edges.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum InplaneEdges {
    /// The normal in-plane displacement is zero on every edge (u = 0 on x = 0, a; v = 0 on
    /// y = 0, b); shear-free, the tangential displacement free.
    Immovable,
    /// The edges stay straight and carry no mean normal force; shear-free.
    Movable,
}

impl InplaneEdges {
    pub fn name(&self) -> &'static str {
        match self {
            InplaneEdges::Immovable => "immovable",
            InplaneEdges::Movable => "movable",
        }
    }
}

/// A membrane the model does not cover.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum MembraneError {
    #[error(
        "the laminate's extension–shear coupling A16 or A26 is {ratio:e} of A11 (the large-deflection model needs a balanced stack, every +θ ply with a −θ ply, so that A16 = A26 = 0)"
    )]
    ExtensionShearCoupling { ratio: f64 },
    #[error("the membrane stiffness {name} is {value} N/m, not a positive finite number")]
    NotPositive { name: &'static str, value: f64 },
}

/// The membrane compliance a = A⁻¹ (A16 = A26 = 0) \[m/N\].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MembraneCompliance {
    pub a11_m_per_n: f64,
    pub a22_m_per_n: f64,
    pub a12_m_per_n: f64,
    pub a66_m_per_n: f64,
}

impl MembraneCompliance {
    /// a = A⁻¹; refuses extension–shear coupling larger than rounding (1e-9 of A11).
    pub fn of(a: &MembraneStiffness) -> Result<MembraneCompliance, MembraneError> {
        for (name, value) in [
            ("A11", a.a11_n_per_m),
            ("A22", a.a22_n_per_m),
            ("A66", a.a66_n_per_m),
        ] {
            if !(value.is_finite() && value > 0.0) {
                return Err(MembraneError::NotPositive { name, value });
            }
        }
        let ratio = a.a16_n_per_m.abs().max(a.a26_n_per_m.abs()) / a.a11_n_per_m;
        if ratio.is_nan() || ratio > 1e-9 {
            return Err(MembraneError::ExtensionShearCoupling { ratio });
        }
        let det = a.a11_n_per_m * a.a22_n_per_m - a.a12_n_per_m * a.a12_n_per_m;
        if !(det.is_finite() && det > 0.0) {
            return Err(MembraneError::NotPositive {
                name: "A11·A22 − A12²",
                value: det,
            });
        }
        Ok(MembraneCompliance {
            a11_m_per_n: a.a22_n_per_m / det,
            a22_m_per_n: a.a11_n_per_m / det,
            a12_m_per_n: -a.a12_n_per_m / det,
            a66_m_per_n: 1.0 / a.a66_n_per_m,
        })
    }
}

/// The membrane forces on the grid \[N/m\], and their uniform part.
#[derive(Debug, Clone, PartialEq)]
pub struct MembraneForces {
    pub nx_n_per_m: DMatrix<f64>,
    pub ny_n_per_m: DMatrix<f64>,
    pub nxy_n_per_m: DMatrix<f64>,
    /// (Nx0, Ny0): zero for movable edges.
    pub uniform_n_per_m: (f64, f64),
}

/// The von Kármán membrane of one plate and mode set: the tables of the grid transforms,
/// built once.
#[derive(Debug, Clone)]
pub struct VonKarman {
    modes: Vec<Mode>,
    edges: InplaneEdges,
    compliance: MembraneCompliance,
    length_x_m: f64,
    length_y_m: f64,
    /// Grid intervals per direction.
    kx: usize,
    ky: usize,
    /// The distinct mode numbers per direction, and each mode's (row, column) among them.
    mx: Vec<u32>,
    ny: Vec<u32>,
    place: Vec<(usize, usize)>,
    /// The mode fields' transforms: (grid × mode numbers) tables for x, (mode numbers × grid)
    /// for y, each with its derivative factor folded in, so that a field is two dense
    /// products of the amplitude matrix W (distinct m × distinct n):
    /// w,xx = [−α² sin]ₓ·W·[sin]_y, w,yy = [sin]ₓ·W·[−β² sin]_y, w,xy = [α cos]ₓ·W·[β cos]_y.
    sin_x_a2: DMatrix<f64>,
    sin_x: DMatrix<f64>,
    cos_x_a: DMatrix<f64>,
    sin_y: DMatrix<f64>,
    sin_y_b2: DMatrix<f64>,
    cos_y_b: DMatrix<f64>,
    /// The membrane's synthesis from F on the grid ([`ForceTables`]).
    grid: ForceTables,
    /// The discrete cosine transform (grid → coefficients of the even wavenumbers): (p × grid)
    /// for x, (grid × q) for y.
    dct_x: DMatrix<f64>,
    dct_y: DMatrix<f64>,
    /// The projection on the modes: (m × grid) and (grid × n) sine tables.
    project_x: DMatrix<f64>,
    project_y: DMatrix<f64>,
    /// 1/den(p, q) of the F_pq division, 0 at (0, 0).
    inverse_operator: DMatrix<f64>,
    /// Trapezoidal weights of the grid points (½ at the edges) per direction.
    weight_x: Vec<f64>,
    weight_y: Vec<f64>,
}

/// a·b for the small dense matrices of the transforms: column by column (c_j = Σ_k a_k b_kj,
/// contiguous columns, no packing), faster than the general product at these sizes (a few to
/// a few dozen rows and columns), where packing dominates.
fn product(a: &DMatrix<f64>, b: &DMatrix<f64>) -> DMatrix<f64> {
    let (rows, inner, cols) = (a.nrows(), a.ncols(), b.ncols());
    debug_assert_eq!(inner, b.nrows());
    let mut c = DMatrix::zeros(rows, cols);
    let (a, b) = (a.as_slice(), b.as_slice());
    for (j, column) in c.as_mut_slice().chunks_exact_mut(rows).enumerate() {
        for k in 0..inner {
            let factor = b[k + j * inner];
            if factor == 0.0 {
                continue;
            }
            for (c, a) in column.iter_mut().zip(&a[k * rows..(k + 1) * rows]) {
                *c += a * factor;
            }
        }
    }
    c
}

/// The K + 1 points i·L/K of a grid of K intervals over a length L.
fn grid_points(length_m: f64, intervals: usize) -> Vec<f64> {
    (0..=intervals)
        .map(|i| length_m * i as f64 / intervals as f64)
        .collect()
}

/// Two membranes are the same when they are built from the same plate, modes and edges (the
/// tables follow from these).
impl PartialEq for VonKarman {
    fn eq(&self, other: &VonKarman) -> bool {
        self.modes == other.modes
            && self.edges == other.edges
            && self.compliance == other.compliance
            && self.length_x_m == other.length_x_m
            && self.length_y_m == other.length_y_m
    }
}

/// The modal derivative fields of one displacement w on the grid: w,xx, w,yy, w,xy.
struct Curvatures {
    xx: DMatrix<f64>,
    yy: DMatrix<f64>,
    xy: DMatrix<f64>,
}

impl VonKarman {
    /// The membrane of the plate `basis` with stiffness `membrane`, for the modes `modes`
    /// (any (m, n), m, n ≥ 1, each at most once) and the edge condition `edges`.
    pub fn new(
        basis: &Basis,
        membrane: &MembraneStiffness,
        modes: &[Mode],
        edges: InplaneEdges,
    ) -> Result<VonKarman, MembraneError> {
        let compliance = MembraneCompliance::of(membrane)?;
        let (a, b) = (basis.length_x_m, basis.length_y_m);
        let distinct = |f: &dyn Fn(&Mode) -> u32| {
            let mut v: Vec<u32> = modes.iter().map(f).collect();
            v.sort_unstable();
            v.dedup();
            v
        };
        let mx = distinct(&|k| k.m);
        let ny = distinct(&|k| k.n);
        let place = modes
            .iter()
            .map(|k| {
                (
                    mx.binary_search(&k.m).expect("listed"),
                    ny.binary_search(&k.n).expect("listed"),
                )
            })
            .collect();
        let m_max = mx.last().copied().unwrap_or(1) as usize;
        let n_max = ny.last().copied().unwrap_or(1) as usize;
        let (kx, ky) = (2 * m_max + 2, 2 * n_max + 2);
        // (numbers × grid) of factor(number)·f(number·πi/K).
        let table = |numbers: &[u32], k: usize, f: fn(f64) -> f64, factor: &dyn Fn(f64) -> f64| {
            DMatrix::from_fn(numbers.len(), k + 1, |r, i| {
                let number = numbers[r] as f64;
                factor(number) * f(number * PI * i as f64 / k as f64)
            })
        };
        let (ka, kb) = (PI / a, PI / b);
        let px: Vec<u32> = (0..=m_max as u32).map(|p| 2 * p).collect();
        let qy: Vec<u32> = (0..=n_max as u32).map(|q| 2 * q).collect();
        let trapezoid = |k: usize| -> Vec<f64> {
            (0..=k)
                .map(|i| if i == 0 || i == k { 0.5 } else { 1.0 })
                .collect()
        };
        let (weight_x, weight_y) = (trapezoid(kx), trapezoid(ky));
        // f_p = (2/K) Σ'' f(x_i) cos(pπi/K) for 0 < p < K, (1/K) Σ'' for p = 0 (every p here
        // is below K).
        let dct = |numbers: &[u32], k: usize, w: &[f64]| {
            DMatrix::from_fn(numbers.len(), k + 1, |r, i| {
                let scale = if numbers[r] == 0 { 1.0 } else { 2.0 } / k as f64;
                scale * w[i] * (numbers[r] as f64 * PI * i as f64 / k as f64).cos()
            })
        };
        let c = &compliance;
        let inverse_operator = DMatrix::from_fn(px.len(), qy.len(), |r, s| {
            if r == 0 && s == 0 {
                return 0.0;
            }
            let (p, q) = (px[r] as f64 * PI / a, qy[s] as f64 * PI / b);
            1.0 / (c.a22_m_per_n * p.powi(4)
                + (2.0 * c.a12_m_per_n + c.a66_m_per_n) * p * p * q * q
                + c.a11_m_per_n * q.powi(4))
        });
        Ok(VonKarman {
            modes: modes.to_vec(),
            edges,
            compliance,
            length_x_m: a,
            length_y_m: b,
            kx,
            ky,
            sin_x_a2: table(&mx, kx, f64::sin, &|m| -(m * ka).powi(2)).transpose(),
            sin_x: table(&mx, kx, f64::sin, &|_| 1.0).transpose(),
            cos_x_a: table(&mx, kx, f64::cos, &|m| m * ka).transpose(),
            sin_y: table(&ny, ky, f64::sin, &|_| 1.0),
            sin_y_b2: table(&ny, ky, f64::sin, &|n| -(n * kb).powi(2)),
            cos_y_b: table(&ny, ky, f64::cos, &|n| n * kb),
            grid: ForceTables::new(
                (a, b),
                (m_max, n_max),
                &grid_points(a, kx),
                &grid_points(b, ky),
            ),
            dct_x: dct(&px, kx, &weight_x),
            dct_y: dct(&qy, ky, &weight_y).transpose(),
            project_x: table(&mx, kx, f64::sin, &|_| 1.0),
            project_y: table(&ny, ky, f64::sin, &|_| 1.0).transpose(),
            inverse_operator,
            weight_x,
            weight_y,
            mx,
            ny,
            place,
        })
    }

    /// The membrane's plate area ab \[m²\].
    pub fn area_m2(&self) -> f64 {
        self.length_x_m * self.length_y_m
    }

    pub fn modes(&self) -> &[Mode] {
        &self.modes
    }

    pub fn edges(&self) -> InplaneEdges {
        self.edges
    }

    /// Grid points per direction (Kx + 1, Ky + 1).
    pub fn grid_points(&self) -> (usize, usize) {
        (self.kx + 1, self.ky + 1)
    }

    fn alpha(&self, m: u32) -> f64 {
        m as f64 * PI / self.length_x_m
    }

    fn beta(&self, n: u32) -> f64 {
        n as f64 * PI / self.length_y_m
    }

    /// The amplitude matrix (distinct m × distinct n) of the modal vector `w`.
    fn amplitude_matrix(&self, w: &[f64]) -> DMatrix<f64> {
        let mut c = DMatrix::zeros(self.mx.len(), self.ny.len());
        for (k, &(r, s)) in self.place.iter().enumerate() {
            c[(r, s)] = w[k];
        }
        c
    }

    fn curvatures(&self, w: &[f64]) -> Curvatures {
        let c = self.amplitude_matrix(w);
        Curvatures {
            xx: product(&self.sin_x_a2, &product(&c, &self.sin_y)),
            yy: product(&self.sin_x, &product(&c, &self.sin_y_b2)),
            xy: product(&self.cos_x_a, &product(&c, &self.cos_y_b)),
        }
    }

    /// ⟨½ w1,x w2,x⟩ and ⟨½ w1,y w2,y⟩, the plate means (the modes are orthogonal).
    fn mean_slope_products(&self, w1: &[f64], w2: &[f64]) -> (f64, f64) {
        self.modes
            .iter()
            .zip(w1.iter().zip(w2))
            .fold((0.0, 0.0), |(ex, ey), (k, (u, v))| {
                let (a, b) = (self.alpha(k.m), self.beta(k.n));
                (ex + u * v * a * a / 8.0, ey + u * v * b * b / 8.0)
            })
    }

    /// The membrane forces of the symmetric bilinear form N(w1, w2) (N(w, w) is the membrane
    /// of w; it is linear in the compatibility right-hand side).
    fn membrane_of(
        &self,
        c1: &Curvatures,
        c2: &Curvatures,
        w1: &[f64],
        w2: &[f64],
    ) -> MembraneForces {
        let (f, uniform) = self.airy(c1, c2, w1, w2);
        self.grid.forces(&f, uniform)
    }

    /// The Airy coefficients F_pq (even p × even q) and the uniform forces (Nx0, Ny0) of the
    /// symmetric bilinear form N(w1, w2).
    fn airy(
        &self,
        c1: &Curvatures,
        c2: &Curvatures,
        w1: &[f64],
        w2: &[f64],
    ) -> (DMatrix<f64>, (f64, f64)) {
        // R = ½(2 w1,xy w2,xy − w1,xx w2,yy − w2,xx w1,yy)
        let mut r = c1.xy.component_mul(&c2.xy);
        for (((r, a), b), (c, d)) in r
            .as_mut_slice()
            .iter_mut()
            .zip(c1.xx.as_slice())
            .zip(c2.yy.as_slice())
            .zip(c2.xx.as_slice().iter().zip(c1.yy.as_slice()))
        {
            *r -= 0.5 * (a * b + c * d);
        }
        let f =
            product(&product(&self.dct_x, &r), &self.dct_y).component_mul(&self.inverse_operator);
        let uniform = match self.edges {
            InplaneEdges::Movable => (0.0, 0.0),
            InplaneEdges::Immovable => {
                let (ex, ey) = self.mean_slope_products(w1, w2);
                let c = &self.compliance;
                let det = c.a11_m_per_n * c.a22_m_per_n - c.a12_m_per_n * c.a12_m_per_n;
                (
                    (c.a22_m_per_n * ex - c.a12_m_per_n * ey) / det,
                    (c.a11_m_per_n * ey - c.a12_m_per_n * ex) / det,
                )
            }
        };
        (f, uniform)
    }

    /// −(4/ab) ∫∫ (Nx w,xx + 2Nxy w,xy + Ny w,yy) ψ_k dA for every mode k \[Pa\].
    fn projected(&self, n: &MembraneForces, c: &Curvatures) -> Vec<f64> {
        let mut g = n.nx_n_per_m.component_mul(&c.xx);
        for (((g, a), b), (d, e)) in g
            .as_mut_slice()
            .iter_mut()
            .zip(n.nxy_n_per_m.as_slice())
            .zip(c.xy.as_slice())
            .zip(n.ny_n_per_m.as_slice().iter().zip(c.yy.as_slice()))
        {
            *g += 2.0 * a * b + d * e;
        }
        // The sines vanish at the edge points, so the trapezoidal sum is the plain sum.
        let modal = product(&product(&self.project_x, &g), &self.project_y);
        let scale = -4.0 / (self.kx * self.ky) as f64;
        self.place
            .iter()
            .map(|&(r, s)| scale * modal[(r, s)])
            .collect()
    }

    /// The membrane forces of the displacement with modal amplitudes `w_m` on the grid.
    pub fn membrane_forces(&self, w_m: &[f64]) -> MembraneForces {
        let c = self.curvatures(w_m);
        self.membrane_of(&c, &c, w_m, w_m)
    }

    /// (Nx, Ny, Nxy) \[N/m\] at the plate centre (a/2, b/2), a point of the grid (Kx, Ky even).
    pub fn centre_forces_n_per_m(&self, w_m: &[f64]) -> (f64, f64, f64) {
        let n = self.membrane_forces(w_m);
        let (i, j) = (self.kx / 2, self.ky / 2);
        (
            n.nx_n_per_m[(i, j)],
            n.ny_n_per_m[(i, j)],
            n.nxy_n_per_m[(i, j)],
        )
    }

    /// The membrane compliance a = A⁻¹ the membrane was built with.
    pub fn compliance(&self) -> MembraneCompliance {
        self.compliance
    }

    /// g_k(W) \[Pa\]: the membrane's restoring pressure on each mode.
    pub fn restoring_pressure_pa(&self, w_m: &[f64]) -> Vec<f64> {
        let c = self.curvatures(w_m);
        let n = self.membrane_of(&c, &c, w_m, w_m);
        self.projected(&n, &c)
    }
}

mod static_response;
mod tables;
pub use tables::ForceTables;
mod tangent;
pub use static_response::{NotConverged, StaticSolution, static_response, static_response_from};

#[cfg(test)]
mod tests;
