//! The membrane's tangent ∂g/∂W (Newton's method of the static solve, the stability bound of
//! the splitting), its slope bounds and its energy.

use super::{Curvatures, MembraneForces, VonKarman, Workspace};
use nalgebra::{DMatrix, DVector};

impl VonKarman {
    /// ∂g/∂W \[Pa/m\]: column l is 2·G(N(w, e_l), w) + G(N(w, w), e_l).
    pub fn tangent_pa_per_m(&self, w_m: &[f64]) -> DMatrix<f64> {
        let count = self.modes.len();
        let c = self.curvatures(w_m);
        let n = self.membrane_of(&c, &c, w_m, w_m);
        let mut t = DMatrix::zeros(count, count);
        let mut e = vec![0.0; count];
        for l in 0..count {
            e[l] = 1.0;
            t.set_column(l, &DVector::from_vec(self.tangent_applied(&c, &n, w_m, &e)));
            e[l] = 0.0;
        }
        t
    }

    /// ∂g/∂W·v \[Pa\]: the tangent applied to one vector (2·G(N(w, v), w) + G(N(w, w), v)),
    /// at the cost of about two force evaluations.
    pub fn tangent_times(&self, w_m: &[f64], v: &[f64]) -> Vec<f64> {
        let c = self.curvatures(w_m);
        let n = self.membrane_of(&c, &c, w_m, w_m);
        self.tangent_applied(&c, &n, w_m, v)
    }

    /// [`VonKarman::tangent_times`] into `out`, with the buffers of two workspaces (`at_w` for
    /// w's fields, `at_v` for v's and the mixed membrane): no allocation.
    pub fn tangent_times_into(
        &self,
        w_m: &[f64],
        v: &[f64],
        at_w: &mut Workspace,
        at_v: &mut Workspace,
        out: &mut [f64],
    ) {
        // w's curvatures and membrane N(w, w).
        self.curvatures_into(
            w_m,
            &mut at_w.amplitude,
            &mut at_w.modes_by_grid,
            &mut at_w.curvatures,
        );
        let uniform = self.airy_into(
            &at_w.curvatures,
            &at_w.curvatures,
            w_m,
            w_m,
            &mut at_w.transform,
        );
        self.grid.forces_into(
            &at_w.transform.airy,
            uniform,
            &mut at_w.transform.coefficients_by_grid,
            &mut at_w.forces,
        );
        // v's curvatures and the mixed membrane N(w, v).
        self.curvatures_into(
            v,
            &mut at_v.amplitude,
            &mut at_v.modes_by_grid,
            &mut at_v.curvatures,
        );
        let uniform = self.airy_into(
            &at_w.curvatures,
            &at_v.curvatures,
            w_m,
            v,
            &mut at_v.transform,
        );
        self.grid.forces_into(
            &at_v.transform.airy,
            uniform,
            &mut at_v.transform.coefficients_by_grid,
            &mut at_v.forces,
        );
        // 2·G(N(w, v), w) + G(N(w, w), v): the first into `out`, the second into at_w's modal
        // buffer's place, added.
        self.projected_into(
            &at_v.forces,
            &at_w.curvatures,
            &mut at_v.transform.integrand,
            &mut at_v.modes_by_grid,
            &mut at_v.modal,
            out,
        );
        let mut second = std::mem::take(&mut at_w.scratch_modes);
        second.resize(out.len(), 0.0);
        self.projected_into(
            &at_w.forces,
            &at_v.curvatures,
            &mut at_w.transform.integrand,
            &mut at_w.modes_by_grid,
            &mut at_w.modal,
            &mut second,
        );
        for (a, b) in out.iter_mut().zip(&second) {
            *a = 2.0 * *a + b;
        }
        at_w.scratch_modes = second;
    }

    /// 2·G(N(w, v), w) + G(N(w, w), v), given w's curvatures `c` and membrane `n`.
    fn tangent_applied(
        &self,
        c: &Curvatures,
        n: &MembraneForces,
        w_m: &[f64],
        v: &[f64],
    ) -> Vec<f64> {
        let cv = self.curvatures(v);
        let mixed = self.membrane_of(c, &cv, w_m, v);
        let first = self.projected(&mixed, c);
        let second = self.projected(n, &cv);
        first
            .iter()
            .zip(&second)
            .map(|(a, b)| 2.0 * a + b)
            .collect()
    }

