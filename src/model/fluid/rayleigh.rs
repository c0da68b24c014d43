//! The exact (incompressible potential-flow) added mass of the plate set in an infinite rigid
//! baffle, water on one side: the Rayleigh integral over the plate's own mode shapes. It is what
//! Greenspon's Eq. (26) approximates ("accurate only for the first mode", Sec. 2.2) and what the
//! improved Eq. (28) is "only an approximate attempt" at (Sec. 4.1).
//!
//! ```text
//! φ_j(x) = (1/2π) ∫∫ ψ_j(x′)/|x − x′| dA′          potential of mode j (unit normal velocity)
//! M_ij   = ρw ∫∫ ψ_i φ_j dA                        modal added mass [kg], symmetric positive definite
//! 𝓜_ij  = M_ij / ∫∫ψ² dA = M_ij/(ab/4)            areal modal added mass [kg/m²], comparable with (26), (28)
//! ```
//! Discretization: the plate is cut into nx × ny equal cells; ψ is sampled at the cell centres
//! and the 1/r kernel is integrated exactly over each cell (closed form
//! ∫∫ dx dy / r = x ln(y + r) + y ln(x + r)), so the singular self-cell is exact; cells farther
//! than 32 cells take the cell-average Taylor series of 1/r to 6th order instead (more accurate
//! there than the corner formula, which loses digits to cancellation). The mode shapes
//! are separable, ψ = X(x)·Y(y), so the four-fold sum factors into 1D correlations of the shape
//! samples and one pass over a quadrant of the kernel:
//!
//! ```text
//! M_ij = ρw hx hy / 2π · Σ_{d≥0} Σ_{e≥0} K(d, e) · S^x_{m_i m_j}(d) · S^y_{n_i n_j}(e)
//! S^x_{m m'}(d) = Σ_k X_m(k + d) X_m'(k) + [d > 0] Σ_k X_m(k) X_m'(k + d)
//! ```
//! The error is O(h²) (measured: order 1.9–2.0); two grids, N and N/2 cells, are combined by
//! Richardson extrapolation, whose error is O(h³) (measured); a third grid, N/4, estimates it.
//! The finest grid has 44 cells per half-wave of the highest mode, which puts the extrapolated
//! diagonal within 1.8e-5 of a grid twice as fine for the paper's 144-mode plates (estimate
//! 2.0e-5), in about 0.15 s for the three grids (release build, one core; about 0.09 s for a
//! second plate of the same cell counts, whose kernel quadrant is kept): the correlations of the
//! separable shape samples go through the FFT (`rustfft`), and the kernel pass of all factor
//! pairs is one matrix product.

use crate::model::fluid::Fluid;
use crate::model::plate::basis::{Basis, Direction, Mode};
use crate::model::recent::Recent;
use nalgebra::DMatrix;
use rustfft::FftPlanner;
use rustfft::num_complex::Complex;
use std::collections::HashMap;
use std::f64::consts::PI;

/// Cells per half-wave of the highest mode on the finest grid.
pub const CELLS_PER_HALF_WAVE: usize = 44;
/// How much the error of the Richardson-extrapolated value falls when the cells are halved
/// (2³: third order, measured).
pub const EXTRAPOLATED_ERROR_RATIO: f64 = 8.0;
/// Fewest cells across the plate on the finest grid (for the fundamental).
pub const MIN_CELLS: usize = 128;

/// The modal added mass of a set of modes.
#[derive(Debug, Clone, PartialEq)]
pub struct ModalAddedMass {
    pub modes: Vec<Mode>,
    /// 𝓜_ij \[kg/m²\]: the force per unit area on mode i per unit acceleration of mode j.
    pub areal_kg_per_m2: DMatrix<f64>,
    /// Estimated relative discretization error of the diagonal: the largest relative change
    /// between the extrapolation used, from the grids (N, N/2), and the coarser one from
    /// (N/2, N/4), divided by 2³ − 1 = [`EXTRAPOLATED_ERROR_RATIO`] − 1 because the
    /// extrapolated error falls as h³ (measured on the paper's 144-mode plates: it falls by 8.07
    /// from N = 506 to 1012 cells; `tests/model/added_mass.rs` checks the estimate against a
    /// grid twice as fine).
    pub estimated_rel_error: f64,
    /// Cells across the plate (x, y) on the finest grid.
    pub cells: (usize, usize),
}

