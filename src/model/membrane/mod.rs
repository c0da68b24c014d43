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
//!
//! The cost (issue 46, measured by `cargo bench -- membrane` on the 2-core AVX-512 VM,
//! 2026-12-25, the thin CFRP plate of Table 5 at 144 odd modes): 157 µs an evaluation on the
//! full 49 × 49 grid with the hand-written column products, 35 µs on the folded 25 × 25 grid
//! ([`Axis`]: the odd modes' fields are symmetric about the middle), 15 µs with nalgebra's
//! products (matrixmultiply's blocked AVX-512 kernels) into buffers kept between steps
//! ([`Workspace`]: no allocation per step). The 16 products of an evaluation do 1.6e5
//! multiply–adds (3 curvature and 3 force fields, each a (grid × numbers)(numbers × grid)
//! pair, the cosine transform's pair, the projection's pair), about 1e4 cycles at the 16 double
//! FMAs a cycle of two 512-bit ports, 3.5 µs at 2.9 GHz: the evaluation takes about 4 times
//! that bound, the products being small (12 to 25 rows, where packing and the edges of the
//! kernels weigh). Fast cosine transforms do not pay at these sizes: one of the 49 points
//! costs about 49·log₂ 96 ≈ 300 complex operations a line, no fewer than the dense product's
//! 25·24 multiply–adds on the folded grid, at a worse use of the vector width.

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
/// before the membrane is built: m_max = 2M − 1, so the grid has 4M + 1 points a side, of
/// which the 2M + 1 up to the middle are evaluated (the odd modes' fields are symmetric).
pub fn work_mode_steps_of_odd_modes(per_direction: u32) -> f64 {
    let points = (2 * per_direction + 1) as f64;
    3.0 * points * points * (2 * per_direction) as f64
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
    #[error(
        "the von Kármán membrane is a sine series of the simply-supported plate; the plate's basis is {support:?}"
    )]
    NotSineSeries {
        support: crate::model::plate::basis::Support,
    },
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

/// The K + 1 points i·L/K of a grid of K intervals over a length L.
fn grid_points(length_m: f64, intervals: usize) -> Vec<f64> {
    (0..=intervals)
        .map(|i| length_m * i as f64 / intervals as f64)
        .collect()
}

/// One direction of the grid: K intervals, and the points evaluated with their trapezoidal
/// weights (½ at the edges). When every mode number of the direction is odd, every field the
/// membrane sums is symmetric about the middle (sin(mπx/a) is, m odd; cos(mπx/a) is
/// antisymmetric and enters in products of two; the Airy terms cos(pπx/a), p even, are
/// symmetric), so only the points 0..=K/2 are evaluated, each weight doubled but the middle's:
/// the same sums, a quarter of the grid for the odd modes both ways (the paper's), at a change
/// of rounding only.
struct Axis {
    intervals: usize,
    weight: Vec<f64>,
}

impl Axis {
    fn new(intervals: usize, numbers: &[u32]) -> Axis {
        let full = |i: usize| if i == 0 || i == intervals { 0.5 } else { 1.0 };
        let weight = if numbers.iter().all(|m| m % 2 == 1) && intervals.is_multiple_of(2) {
            let middle = intervals / 2;
            (0..=middle)
                .map(|i| {
                    if i == middle {
                        full(i)
                    } else {
                        full(i) + full(intervals - i)
                    }
                })
                .collect()
        } else {
            (0..=intervals).map(full).collect()
        };
        Axis { intervals, weight }
    }

