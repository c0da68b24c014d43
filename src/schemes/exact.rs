//! Exact exponential integrator: per mode, the linear system of [`crate::daa1`] augmented with the
//! incident-pressure state q = Pi (q̇ = s·q, s = −1/τ for the exponential wave, 0 for the step)
//! is z = (W, V, p, q), ż = M z, so z(t + Δt) = e^{MΔt} z(t) exactly, at any step size:
//!
//! ```text
//!     | 0      1   0                 0            |
//! M = | −ω²    0   1/ms              c/ms         |
//!     | ρcω²   0   −(Df + ρc/ms)     c(s − ρc/ms) |
//!     | 0      0   0                 s            |
//! ```
//! e^{MΔt} is computed once per mode (nalgebra's Padé scaling-and-squaring); the step is then a
//! 3×3 matrix–vector product plus the forcing column times Pi(t_n).

use super::ModalStates;
use crate::daa1::{ModalSystem, ModeCoefficients};
use nalgebra::Matrix4;

/// The augmented system matrix M of one mode.
pub fn augmented_matrix(
    m: &ModeCoefficients,
    areal_mass: f64,
    impedance: f64,
    exponent_per_s: f64,
) -> Matrix4<f64> {
    let inv_ms = 1.0 / areal_mass;
    let c = m.load_coefficient;
    let w2 = m.omega_sq_per_s2;
    Matrix4::new(
        0.0,
        1.0,
        0.0,
        0.0,
        -w2,
        0.0,
        inv_ms,
        c * inv_ms,
        impedance * w2,
        0.0,
        -(m.decay_rate_per_s + impedance * inv_ms),
        c * (exponent_per_s - impedance * inv_ms),
        0.0,
        0.0,
        0.0,
        exponent_per_s,
    )
}

#[derive(Debug, Clone)]
pub struct Exact {
    /// Row-major 3×4 blocks of e^{MΔt} (the q row is the scalar e^{sΔt}, not stored).
    phi: Vec<[f64; 12]>,
}

impl Exact {
    pub fn new(system: &ModalSystem, dt_s: f64) -> Exact {
        let s = system.wave.exponent_per_s();
        let phi = system
            .modes
            .iter()
            .map(|m| {
                let e = (augmented_matrix(
                    m,
                    system.areal_mass_kg_per_m2,
                    system.fluid.impedance_pa_s_per_m(),
                    s,
                ) * dt_s)
                    .exp();
                let mut b = [0.0; 12];
                for r in 0..3 {
                    for c in 0..4 {
                        b[4 * r + c] = e[(r, c)];
                    }
                }
                b
            })
            .collect();
        Exact { phi }
    }

    pub fn step(&mut self, system: &ModalSystem, st: &mut ModalStates, t_n_s: f64) {
        let q = system.wave.pressure_pa(t_n_s);
        for (k, e) in self.phi.iter().enumerate() {
            let (w, v, p) = (st.w_m[k], st.v_m_per_s[k], st.p_pa[k]);
            st.w_m[k] = e[0] * w + e[1] * v + e[2] * p + e[3] * q;
            st.v_m_per_s[k] = e[4] * w + e[5] * v + e[6] * p + e[7] * q;
            st.p_pa[k] = e[8] * w + e[9] * v + e[10] * p + e[11] * q;
        }
    }
}
