//! The cell integrals of the 1/r kernel: exact over a cell (the corner formula) near the
//! diagonal, the cell-average Taylor series far from it, a quadrant of them kept per grid.

use crate::model::recent::Recent;
use nalgebra::DMatrix;
use std::sync::Arc;

/// ∫∫ dx dy / r over [x1, x2] × [y1, y2] (no corner on a negative axis: the cells are offset by
/// half a cell).
pub(super) fn antiderivative(x: f64, y: f64) -> f64 {
    // The corners lie within a few thousand cells of the origin: x² + y² cannot overflow.
    let r = (x * x + y * y).sqrt();
    x * (y + r).ln() + y * (x + r).ln()
}

/// Kernel quadrants of at most this many cells are kept for the process (8 bytes a cell: the
/// 1012 × 1012 grid of the paper's 144-mode plates is 8 MB); larger ones are streamed through
/// the kernel pass ([`kernel_pass`]) and never held whole.
pub(super) const KEPT_QUADRANT_CELLS: usize = 1 << 21;

/// K(d, e) = ∫∫ 1/r over the cell whose centre is (d·hx, e·hy) from the field point, d, e ≥ 0,
/// row-major (d·ny + e), divided by hy: the integral scales with the cell (K(λhx, λhy) =
/// λ·K(hx, hy)), so one quadrant serves every plate of the same cell counts and aspect
/// (Table 3's plates of both a/h), and the last few are kept.
pub(super) fn unit_kernel_quadrant(nx: usize, ny: usize, hx: f64, hy: f64) -> Arc<Vec<f64>> {
    let aspect = hx / hy;
    let compute = || Arc::new(kernel_quadrant(nx, ny, aspect, 1.0));
    static KEPT: Recent<(usize, usize, u64), Arc<Vec<f64>>> = Recent::new(3);
    KEPT.get_or_compute((nx, ny, aspect.to_bits()), compute)
}

/// Cells closer than this many of the larger cell side to the field point take the exact
/// corner formula; farther ones the far-field series [`far_cell_integral`]. At this distance the
/// series' first omitted (8th-order) term is below 4e-16 of the value, while the corner
/// formula's four-term difference of antiderivatives of size ~R·ln R loses digits to
/// cancellation (about 1e-13 of the value here, 1e-9 at 4000 cells).
pub(super) const NEAR_FIELD_CELLS: f64 = 32.0;

/// K(d, e) for cells hx × hy, row-major (d·ny + e) \[m\]: near cells (centre within
/// [`NEAR_FIELD_CELLS`] of the larger side) by the corner formula F(d+½, e+½) − F(d−½, e+½) −
/// F(d+½, e−½) + F(d−½, e−½) with F the antiderivative, exact including the singular self-cell;
/// the others by the far-field series. The near cells are the bits of the corner-grid formula
/// this function used everywhere before (`tests`: it lost up to 1e-10 of the value to
/// cancellation 150 cells out).
pub(super) fn kernel_quadrant(nx: usize, ny: usize, hx: f64, hy: f64) -> Vec<f64> {
    let mut k = vec![0.0; nx * ny];
    kernel_rows(0, ny, hx, hy, &mut k);
    k
}

/// Rows d0, d0 + 1, … of [`kernel_quadrant`] (as many as `rows` holds, ny values each).
pub(super) fn kernel_rows(d0: usize, ny: usize, hx: f64, hy: f64, rows: &mut [f64]) {
    let corner = |i: usize, j: usize| antiderivative((i as f64 - 0.5) * hx, (j as f64 - 0.5) * hy);
    let near = NEAR_FIELD_CELLS * hx.max(hy);
    for (d, row) in rows
        .chunks_exact_mut(ny)
        .enumerate()
        .map(|(i, row)| (d0 + i, row))
    {
        let x = d as f64 * hx;
        // Cells e below `near_end` of this row lie within the near field.
        let near_end = if x >= near {
            0
        } else {
            (((near * near - x * x).sqrt() / hy).ceil() as usize).min(ny)
        };
        let (near_cells, far_cells) = row.split_at_mut(near_end);
        for (e, cell) in near_cells.iter_mut().enumerate() {
            *cell = corner(d + 1, e + 1) - corner(d, e + 1) - corner(d + 1, e) + corner(d, e);
        }
        for (e, cell) in far_cells.iter_mut().enumerate() {
            *cell = far_cell_integral(x, (near_end + e) as f64 * hy, hx, hy);
        }
    }
}

/// Rows of the kernel per block when a quadrant too large to keep is streamed through the
/// kernel pass (64 rows of the 4356-cell grid of the 50-mode plate: 2.2 MB).
pub(super) const STREAMED_ROWS: usize = 64;

