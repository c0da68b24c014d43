//! The plate's modal basis: the one place that knows the boundary condition. Every model that
//! works mode by mode — the Navier stiffness, the added mass, the coupled DAA1 system, the
//! two-step approach, ply stresses — takes its shape functions and modal factors from here, so a
//! new boundary condition is one more [`Support`] variant and its factors in this module.
//!
//! Simply supported (Navier), Sec. 2.2, Eqs. (17), (22)–(24), (27):
//! ```text
//! ψ_mn(x, y) = sin(mπx/a) sin(nπy/b),  m, n = 1, 3, 5, … (bi-symmetric)         (17a), (20)
//! ∫∫ ψ_mn ψ_rs dA = Af/4 δ                                                       (22)
//! c_mn = ∫∫ ψ_mn dA / ∫∫ ψ_mn² dA = 16/(mnπ²)   (projection of a uniform load)   (23), (24)
//! A_mn² = 64/(m²n²π⁴)                             (Greenspon's modal term)        (27)
//! ```
//!
//! # What a basis answers
//! The consumers read a basis only through these methods, and no consumer evaluates a sine of
//! its own (the membrane of [`crate::model::membrane`] and the retarded kernels of
//! [`crate::model::fluid::retarded_plate`] are sine series by construction and ask
//! [`Basis::is_sine_series`] first):
//! - the shape and its bending fields at a point: [`Basis::shape`], [`Basis::curvatures_at`],
//!   [`Basis::bending_rows`] (the curvatures and their first derivatives on a grid, for the
//!   stress field and its equilibrium shear);
//! - the modal factors: [`Basis::norm_fraction`] (mass and strain energy),
//!   [`Basis::uniform_load_coefficient`] (the load projection), and Greenspon's term where the
//!   support has one ([`Basis::greenspon_modal_term_sq`]);
//! - the separable factors the exact added mass integrates: every shape is X(x)·Y(y), sampled at
//!   cell centres by [`Basis::axis_factor_at_cell_centres`] (`crate::model::fluid::rayleigh`).
//!
//! The plate's stiffness per mode (the Navier matrix, Eqs. (A2)–(A7)) and the rotations per unit
//! deflection it condenses ([`crate::model::plate::Plate::rotations_per_deflection`]) are
//! dispatched on the same [`Support`] by [`crate::model::plate::Plate`].
//!
//! A basis whose modes couple in the stiffness (Ritz functions for clamped edges) keeps this
//! contract by solving its in-air eigenproblem first: its modes are then orthogonal in mass and
//! stiffness, each a sum of separable products, so the per-mode factors stay scalars and the
//! separable factors become the products' with the eigenvectors as weights.

use std::f64::consts::PI;

/// Boundary condition of the plate's edges.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Support {
    /// Simply supported on all four edges: the Navier solution of the paper (Sec. 2.2).
    #[default]
    SimplySupported,
}

/// One bi-symmetric mode (m, n), both odd.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Mode {
    pub m: u32,
    pub n: u32,
}

/// The odd modes m, n = 1, 3, …, 2M − 1 (M × M of them), m varying slowest.
pub fn odd_modes(per_direction: u32) -> Vec<Mode> {
    let odd = |k: u32| 2 * k + 1;
    (0..per_direction)
        .flat_map(|i| {
            (0..per_direction).map(move |j| Mode {
                m: odd(i),
                n: odd(j),
            })
        })
        .collect()
}

/// The modal basis of an a × b plate with a given support.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Basis {
    pub support: Support,
    pub length_x_m: f64,
    pub length_y_m: f64,
}

/// One direction of the plate.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Direction {
    X,
    Y,
}

/// The FSDT rotation amplitudes of a mode per unit deflection amplitude, (Ψx, Ψy) = (rx, ry)·W
/// \[1/m\] (Eq. (A1) condensed, [`crate::model::plate::Plate::rotations_per_deflection`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RotationsPerDeflection {
    pub x_per_m: f64,
    pub y_per_m: f64,
}

/// Rows of [`Basis::bending_rows`] per grid point: κx, κy, κxy, their x derivatives, their y
/// derivatives.
pub const BENDING_ROWS: usize = 9;

impl Basis {
    /// The simply-supported basis of an a × b plate.
    pub fn simply_supported(length_x_m: f64, length_y_m: f64) -> Basis {
        Basis {
            support: Support::SimplySupported,
            length_x_m,
            length_y_m,
        }
    }