    fn points(&self) -> usize {
        self.weight.len()
    }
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
#[derive(Debug, Clone)]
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
        if !basis.is_sine_series() {
            return Err(MembraneError::NotSineSeries {
                support: basis.support,
            });
        }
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
        let (axis_x, axis_y) = (Axis::new(kx, &mx), Axis::new(ky, &ny));
        // (numbers × evaluated grid points) of factor(number)·f(number·πi/K)·weight(i).
        let table = |numbers: &[u32],
                     axis: &Axis,
                     f: fn(f64) -> f64,
                     factor: &dyn Fn(f64) -> f64,
                     weighted: bool| {
            DMatrix::from_fn(numbers.len(), axis.points(), |r, i| {
                let number = numbers[r] as f64;
                let weight = if weighted { axis.weight[i] } else { 1.0 };
                weight * factor(number) * f(number * PI * i as f64 / axis.intervals as f64)
            })
        };
        let (ka, kb) = (PI / a, PI / b);
        let px: Vec<u32> = (0..=m_max as u32).map(|p| 2 * p).collect();
        let qy: Vec<u32> = (0..=n_max as u32).map(|q| 2 * q).collect();
        // f_p = (2/K) Σ'' f(x_i) cos(pπi/K) for 0 < p < K, (1/K) Σ'' for p = 0 (every p here
        // is below K), Σ'' over the evaluated points with their (folded) trapezoidal weights.
        let dct = |numbers: &[u32], axis: &Axis| {
            let k = axis.intervals as f64;
            DMatrix::from_fn(numbers.len(), axis.points(), |r, i| {
                let scale = if numbers[r] == 0 { 1.0 } else { 2.0 } / k;
                scale * axis.weight[i] * (numbers[r] as f64 * PI * i as f64 / k).cos()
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
            sin_x_a2: table(&mx, &axis_x, f64::sin, &|m| -(m * ka).powi(2), false).transpose(),
            sin_x: table(&mx, &axis_x, f64::sin, &|_| 1.0, false).transpose(),
            cos_x_a: table(&mx, &axis_x, f64::cos, &|m| m * ka, false).transpose(),
            sin_y: table(&ny, &axis_y, f64::sin, &|_| 1.0, false),
            sin_y_b2: table(&ny, &axis_y, f64::sin, &|n| -(n * kb).powi(2), false),
            cos_y_b: table(&ny, &axis_y, f64::cos, &|n| n * kb, false),
            grid: ForceTables::new(
                (a, b),
                (m_max, n_max),
                &grid_points(a, kx)[..axis_x.points()],
                &grid_points(b, ky)[..axis_y.points()],
            ),
            dct_x: dct(&px, &axis_x),
            dct_y: dct(&qy, &axis_y).transpose(),
            project_x: table(&mx, &axis_x, f64::sin, &|_| 1.0, true),
            project_y: table(&ny, &axis_y, f64::sin, &|_| 1.0, true).transpose(),
            inverse_operator,
            weight_x: axis_x.weight,
            weight_y: axis_y.weight,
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

    /// Grid points evaluated per direction: Kx + 1 and Ky + 1, or Kx/2 + 1 and Ky/2 + 1 where
    /// the direction's mode numbers are all odd (the fields are symmetric, [`Axis`]).
    pub fn grid_points(&self) -> (usize, usize) {
        (self.weight_x.len(), self.weight_y.len())
    }

    fn alpha(&self, m: u32) -> f64 {
        m as f64 * PI / self.length_x_m
    }

    fn beta(&self, n: u32) -> f64 {
        n as f64 * PI / self.length_y_m
    }

    /// The buffers of one evaluation on this membrane's grid ([`Workspace`]).
    pub fn workspace(&self) -> Workspace {
        let (gx, gy) = self.grid_points();
        let (m, n) = (self.mx.len(), self.ny.len());
        let (p, q) = (self.dct_x.nrows(), self.dct_y.ncols());
        let grid = || DMatrix::zeros(gx, gy);
        Workspace {
            amplitude: DMatrix::zeros(m, n),
            modes_by_grid: DMatrix::zeros(m, gy),
            curvatures: Curvatures {
                xx: grid(),
                yy: grid(),
                xy: grid(),
            },
            transform: Transform {
                integrand: grid(),
                coefficients_by_grid: DMatrix::zeros(p, gy),
                airy: DMatrix::zeros(p, q),
            },
            forces: MembraneForces {
                nx_n_per_m: grid(),
                ny_n_per_m: grid(),
                nxy_n_per_m: grid(),
                uniform_n_per_m: (0.0, 0.0),
            },
            modal: DMatrix::zeros(m, n),
            scratch_modes: Vec::new(),
        }
    }

    /// The amplitude matrix (distinct m × distinct n) of the modal vector `w`, into `c`.
    fn amplitude_matrix_into(&self, w: &[f64], c: &mut DMatrix<f64>) {
        c.fill(0.0);
        for (k, &(r, s)) in self.place.iter().enumerate() {
            c[(r, s)] = w[k];
        }
    }

    /// w,xx, w,yy, w,xy of the modal vector `w` on the grid, into `out` (`amplitude` and
    /// `modes_by_grid`: buffers of the (m × n) and (m × grid y) products).
    fn curvatures_into(
        &self,
        w: &[f64],
        amplitude: &mut DMatrix<f64>,
        modes_by_grid: &mut DMatrix<f64>,
        out: &mut Curvatures,
    ) {
        self.amplitude_matrix_into(w, amplitude);
        for (x_table, y_table, field) in [
            (&self.sin_x_a2, &self.sin_y, &mut out.xx),
            (&self.sin_x, &self.sin_y_b2, &mut out.yy),
            (&self.cos_x_a, &self.cos_y_b, &mut out.xy),
        ] {
            modes_by_grid.gemm(1.0, amplitude, y_table, 0.0);
            field.gemm(1.0, x_table, modes_by_grid, 0.0);
        }
    }

    fn curvatures(&self, w: &[f64]) -> Curvatures {
        let mut work = self.workspace();
        let (amplitude, by_grid) = (&mut work.amplitude, &mut work.modes_by_grid);
        self.curvatures_into(w, amplitude, by_grid, &mut work.curvatures);
        work.curvatures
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
        let mut work = self.workspace();
        let t = &mut work.transform;
        let uniform = self.airy_into(c1, c2, w1, w2, t);
        self.grid.forces_into(
            &t.airy,
            uniform,
            &mut t.coefficients_by_grid,
            &mut work.forces,
        );
        work.forces
    }

    /// The Airy coefficients F_pq (even p × even q) of the symmetric bilinear form N(w1, w2)
    /// into `t.airy`, and its uniform forces (Nx0, Ny0).
    fn airy_into(
        &self,
        c1: &Curvatures,
        c2: &Curvatures,
        w1: &[f64],
        w2: &[f64],
        t: &mut Transform,
    ) -> (f64, f64) {
        let Transform {
            integrand: rhs,
            coefficients_by_grid,
            airy: f,
        } = t;
        // R = ½(2 w1,xy w2,xy − w1,xx w2,yy − w2,xx w1,yy)
        rhs.copy_from(&c1.xy);
        rhs.component_mul_assign(&c2.xy);
        for (((r, a), b), (c, d)) in rhs
            .as_mut_slice()
            .iter_mut()
            .zip(c1.xx.as_slice())
            .zip(c2.yy.as_slice())
            .zip(c2.xx.as_slice().iter().zip(c1.yy.as_slice()))
        {
            *r -= 0.5 * (a * b + c * d);
        }
        coefficients_by_grid.gemm(1.0, &self.dct_x, rhs, 0.0);
        f.gemm(1.0, coefficients_by_grid, &self.dct_y, 0.0);
        f.component_mul_assign(&self.inverse_operator);
        match self.edges {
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
        }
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
        let mut work = self.workspace();
        let uniform = self.airy_into(c1, c2, w1, w2, &mut work.transform);
        (work.transform.airy, uniform)
    }

    /// −(4/ab) ∫∫ (Nx w,xx + 2Nxy w,xy + Ny w,yy) ψ_k dA for every mode k \[Pa\], into `out`
    /// (`integrand`, `modes_by_grid` and `modal`: buffers of the grid, (m × grid y) and
    /// (m × n)).
    fn projected_into(
        &self,
        n: &MembraneForces,
        c: &Curvatures,
        integrand: &mut DMatrix<f64>,
        modes_by_grid: &mut DMatrix<f64>,
        modal: &mut DMatrix<f64>,
        out: &mut [f64],
    ) {
        integrand.copy_from(&n.nx_n_per_m);
        integrand.component_mul_assign(&c.xx);
        for (((g, a), b), (d, e)) in integrand
            .as_mut_slice()
            .iter_mut()
            .zip(n.nxy_n_per_m.as_slice())
            .zip(c.xy.as_slice())
            .zip(n.ny_n_per_m.as_slice().iter().zip(c.yy.as_slice()))
        {
            *g += 2.0 * a * b + d * e;
        }
        // The projection tables carry the trapezoidal weights (the sines vanish at the edges).
        modes_by_grid.gemm(1.0, &self.project_x, integrand, 0.0);
        modal.gemm(1.0, modes_by_grid, &self.project_y, 0.0);
        let scale = -4.0 / (self.kx * self.ky) as f64;
        for (g, &(r, s)) in out.iter_mut().zip(&self.place) {
            *g = scale * modal[(r, s)];
        }
    }

    /// −(4/ab) ∫∫ (Nx w,xx + 2Nxy w,xy + Ny w,yy) ψ_k dA for every mode k \[Pa\].
    fn projected(&self, n: &MembraneForces, c: &Curvatures) -> Vec<f64> {
        let mut work = self.workspace();
        let mut out = vec![0.0; self.modes.len()];
        let Workspace {
            transform,
            modes_by_grid,
            modal,
            ..
        } = &mut work;
        let integrand = &mut transform.integrand;
        self.projected_into(n, c, integrand, modes_by_grid, modal, &mut out);
        out
    }

    /// The membrane forces of the displacement with modal amplitudes `w_m` on the grid.
    pub fn membrane_forces(&self, w_m: &[f64]) -> MembraneForces {
        let c = self.curvatures(w_m);
        self.membrane_of(&c, &c, w_m, w_m)
    }

    /// (Nx, Ny, Nxy) \[N/m\] at the plate centre (a/2, b/2), a point of the grid (Kx, Ky even;
    /// the last point evaluated where a direction is folded).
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
        let mut g = vec![0.0; self.modes.len()];
        self.restoring_pressure_into(w_m, &mut self.workspace(), &mut g);
        g
    }

    /// [`VonKarman::restoring_pressure_pa`] into `g_pa`, with the buffers of `work` (from
    /// [`VonKarman::workspace`]): no allocation, so a run evaluates it every step.
    pub fn restoring_pressure_into(&self, w_m: &[f64], work: &mut Workspace, g_pa: &mut [f64]) {
        let Workspace {
            amplitude,
            modes_by_grid,
            curvatures,
            transform: t,
            forces,
            modal,
            ..
        } = work;
        self.curvatures_into(w_m, amplitude, modes_by_grid, curvatures);
        let uniform = self.airy_into(curvatures, curvatures, w_m, w_m, t);
        self.grid
            .forces_into(&t.airy, uniform, &mut t.coefficients_by_grid, forces);
        let integrand = &mut t.integrand;
        self.projected_into(forces, curvatures, integrand, modes_by_grid, modal, g_pa);
    }

    /// U_m \[J\] from the restoring pressure `g_pa` at `w_m`: U_m is homogeneous of degree 4 in
    /// W (N is quadratic, the uniform part too), so Σ W_k ∂U_m/∂W_k = 4U_m (Euler) and, with
    /// g_k = (4/ab) ∂U_m/∂W_k, U_m = (ab/16) Σ W_k g_k, the same as
    /// [`VonKarman::membrane_energy_j`] to rounding at the cost of one product a mode.
    pub fn membrane_energy_from_restoring_j(&self, w_m: &[f64], g_pa: &[f64]) -> f64 {
        let work: f64 = w_m.iter().zip(g_pa).map(|(w, g)| w * g).sum();
        self.area_m2() * work / 16.0
    }
}

/// The buffers of one evaluation of the membrane ([`VonKarman::workspace`]): what
/// [`VonKarman::restoring_pressure_into`] writes between the tables, kept by the caller so
/// that a run allocates nothing per step.
#[derive(Debug, Clone)]
pub struct Workspace {
    amplitude: DMatrix<f64>,
    modes_by_grid: DMatrix<f64>,
    curvatures: Curvatures,
    transform: Transform,
    forces: MembraneForces,
    modal: DMatrix<f64>,
    /// One value a mode (the tangent's second projection).
    scratch_modes: Vec<f64>,
}

/// The buffers of the compatibility solve: R (then the projection's integrand) on the grid,
/// its cosine transform along x (even p × grid y), the Airy coefficients F (even p × even q).
#[derive(Debug, Clone)]
struct Transform {
    integrand: DMatrix<f64>,
    coefficients_by_grid: DMatrix<f64>,
    airy: DMatrix<f64>,
}

mod static_response;
mod tables;
pub use tables::ForceTables;
mod tangent;
pub use static_response::{NotConverged, StaticSolution, static_response, static_response_from};

#[cfg(test)]
mod tests;