impl ModalAddedMass {
    /// 𝓜_kk \[kg/m²\] of the k-th mode (the uncoupled, "rayleigh" added mass).
    pub fn diagonal(&self, k: usize) -> f64 {
        self.areal_kg_per_m2[(k, k)]
    }
}

mod kernel;
use kernel::*;

/// Folded correlations of the shape samples of one direction through the FFT: each factor is
/// transformed once (zero-padded to a power of two ≥ 2n), and a pair's correlation is one
/// inverse transform of U·V̄, whose entries d and L − d are the forward and backward sums of
/// [`folded_correlation`] (O(n log n) per pair instead of O(n²)).
struct Correlator {
    n: usize,
    spectra: Vec<Vec<Complex<f64>>>,
    inverse: std::sync::Arc<dyn rustfft::Fft<f64>>,
}

impl Correlator {
    fn new(shapes: &[Vec<f64>]) -> Correlator {
        let n = shapes[0].len();
        let len = (2 * n).next_power_of_two();
        let mut planner = FftPlanner::new();
        let forward = planner.plan_fft_forward(len);
        let spectra = shapes
            .iter()
            .map(|u| {
                let mut buf: Vec<Complex<f64>> = (0..len)
                    .map(|k| Complex::new(u.get(k).copied().unwrap_or(0.0), 0.0))
                    .collect();
                forward.process(&mut buf);
                buf
            })
            .collect();
        Correlator {
            n,
            spectra,
            inverse: planner.plan_fft_inverse(len),
        }
    }

    /// S_{ab}(d), d = 0 … n − 1, of factors a and b.
    fn folded(&self, a: usize, b: usize) -> Vec<f64> {
        let len = self.spectra[a].len();
        let mut buf: Vec<Complex<f64>> = self.spectra[a]
            .iter()
            .zip(&self.spectra[b])
            .map(|(u, v)| u * v.conj())
            .collect();
        self.inverse.process(&mut buf);
        let scale = 1.0 / len as f64;
        (0..self.n)
            .map(|d| {
                let backward = if d > 0 { buf[len - d].re } else { 0.0 };
                (buf[d].re + backward) * scale
            })
            .collect()
    }
}

/// M_ij \[kg\] on one grid for separable shapes: `x_shapes[a]`, `y_shapes[b]` are the 1D factors
/// sampled at the nx (ny) cell centres, and each mode is a pair (a, b) of factor indices.
pub fn separable_matrix_kg(
    fluid: &Fluid,
    length_x_m: f64,
    length_y_m: f64,
    x_shapes: &[Vec<f64>],
    y_shapes: &[Vec<f64>],
    modes: &[(usize, usize)],
) -> DMatrix<f64> {
    let n = modes.len();
    let entries = row_major(n);
    let values = separable_entries_kg(
        fluid, length_x_m, length_y_m, x_shapes, y_shapes, modes, &entries,
    );
    DMatrix::from_row_slice(n, n, &values)
}

/// Every entry (i, j) of an n × n matrix, row by row: the order in which the factor pairs'
/// correlations are first met, and so which of S_ab, S_ba (equal but for rounding) is computed.
fn row_major(n: usize) -> Vec<(usize, usize)> {
    (0..n).flat_map(|i| (0..n).map(move |j| (i, j))).collect()
}