    /// The modes of `per_direction` terms per direction, in the order of every modal vector
    /// (the bi-symmetric odd modes, [`odd_modes`], for the sine series).
    pub fn modes(&self, per_direction: u32) -> Vec<Mode> {
        match self.support {
            Support::SimplySupported => odd_modes(per_direction),
        }
    }

    /// The wavenumbers (α, β) = (mπ/a, nπ/b) \[1/m\] of a mode.
    pub fn wavenumbers(&self, mode: Mode) -> (f64, f64) {
        match self.support {
            Support::SimplySupported => (
                mode.m as f64 * PI / self.length_x_m,
                mode.n as f64 * PI / self.length_y_m,
            ),
        }
    }

    /// ψ_mn(x, y), Eq. (17a) (printed with mπy/b, read as nπy/b as in Eq. (20)).
    pub fn shape(&self, mode: Mode, x_m: f64, y_m: f64) -> f64 {
        match self.support {
            Support::SimplySupported => {
                (mode.m as f64 * PI * x_m / self.length_x_m).sin()
                    * (mode.n as f64 * PI * y_m / self.length_y_m).sin()
            }
        }
    }

    /// Whether the shapes are the sine series of the Navier solution (the membrane and the
    /// retarded kernels are built on it and refuse any other basis).
    pub fn is_sine_series(&self) -> bool {
        match self.support {
            Support::SimplySupported => true,
        }
    }

    /// The bending curvatures (κx, κy, κxy) = (ψx,x, ψy,y, ψx,y + ψy,x) \[1/m²\] of a mode per
    /// unit deflection amplitude at a point, its rotation fields ψx = Ψx cos(αx) sin(βy),
    /// ψy = Ψy sin(αx) cos(βy) of amplitudes `rotations` per unit W.
    pub fn curvatures_at(
        &self,
        mode: Mode,
        rotations: RotationsPerDeflection,
        x_m: f64,
        y_m: f64,
    ) -> [f64; 3] {
        match self.support {
            Support::SimplySupported => {
                let (alpha, beta) = self.wavenumbers(mode);
                let (rx, ry) = (rotations.x_per_m, rotations.y_per_m);
                let ss = (alpha * x_m).sin() * (beta * y_m).sin();
                let cc = (alpha * x_m).cos() * (beta * y_m).cos();
                [
                    -alpha * rx * ss,
                    -beta * ry * ss,
                    (beta * rx + alpha * ry) * cc,
                ]
            }
        }
    }

    /// The curvatures of [`Basis::curvatures_at`] and their derivatives on the grid `xs_m` ×
    /// `ys_m`, for the modes with their `rotations`: point by point (x slowest), then the
    /// [`BENDING_ROWS`] rows (κx, κy, κxy; ∂/∂x of the three; ∂/∂y of the three), then one
    /// value per mode. The trigonometric factors of each direction are evaluated once per
    /// coordinate and mode.
    pub fn bending_rows(
        &self,
        modes: &[Mode],
        rotations: &[RotationsPerDeflection],
        xs_m: &[f64],
        ys_m: &[f64],
    ) -> Vec<f64> {
        match self.support {
            Support::SimplySupported => sine_bending_rows(self, modes, rotations, xs_m, ys_m),
        }
    }

    /// The 1D factor X_m (`Direction::X`) or Y_n of mode number `number`, sampled at the centres
    /// of `cells` equal cells across the plate (every shape is X(x)·Y(y)).
    pub fn axis_factor_at_cell_centres(
        &self,
        _direction: Direction,
        number: u32,
        cells: usize,
    ) -> Vec<f64> {
        match self.support {
            Support::SimplySupported => (0..cells)
                .map(|k| (number as f64 * PI * (k as f64 + 0.5) / cells as f64).sin())
                .collect(),
        }
    }

    /// c_mn: the modal amplitude of a uniform unit pressure, ∫ψ dA / ∫ψ² dA, Eqs. (23)–(24).
    pub fn uniform_load_coefficient(&self, mode: Mode) -> f64 {
        match self.support {
            Support::SimplySupported => 16.0 / (mode.m as f64 * mode.n as f64 * PI * PI),
        }
    }

    /// ∫ψ² dA / Af, Eq. (22): the modal mass (and strain-energy) factor.
    pub fn norm_fraction(&self, _mode: Mode) -> f64 {
        match self.support {
            Support::SimplySupported => 0.25,
        }
    }

