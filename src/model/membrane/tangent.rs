//! The membrane's tangent ∂g/∂W (Newton's method of the static solve, the stability bound of
//! the splitting), its slope bounds and its energy.

use super::{Curvatures, MembraneForces, VonKarman};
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
    /// `w_m` (the rotation of the moderate-rotation bound [`MODERATE_ROTATION_LIMIT_RAD`]).
    pub fn largest_slope_rad(&self, w_m: &[f64]) -> f64 {
        let c = self.amplitude_matrix(w_m);
        let wx = &self.cos_x_a * (&c * &self.sin_y);
        let wy = &self.sin_x * (&c * &self.cos_y_b);
        wx.iter()
            .zip(wy.iter())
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