/// The entries (i, j) of [`separable_matrix_kg`] listed in `entries` only, each computed exactly
/// as there: the correlations and kernel passes only of the factor pairs they need (the
/// diagonal of 2500 modes needs 50 pairs of x factors, the whole matrix 1275).
fn separable_entries_kg(
    fluid: &Fluid,
    length_x_m: f64,
    length_y_m: f64,
    x_shapes: &[Vec<f64>],
    y_shapes: &[Vec<f64>],
    modes: &[(usize, usize)],
    entries: &[(usize, usize)],
) -> Vec<f64> {
    let (nx, ny) = (x_shapes[0].len(), y_shapes[0].len());
    let (hx, hy) = (length_x_m / nx as f64, length_y_m / ny as f64);
    let key = |a: usize, b: usize| (a.min(b), a.max(b));
    let (cx, cy) = (Correlator::new(x_shapes), Correlator::new(y_shapes));
    let mut sx: HashMap<(usize, usize), Vec<f64>> = HashMap::new();
    let mut sy: HashMap<(usize, usize), Vec<f64>> = HashMap::new();
    for &(i, j) in entries {
        let ((a, b), (c, d)) = (modes[i], modes[j]);
        sx.entry(key(a, c)).or_insert_with(|| cx.folded(a, c));
        sy.entry(key(b, d)).or_insert_with(|| cy.folded(b, d));
    }
    // T_{a c}(e) = Σ_d S^x_{a c}(d) K(d, e) for every pair of x factors: one matrix product
    // (pairs × nx)·(nx × ny), taken as Tᵀ = Kᵀ·Sᵀ on the column-major views of the row-major
    // kernel and of the pairs' correlations laid side by side.
    let x_pairs: Vec<(usize, usize)> = sx.keys().copied().collect();
    let stacked: Vec<f64> = x_pairs.iter().flat_map(|p| sx[p].iter().copied()).collect();
    let s_t = nalgebra::DMatrixView::from_slice(&stacked, nx, x_pairs.len());
    let product = kernel_pass(nx, ny, hx, hy, s_t);
    let t: HashMap<(usize, usize), &[f64]> = x_pairs
        .iter()
        .enumerate()
        .map(|(p, pair)| (*pair, &product.as_slice()[p * ny..(p + 1) * ny]))
        .collect();
    // The unit quadrant's hy back in.
    let scale = fluid.density_kg_per_m3 * hx * hy * hy / (2.0 * PI);
    entries
        .iter()
        .map(|&(i, j)| {
            let (a, b) = modes[i];
            let (c, d) = modes[j];
            let row = t[&key(a, c)];
            let s = &sy[&key(b, d)];
            scale * row.iter().zip(s).map(|(x, y)| x * y).sum::<f64>()
        })
        .collect()
}

/// M_ij \[kg\] of `modes` on an nx × ny grid.
fn matrix_on_grid(
    fluid: &Fluid,
    basis: &Basis,
    modes: &[Mode],
    nx: usize,
    ny: usize,
) -> DMatrix<f64> {
    let n = modes.len();
    let entries = row_major(n);
    DMatrix::from_row_slice(
        n,
        n,
        &entries_on_grid(fluid, basis, modes, nx, ny, &entries),
    )
}

/// The entries (i, j) of [`matrix_on_grid`] listed in `entries`.
fn entries_on_grid(
    fluid: &Fluid,
    basis: &Basis,
    modes: &[Mode],
    nx: usize,
    ny: usize,
    entries: &[(usize, usize)],
) -> Vec<f64> {
    let mut ms: Vec<u32> = modes.iter().map(|m| m.m).collect();
    let mut ns: Vec<u32> = modes.iter().map(|m| m.n).collect();
    ms.sort_unstable();
    ms.dedup();
    ns.sort_unstable();
    ns.dedup();
    let x_shapes: Vec<Vec<f64>> = ms
        .iter()
        .map(|&m| basis.axis_factor_at_cell_centres(Direction::X, m, nx))
        .collect();
    let y_shapes: Vec<Vec<f64>> = ns
        .iter()
        .map(|&n| basis.axis_factor_at_cell_centres(Direction::Y, n, ny))
        .collect();
    let pairs: Vec<(usize, usize)> = modes
        .iter()
        .map(|md| {
            (
                ms.binary_search(&md.m).expect("listed"),
                ns.binary_search(&md.n).expect("listed"),
            )
        })
        .collect();
    separable_entries_kg(
        fluid,
        basis.length_x_m,
        basis.length_y_m,
        &x_shapes,
        &y_shapes,
        &pairs,
        entries,
    )
}