    /// For each mode, the largest slope of its shape sin(αx) sin(βy) anywhere, max(α, β)
    /// \[rad/m\]: |∇φ|² = α² cos²(αx) sin²(βy) + β² sin²(αx) cos²(βy) ≤ max(α², β²). So
    /// Σ |W_k| max(α_k, β_k) bounds [`VonKarman::largest_slope_rad`] from above at the cost of
    /// one product a mode.
    pub fn slope_bounds_per_m(&self) -> Vec<f64> {
        self.modes
            .iter()
            .map(|k| self.alpha(k.m).max(self.beta(k.n)))
            .collect()
    }

    /// The largest slope |∇w| = √(w,x² + w,y²) over the grid \[rad\] of the displacement
    /// `w_m` (the rotation of the moderate-rotation bound [`super::MODERATE_ROTATION_LIMIT_RAD`]).
    pub fn largest_slope_rad(&self, w_m: &[f64]) -> f64 {
        self.largest_slope_into(w_m, &mut self.workspace())
    }

    /// [`VonKarman::largest_slope_rad`] with the buffers of `work` (its curvature fields hold
    /// w,x and w,y after): no allocation.
    pub fn largest_slope_into(&self, w_m: &[f64], work: &mut Workspace) -> f64 {
        let Workspace {
            amplitude,
            modes_by_grid,
            curvatures,
            ..
        } = work;
        self.amplitude_matrix_into(w_m, amplitude);
        modes_by_grid.gemm(1.0, amplitude, &self.sin_y, 0.0);
        curvatures.xx.gemm(1.0, &self.cos_x_a, modes_by_grid, 0.0);
        modes_by_grid.gemm(1.0, amplitude, &self.cos_y_b, 0.0);
        curvatures.yy.gemm(1.0, &self.sin_x, modes_by_grid, 0.0);
        curvatures
            .xx
            .iter()
            .zip(curvatures.yy.iter())
            .fold(0.0f64, |s, (a, b)| s.max(a.hypot(*b)))
    }

    /// The membrane's work in one step, in mode-steps (the unit of
    /// [`crate::simulate::MAX_MODE_STEPS`]): 3 per grid point evaluated and mode number, for
    /// its force evaluation, the slope and the stiffening checks. Measured (`cargo bench --
    /// membrane`, 2026-12-25): one evaluation takes 6.0 µs at 6 × 6 modes (13 × 13 points
    /// evaluated) and 15 µs at 12 × 12 (25 × 25), a whole step 9.7 µs and 27 µs, against the
    /// estimate's 6.1e3 and 4.5e4 mode-steps at about 1 ns each of the linear loops.
    pub fn work_mode_steps(&self) -> f64 {
        let (x, y) = self.grid_points();
        3.0 * (x * y * (self.mx.len() + self.ny.len())) as f64
    }

    /// U_m = ½ ∫∫ Nᵀ a N dA \[J\], the membrane strain energy of the displacement `w_m`.
    pub fn membrane_energy_j(&self, w_m: &[f64]) -> f64 {
        let n = self.membrane_forces(w_m);
        let c = &self.compliance;
        let mut sum = 0.0;
        for i in 0..self.weight_x.len() {
            for j in 0..self.weight_y.len() {
                let (x, y, s) = (
                    n.nx_n_per_m[(i, j)],
                    n.ny_n_per_m[(i, j)],
                    n.nxy_n_per_m[(i, j)],
                );
                sum += self.weight_x[i]
                    * self.weight_y[j]
                    * (c.a11_m_per_n * x * x
                        + 2.0 * c.a12_m_per_n * x * y
                        + c.a22_m_per_n * y * y
                        + c.a66_m_per_n * s * s);
            }
        }
        0.5 * sum * self.length_x_m * self.length_y_m / (self.kx * self.ky) as f64
    }
}