/// Tᵀ = Kᵀ·Sᵀ (ny × pairs, column-major) for the unit quadrant K (nx × ny, row-major) of cells
/// of aspect hx/hy and the pairs' correlations S (nx × pairs, column-major). A quadrant of at
/// most [`KEPT_QUADRANT_CELLS`] is built whole and kept for the process; a larger one is never
/// held whole: blocks of [`STREAMED_ROWS`] rows are computed and multiplied in turn, so the
/// 50-mode plate's 4356² quadrant (152 MB) is held 2 MB at a time.
pub(super) fn kernel_pass(
    nx: usize,
    ny: usize,
    hx: f64,
    hy: f64,
    s_t: nalgebra::DMatrixView<f64>,
) -> DMatrix<f64> {
    if nx * ny <= KEPT_QUADRANT_CELLS {
        let kernel = unit_kernel_quadrant(nx, ny, hx, hy);
        return nalgebra::DMatrixView::from_slice(&kernel, ny, nx) * s_t;
    }
    streamed_kernel_pass(nx, ny, hx / hy, s_t)
}

/// [`kernel_pass`] of a quadrant computed in row blocks, never whole.
pub(super) fn streamed_kernel_pass(
    nx: usize,
    ny: usize,
    aspect: f64,
    s_t: nalgebra::DMatrixView<f64>,
) -> DMatrix<f64> {
    let mut product = DMatrix::zeros(ny, s_t.ncols());
    let mut block = vec![0.0; STREAMED_ROWS * ny];
    for d0 in (0..nx).step_by(STREAMED_ROWS) {
        let rows = STREAMED_ROWS.min(nx - d0);
        let block = &mut block[..rows * ny];
        kernel_rows(d0, ny, aspect, 1.0, block);
        let k_t = nalgebra::DMatrixView::from_slice(block, ny, rows);
        product.gemm(1.0, &k_t, &s_t.rows(d0, rows), 1.0);
    }
    product
}

/// ∫∫ 1/r over the hx × hy cell centred at (x, y), far from the origin: the cell area times the
/// cell average of 1/r, from its Taylor series about the centre (odd terms cancel),
///
/// ```text
/// ⟨f⟩ = Σ_{j,k even} ∂ˣʲ∂ʸᵏ f · (hx/2)ʲ (hy/2)ᵏ / (j! k! (j+1)(k+1)),   f = 1/R,
/// ∂ˣʲ∂ʸᵏ (1/R) = P_jk(x, y) / R^(2(j+k)+1)
/// ```
///
/// to 6th order in h/R (P_jk derived with sympy); the first omitted term is about
/// 4e-4·(h/R)⁸ of the value. Written symmetrically: swapping (x, hx) with (y, hy) gives the
/// same bits.
#[inline]
pub(super) fn far_cell_integral(x: f64, y: f64, hx: f64, hy: f64) -> f64 {
    let r2 = x * x + y * y;
    let inv_r2 = 1.0 / r2;
    let (u2, v2) = (x * x * inv_r2, y * y * inv_r2);
    let (a, b) = (hx * hx * inv_r2, hy * hy * inv_r2);
    let (u4, v4, uv) = (u2 * u2, v2 * v2, u2 * v2);
    let (u6, v6, u4v2, u2v4) = (u4 * u2, v4 * v2, u4 * v2, u2 * v4);
    let second = (a * (2.0 * u2 - v2) + b * (2.0 * v2 - u2)) * (1.0 / 24.0);
    let fourth = (a * a * (24.0 * u4 - 72.0 * uv + 9.0 * v4)
        + b * b * (24.0 * v4 - 72.0 * uv + 9.0 * u4))
        * (1.0 / 1920.0)
        + a * b * (81.0 * uv - 12.0 * (u4 + v4)) * (1.0 / 576.0);
    let sixth = (a * a * a * (720.0 * u6 - 5400.0 * u4v2 + 4050.0 * u2v4 - 225.0 * v6)
        + b * b * b * (720.0 * v6 - 5400.0 * u2v4 + 4050.0 * u4v2 - 225.0 * u6))
        * (1.0 / 322560.0)
        + (a * a * b * (-360.0 * u6 + 5220.0 * u4v2 - 4545.0 * u2v4 + 270.0 * v6)
            + b * b * a * (-360.0 * v6 + 5220.0 * u2v4 - 4545.0 * u4v2 + 270.0 * u6))
            * (1.0 / 46080.0);
    hx * hy * inv_r2.sqrt() * (1.0 + (second + (fourth + sixth)))
}

/// S(d) = Σ_k u(k + d)·v(k) + [d > 0] Σ_k u(k)·v(k + d): the correlation folded onto d ≥ 0,
/// summed directly (O(n²)); the oracle of [`Correlator`].
#[cfg(test)]
pub(super) fn folded_correlation(u: &[f64], v: &[f64]) -> Vec<f64> {
    let n = u.len();
    (0..n)
        .map(|d| {
            let forward: f64 = (0..n - d).map(|k| u[k + d] * v[k]).sum();
            let backward: f64 = if d > 0 {
                (0..n - d).map(|k| u[k] * v[k + d]).sum()
            } else {
                0.0
            };
            forward + backward
        })
        .collect()
}
