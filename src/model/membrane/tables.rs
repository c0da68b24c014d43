//! The membrane forces' synthesis tables at any points of the plate (the stresses' grid, the
//! slope bound), and their use by [`VonKarman::forces_at`].

use super::{MembraneForces, VonKarman};
use nalgebra::DMatrix;
use std::f64::consts::PI;

/// The membrane's synthesis from the Airy coefficients F (even p × even q) at a set of points
/// (x_i) × (y_j): Nx = \[cos\]ₓ·F·\[−q² cos\]_y, Ny = \[−p² cos\]ₓ·F·\[cos\]_y,
/// Nxy = \[−p sin\]ₓ·F·\[q sin\]_y (wavenumbers pπ/a, qπ/b), plus the uniform (Nx0, Ny0).
#[derive(Debug, Clone)]
pub struct ForceTables {
    cos_px: DMatrix<f64>,
    cos_px_p2: DMatrix<f64>,
    sin_px_p: DMatrix<f64>,
    cos_qy: DMatrix<f64>,
    cos_qy_q2: DMatrix<f64>,
    sin_qy_q: DMatrix<f64>,
}

impl ForceTables {
    /// The tables of a plate a × b whose modes reach (m_max, n_max), at `xs` × `ys` \[m\].
    pub(super) fn new(
        (a, b): (f64, f64),
        (m_max, n_max): (usize, usize),
        xs: &[f64],
        ys: &[f64],
    ) -> Self {
        let px: Vec<f64> = (0..=m_max).map(|p| (2 * p) as f64 * PI / a).collect();
        let qy: Vec<f64> = (0..=n_max).map(|q| (2 * q) as f64 * PI / b).collect();
        // (points × wavenumbers) for x, (wavenumbers × points) for y.
        let x_table = |f: fn(f64) -> f64, factor: &dyn Fn(f64) -> f64| {
            DMatrix::from_fn(xs.len(), px.len(), |i, r| factor(px[r]) * f(px[r] * xs[i]))
        };
        let y_table = |f: fn(f64) -> f64, factor: &dyn Fn(f64) -> f64| {
            DMatrix::from_fn(qy.len(), ys.len(), |s, j| factor(qy[s]) * f(qy[s] * ys[j]))
        };
        ForceTables {
            cos_px: x_table(f64::cos, &|_| 1.0),
            cos_px_p2: x_table(f64::cos, &|p| -p * p),
            sin_px_p: x_table(f64::sin, &|p| -p),
            cos_qy: y_table(f64::cos, &|_| 1.0),
            cos_qy_q2: y_table(f64::cos, &|q| -q * q),
            sin_qy_q: y_table(f64::sin, &|q| q),
        }
    }

    pub(super) fn forces(&self, f: &DMatrix<f64>, uniform: (f64, f64)) -> MembraneForces {
        let (points_x, points_y) = (self.cos_px.nrows(), self.cos_qy.ncols());
        let grid = || DMatrix::zeros(points_x, points_y);
        let mut out = MembraneForces {
            nx_n_per_m: grid(),
            ny_n_per_m: grid(),
            nxy_n_per_m: grid(),
            uniform_n_per_m: uniform,
        };
        self.forces_into(
            f,
            uniform,
            &mut DMatrix::zeros(f.nrows(), points_y),
            &mut out,
        );
        out
    }

    /// [`ForceTables::forces`] into `out`, with `f_by_y` a buffer of (even p × points y).
    pub(super) fn forces_into(
        &self,
        f: &DMatrix<f64>,
        (nx0, ny0): (f64, f64),
        f_by_y: &mut DMatrix<f64>,
        out: &mut MembraneForces,
    ) {
        for (x_table, y_table, field) in [
            (&self.cos_px, &self.cos_qy_q2, &mut out.nx_n_per_m),
            (&self.cos_px_p2, &self.cos_qy, &mut out.ny_n_per_m),
            (&self.sin_px_p, &self.sin_qy_q, &mut out.nxy_n_per_m),
        ] {
            f_by_y.gemm(1.0, f, y_table, 0.0);
            field.gemm(1.0, x_table, f_by_y, 0.0);
        }
        out.nx_n_per_m.add_scalar_mut(nx0);
        out.ny_n_per_m.add_scalar_mut(ny0);
        out.uniform_n_per_m = (nx0, ny0);
    }
}

impl VonKarman {
    /// The synthesis tables of the membrane forces at the points `xs` × `ys` \[m\] (any points
    /// of the plate, not only the grid's), for [`VonKarman::forces_at`].
    pub fn force_tables(&self, xs_m: &[f64], ys_m: &[f64]) -> ForceTables {
        let m_max = self.mx.last().copied().unwrap_or(1) as usize;
        let n_max = self.ny.last().copied().unwrap_or(1) as usize;
        ForceTables::new(
            (self.length_x_m, self.length_y_m),
            (m_max, n_max),
            xs_m,
            ys_m,
        )
    }

    /// The membrane forces of the displacement `w_m` at the points of `tables`, (x × y)
    /// matrices: the same Airy series as on the grid, summed at those points.
    pub fn forces_at(&self, tables: &ForceTables, w_m: &[f64]) -> MembraneForces {
        let c = self.curvatures(w_m);
        let (f, uniform) = self.airy(&c, &c, w_m, w_m);
        tables.forces(&f, uniform)
    }
}