/// The diagonal 𝓜_kk \[kg/m²\] of [`modal_added_mass`] alone (the uncoupled `rayleigh` added
/// mass), the same numbers to the bit (the same grids, entries and extrapolation), at the cost of
/// the diagonal's factor pairs only: the 2500 modes of `modes = 50` need 50 pairs of x factors
/// where the whole matrix needs 1275.
pub fn diagonal_added_mass(fluid: &Fluid, basis: &Basis, modes: &[Mode]) -> Vec<f64> {
    let (nx, ny) = cells_for(modes);
    let diagonal: Vec<(usize, usize)> = (0..modes.len()).map(|k| (k, k)).collect();
    let fine = entries_on_grid(fluid, basis, modes, nx, ny, &diagonal);
    let half = entries_on_grid(fluid, basis, modes, nx / 2, ny / 2, &diagonal);
    let norm = basis.length_x_m * basis.length_y_m * 0.25;
    fine.iter()
        .zip(&half)
        .map(|(f, h)| (f * 4.0 - h) / 3.0 / norm)
        .collect()
}

/// Multiply–adds of [`modal_added_mass`] (`whole` = true) or [`diagonal_added_mass`] for
/// `modes`: the kernel passes, one per x factor pair over the finest grid's nx·ny cells, and
/// the entries' dot products (× 1.3 for the coarser grids). For refusing a set-up that would
/// run for minutes, with the estimate in the message.
pub fn work_estimate(modes: &[Mode], whole: bool) -> f64 {
    let (nx, ny) = cells_for(modes);
    let count = distinct_count;
    let xs = count(modes.iter().map(|m| m.m).collect());
    let n = modes.len() as f64;
    let (x_pairs, entries) = if whole {
        (xs * (xs + 1.0) / 2.0, n * n)
    } else {
        (xs, n)
    };
    1.3 * (x_pairs * nx as f64 * ny as f64 + entries * ny as f64 + (nx * ny) as f64 * 30.0)
}

/// How many distinct mode numbers `numbers` holds.
fn distinct_count(mut numbers: Vec<u32>) -> f64 {
    numbers.sort_unstable();
    numbers.dedup();
    numbers.len() as f64
}

/// Bytes the finest grid takes while [`modal_added_mass`] (`whole`) or [`diagonal_added_mass`]
/// runs, estimated: the kernel (the whole quadrant when it is kept, else a block of
/// [`STREAMED_ROWS`] rows), the x-factor pairs' correlations and their kernel pass, the y-factor
/// pairs' correlations, each counted twice for the copies made on the way, and the factors'
/// spectra (complex, of the padded length). Measured peaks of the whole process, whose base is
/// 6 MB: `modes` at `modes = 50` (4356 × 4356 cells) 45 MB, 39 MB above the base, against
/// 41 MB estimated here; `modes --coupled` at 20 (1716 × 1716, whole) 27 MB, 21 MB above the
/// base, against 22 MB.
pub fn memory_estimate_bytes(modes: &[Mode], whole: bool) -> f64 {
    let (nx, ny) = cells_for(modes);
    let distinct = distinct_count;
    let (xs, ys) = (
        distinct(modes.iter().map(|m| m.m).collect()),
        distinct(modes.iter().map(|m| m.n).collect()),
    );
    let pairs = |k: f64| if whole { k * (k + 1.0) / 2.0 } else { k };
    let kernel = if nx * ny <= KEPT_QUADRANT_CELLS {
        (nx * ny) as f64
    } else {
        (STREAMED_ROWS * ny) as f64
    };
    let padded = |n: usize| (2 * n).next_power_of_two() as f64;
    16.0 * (kernel + pairs(xs) * (nx + ny) as f64 + pairs(ys) * ny as f64)
        + 16.0 * (xs * padded(nx) + ys * padded(ny))
}

/// The finest grid for a mode set: [`CELLS_PER_HALF_WAVE`] cells per half-wave of the highest
/// mode number in each direction, at least [`MIN_CELLS`], a multiple of 4 (the coarser grids
/// halve it twice).
pub fn cells_for(modes: &[Mode]) -> (usize, usize) {
    let pick = |top: u32| {
        (CELLS_PER_HALF_WAVE * top as usize)
            .max(MIN_CELLS)
            .next_multiple_of(4)
    };
    (
        pick(modes.iter().map(|m| m.m).max().unwrap_or(1)),
        pick(modes.iter().map(|m| m.n).max().unwrap_or(1)),
    )
}

