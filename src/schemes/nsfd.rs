//! The paper's nonstandard finite-difference scheme, implemented exactly as printed:
//! Eq. (15) / (25a)–(25b) for W, V with the forcing held at step i, Eq. (25c) for the
//! acceleration and Eq. (16) / (25d) for the scattered pressure.
//!
//! ```text
//! g^i      = (c·Pi^i + p^i)/ms                                   (= 4F^i/(Af ms))
//! W^{i+1}  = W^i cos(ωΔt) + V^i sin(ωΔt)/ω + g^i (1 − cos(ωΔt))/ω²            (25a)
//! V^{i+1}  = −W^i ω sin(ωΔt) + V^i cos(ωΔt) + g^i sin(ωΔt)/ω                  (25b)
//! V̇^{i+1} = −ω² W^i + g^i                                                     (25c)
//! p^{i+1}  = p^i e^{−DfΔt} + (1 − e^{−DfΔt})/Df · (−ρc V̇^i + c·Ṗi^i)          (25d)
//! ```
//! As printed, (25c) labels with i+1 the acceleration evaluated from step-i quantities, and (25d)
//! uses V̇^i — so the pressure update lags the structure by one step, with V̇^0 = 2c·P0/ms.
//! Each update is exact for its own equation with the other variable frozen over the step
//! (exponential integration of a zero-order hold): the scheme is exact only for B = 0 (Eq. (10)),
//! and first-order accurate for the coupled, forced system; the verification tests measure the
//! order. The paper's "ensures the exactness" therefore means exactness of each sub-update, not of
//! the coupled solution.

use super::{Incident, ModalStates, one_minus_exp_over, sinc};
use crate::daa1::ModalSystem;

/// Precomputed per-mode NSFD coefficients and the lagged acceleration V̇^i.
#[derive(Debug, Clone)]
pub struct Nsfd {
    dt_s: f64,
    cos: Vec<f64>,
    sin_over_omega: Vec<f64>,
    one_minus_cos_over_omega_sq: Vec<f64>,
    omega_sq: Vec<f64>,
    load: Vec<f64>,
    decay: Vec<f64>,
    decay_gain: Vec<f64>,
    accel_lagged: Vec<f64>,
}

impl Nsfd {
    pub fn new(system: &ModalSystem, dt_s: f64) -> Nsfd {
        let ms = system.areal_mass_kg_per_m2;
        let p0 = system.wave.peak_pressure_pa();
        let mut s = Nsfd {
            dt_s,
            cos: Vec::new(),
            sin_over_omega: Vec::new(),
            one_minus_cos_over_omega_sq: Vec::new(),
            omega_sq: Vec::new(),
            load: Vec::new(),
            decay: Vec::new(),
            decay_gain: Vec::new(),
            accel_lagged: Vec::new(),
        };
        for m in &system.modes {
            let omega = m.omega_sq_per_s2.sqrt();
            let x = omega * dt_s;
            s.cos.push(x.cos());
            s.sin_over_omega.push(dt_s * sinc(x));
            // (1 − cos x)/ω² = (Δt²/2)·sinc²(x/2), accurate for small x.
            s.one_minus_cos_over_omega_sq
                .push(0.5 * dt_s * dt_s * sinc(x / 2.0).powi(2));
            s.omega_sq.push(m.omega_sq_per_s2);
            s.load.push(m.load_coefficient);
            let y = m.decay_rate_per_s * dt_s;
            s.decay.push((-y).exp());
            s.decay_gain.push(dt_s * one_minus_exp_over(y));
            // Initial condition V̇(0) = 2c·P0/ms.
            s.accel_lagged.push(2.0 * m.load_coefficient * p0 / ms);
        }
        s
    }

    pub fn step(&mut self, system: &ModalSystem, st: &mut ModalStates, t_n_s: f64) {
        let inc = Incident::at(system, t_n_s);
        let inv_ms = 1.0 / system.areal_mass_kg_per_m2;
        let rho_c = system.fluid.impedance_pa_s_per_m();
        let _ = self.dt_s;
        let (pi, dpi) = (inc.pressure_pa, inc.rate_pa_per_s);
        // Zipped slices: no bounds checks, so the loop vectorizes across modes.
        let coefficients = self
            .cos
            .iter()
            .zip(&self.sin_over_omega)
            .zip(&self.one_minus_cos_over_omega_sq)
            .zip(&self.omega_sq)
            .zip(&self.load)
            .zip(&self.decay)
            .zip(&self.decay_gain);
        let state = st
            .w_m
            .iter_mut()
            .zip(st.v_m_per_s.iter_mut())
            .zip(st.p_pa.iter_mut())
            .zip(self.accel_lagged.iter_mut());
        for (((((((cos, so), omc), w2), c), e), gain), (((w, v), p), a_lag)) in
            coefficients.zip(state)
        {
            let (w0, v0, p0) = (*w, *v, *p);
            let g = (c * pi + p0) * inv_ms;
            *w = w0 * cos + v0 * so + g * omc;
            *v = -w0 * w2 * so + v0 * cos + g * so;
            let accel_next = -w2 * w0 + g;
            *p = p0 * e + gain * (-rho_c * *a_lag + c * dpi);
            *a_lag = accel_next;
        }
    }
}
