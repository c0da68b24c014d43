//! Classical fourth-order Runge–Kutta on the first-order system of [`crate::daa1`] (W, V, p per
//! mode), with the forcing Pi, Ṗi evaluated at the stage times t, t + Δt/2, t + Δt. Four
//! right-hand-side evaluations per step — the "additional function evaluations" the paper says
//! NSFD avoids. Explicit: stable only for Δt·(Df + ρc/ms) ≲ 2.8 in every mode.

use super::{Incident, ModalStates};
use crate::daa1::{ModalSystem, ModeState};

#[derive(Debug, Clone)]
pub struct Rk4 {
    dt_s: f64,
}

impl Rk4 {
    pub fn new(_system: &ModalSystem, dt_s: f64) -> Rk4 {
        Rk4 { dt_s }
    }

    pub fn step(&mut self, system: &ModalSystem, st: &mut ModalStates, t_n_s: f64) {
        let h = self.dt_s;
        let i0 = Incident::at(system, t_n_s);
        let ih = Incident::at(system, t_n_s + 0.5 * h);
        let i1 = Incident::at(system, t_n_s + h);
        let ms = system.areal_mass_kg_per_m2;
        let rc = system.fluid.impedance_pa_s_per_m();
        let mut evaluations = 0u64;
        let mut rate = |m: &crate::daa1::ModeCoefficients, y: &ModeState, inc: &super::Incident| {
            evaluations += 1;
            m.rate(y, inc.pressure_pa, inc.rate_pa_per_s, ms, rc)
        };
        for (k, m) in system.modes.iter().enumerate() {
            let y = ModeState {
                w_m: st.w_m[k],
                v_m_per_s: st.v_m_per_s[k],
                p_pa: st.p_pa[k],
            };
            let add = |a: &ModeState, b: &ModeState, s: f64| ModeState {
                w_m: a.w_m + s * b.w_m,
                v_m_per_s: a.v_m_per_s + s * b.v_m_per_s,
                p_pa: a.p_pa + s * b.p_pa,
            };
            let k1 = rate(m, &y, &i0);
            let k2 = rate(m, &add(&y, &k1, 0.5 * h), &ih);
            let k3 = rate(m, &add(&y, &k2, 0.5 * h), &ih);
            let k4 = rate(m, &add(&y, &k3, h), &i1);
            st.w_m[k] += h / 6.0 * (k1.w_m + 2.0 * k2.w_m + 2.0 * k3.w_m + k4.w_m);
            st.v_m_per_s[k] +=
                h / 6.0 * (k1.v_m_per_s + 2.0 * k2.v_m_per_s + 2.0 * k3.v_m_per_s + k4.v_m_per_s);
            st.p_pa[k] += h / 6.0 * (k1.p_pa + 2.0 * k2.p_pa + 2.0 * k3.p_pa + k4.p_pa);
        }
        crate::daa1::record_rate_evaluations(evaluations);
    }
}