/// The areal modal added mass of `modes` on the plate of `basis`, Richardson-extrapolated from
/// the grids `cells` and `cells / 2`; a third grid, `cells / 4`, gives a second, coarser
/// extrapolation whose difference from the first is the error estimate (`cells` must be
/// divisible by 4).
pub fn modal_added_mass_on(
    fluid: &Fluid,
    basis: &Basis,
    modes: &[Mode],
    cells: (usize, usize),
) -> ModalAddedMass {
    let (nx, ny) = cells;
    assert!(
        nx % 4 == 0 && ny % 4 == 0,
        "cells {cells:?} must be divisible by 4"
    );
    let fine = matrix_on_grid(fluid, basis, modes, nx, ny);
    let half = matrix_on_grid(fluid, basis, modes, nx / 2, ny / 2);
    let quarter = matrix_on_grid(fluid, basis, modes, nx / 4, ny / 4);
    let extrapolated = (&fine * 4.0 - &half) / 3.0;
    let coarser = (&half * 4.0 - &quarter) / 3.0;
    let norm = basis.length_x_m * basis.length_y_m * 0.25;
    let estimated_rel_error = (0..modes.len())
        .map(|k| ((coarser[(k, k)] - extrapolated[(k, k)]) / extrapolated[(k, k)]).abs())
        .fold(0.0, f64::max)
        / (EXTRAPOLATED_ERROR_RATIO - 1.0);
    ModalAddedMass {
        modes: modes.to_vec(),
        areal_kg_per_m2: extrapolated / norm,
        estimated_rel_error,
        cells,
    }
}

/// The exact areal added mass \[kg/m²\] of a rigid rectangular piston a × b in an infinite rigid
/// baffle (uniform normal velocity, incompressible), in closed form:
///
/// ```text
/// ∫∫∫∫ dA dA′/|x − x′| = (2/3)(a³ + b³ − d³) + 2ab[a ln((b + d)/a) + b ln((a + d)/b)],  d = √(a² + b²)
/// Mf = ρw/(2π) · that / (ab)
/// ```
/// For a = b this is (4/3)[(1 − √2) + 3 ln(1 + √2)]/(2π)·ρw·a = 0.473201·ρw·a.
pub fn piston_added_mass_kg_per_m2(fluid: &Fluid, length_x_m: f64, length_y_m: f64) -> f64 {
    let (a, b) = (length_x_m, length_y_m);
    let d = a.hypot(b);
    let integral = 2.0 / 3.0 * (a.powi(3) + b.powi(3) - d.powi(3))
        + 2.0 * a * b * (a * ((b + d) / a).ln() + b * ((a + d) / b).ln());
    fluid.density_kg_per_m3 * integral / (2.0 * PI) / (a * b)
}

/// The areal modal added mass of `modes` on the grid [`cells_for`] chooses.
///
/// It depends on the fluid, the plate's size and support and the modes only, and the last
/// [`KEPT_MATRICES`] are kept for the process: the cases that share a plate size (Table 3's steel
/// and CFRP plates of each a/h, `daa1_accuracy`'s two 0.1 m plates) compute it once.
pub fn modal_added_mass(fluid: &Fluid, basis: &Basis, modes: &[Mode]) -> ModalAddedMass {
    type Key = (Fluid, Basis, Vec<Mode>);
    static KEPT: Recent<Key, ModalAddedMass> = Recent::new(KEPT_MATRICES);
    KEPT.get_or_compute((*fluid, *basis, modes.to_vec()), || {
        modal_added_mass_on(fluid, basis, modes, cells_for(modes))
    })
}

/// How many modal added-mass matrices [`modal_added_mass`] keeps (each N² values: 166 kB for
/// the paper's 144 modes).
pub const KEPT_MATRICES: usize = 8;

#[cfg(test)]
mod tests;