    /// Greenspon's modal term squared, A_mn² of Eq. (27); zero for the even modes (Sec. 2.2).
    pub fn greenspon_modal_term_sq(&self, mode: Mode) -> f64 {
        match self.support {
            Support::SimplySupported => {
                if mode.m.is_multiple_of(2) || mode.n.is_multiple_of(2) {
                    return 0.0;
                }
                let (mf, nf) = (mode.m as f64, mode.n as f64);
                64.0 / (mf * mf * nf * nf * PI.powi(4))
            }
        }
    }
}

/// [`Basis::bending_rows`] of the sine series: ψx = rx W cos(αx) sin(βy),
/// ψy = ry W sin(αx) cos(βy), w = W sin sin.
fn sine_bending_rows(
    basis: &Basis,
    modes: &[Mode],
    rotations: &[RotationsPerDeflection],
    xs_m: &[f64],
    ys_m: &[f64],
) -> Vec<f64> {
    let n = modes.len();
    let wavenumbers: Vec<(f64, f64)> = modes.iter().map(|&m| basis.wavenumbers(m)).collect();
    // sin and cos of every mode's αx at every grid x (and βy at every grid y), once.
    let tables = |lengths: &[f64], wavenumber: &dyn Fn(usize) -> f64| -> Vec<Vec<(f64, f64)>> {
        lengths
            .iter()
            .map(|&x| (0..n).map(|k| (wavenumber(k) * x).sin_cos()).collect())
            .collect()
    };
    let x_tables = tables(xs_m, &|k| wavenumbers[k].0);
    let y_tables = tables(ys_m, &|k| wavenumbers[k].1);
    let mut weights = Vec::with_capacity(xs_m.len() * ys_m.len() * BENDING_ROWS * n);
    for x_table in &x_tables {
        for y_table in &y_tables {
            let mut rows = vec![vec![0.0; n]; BENDING_ROWS];
            for k in 0..n {
                let (alpha, beta) = wavenumbers[k];
                let (rx, ry) = (rotations[k].x_per_m, rotations[k].y_per_m);
                let (sx, cx) = x_table[k];
                let (sy, cy) = y_table[k];
                // κx, κy, κxy, then their x and y derivatives.
                let twist = beta * rx + alpha * ry;
                rows[0][k] = -alpha * rx * sx * sy;
                rows[1][k] = -beta * ry * sx * sy;
                rows[2][k] = twist * cx * cy;
                rows[3][k] = -alpha * alpha * rx * cx * sy;
                rows[4][k] = -alpha * beta * ry * cx * sy;
                rows[5][k] = -alpha * twist * sx * cy;
                rows[6][k] = -alpha * beta * rx * sx * cy;
                rows[7][k] = -beta * beta * ry * sx * cy;
                rows[8][k] = -beta * twist * cx * sy;
            }
            for row in rows {
                weights.extend(row);
            }
        }
    }
    weights
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn odd_modes_enumerate_table3_order() {
        let m: Vec<(u32, u32)> = odd_modes(2).iter().map(|k| (k.m, k.n)).collect();
        assert_eq!(m, vec![(1, 1), (1, 3), (3, 1), (3, 3)]);
        assert_eq!(odd_modes(12).len(), 144);
    }

    #[test]
    fn load_coefficient_is_the_projection_of_a_uniform_pressure() {
        // ∫ψ dA / ∫ψ² dA by the midpoint rule on a 400 × 400 grid (second order: ~3e-5 here).
        let b = Basis {
            support: Support::SimplySupported,
            length_x_m: 0.3,
            length_y_m: 0.2,
        };
        let mode = Mode { m: 3, n: 1 };
        let n = 400;
        let (mut s1, mut s2) = (0.0, 0.0);
        for i in 0..n {
            for j in 0..n {
                let x = (i as f64 + 0.5) / n as f64 * 0.3;
                let y = (j as f64 + 0.5) / n as f64 * 0.2;
                let p = b.shape(mode, x, y);
                s1 += p;
                s2 += p * p;
            }
        }
        crate::assert_rel!(s1 / s2, b.uniform_load_coefficient(mode), 1e-4);
        crate::assert_rel!(s2 / (n * n) as f64, b.norm_fraction(mode), 1e-9);
    }
}
