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

use super::real::{Real, Tally};
use super::{Incident, ModalStates, one_minus_exp_over, sinc};
use crate::model::daa1::ModalSystem;

/// A decay factor below 1e-30 contributes less than 1e-14 of a rounding error per step: it is
/// set to 0, which also keeps subnormal numbers (slow on most CPUs) out of the step loop.
pub(crate) fn flush_negligible(x: f64) -> f64 {
    if x.abs() < 1e-30 { 0.0 } else { x }
}

/// Precomputed per-mode NSFD coefficients and the lagged acceleration V̇^i. Products of
/// constants are folded once here (e.g. ω²·sin(ωΔt)/ω, (1 − e^{−DfΔt})/Df·ρc), so the step is
/// the printed update with fewer multiplications.
#[derive(Debug, Clone)]
pub struct Nsfd {
    cos: Vec<f64>,
    sin_over_omega: Vec<f64>,
    one_minus_cos_over_omega_sq: Vec<f64>,
    omega_sin: Vec<f64>,
    omega_sq: Vec<f64>,
    load_over_mass: Vec<f64>,
    decay: Vec<f64>,
    gain_impedance: Vec<f64>,
    gain_load: Vec<f64>,
    accel_lagged: Vec<f64>,
    inv_mass: f64,
}

impl Nsfd {
    pub fn new(system: &ModalSystem, dt_s: f64) -> Nsfd {
        let ms = system.areal_mass_kg_per_m2;
        let p0 = system.wave.peak_pressure_pa();
        let rho_c = system.fluid.impedance_pa_s_per_m();
        let n = system.modes.len();
        let mut s = Nsfd {
            cos: Vec::with_capacity(n),
            sin_over_omega: Vec::with_capacity(n),
            one_minus_cos_over_omega_sq: Vec::with_capacity(n),
            omega_sin: Vec::with_capacity(n),
            omega_sq: Vec::with_capacity(n),
            load_over_mass: Vec::with_capacity(n),
            decay: Vec::with_capacity(n),
            gain_impedance: Vec::with_capacity(n),
            gain_load: Vec::with_capacity(n),
            accel_lagged: Vec::with_capacity(n),
            inv_mass: 1.0 / ms,
        };
        for m in &system.modes {
            let omega = m.omega_sq_per_s2.sqrt();
            let x = omega * dt_s;
            let sin_over_omega = dt_s * sinc(x);
            s.cos.push(x.cos());
            s.sin_over_omega.push(sin_over_omega);
            // (1 − cos x)/ω² = (Δt²/2)·sinc²(x/2), accurate for small x.
            s.one_minus_cos_over_omega_sq
                .push(0.5 * dt_s * dt_s * sinc(x / 2.0).powi(2));
            // ω sin(ωΔt) = ω²·sin(ωΔt)/ω
            s.omega_sin.push(m.omega_sq_per_s2 * sin_over_omega);
            s.omega_sq.push(m.omega_sq_per_s2);
            s.load_over_mass.push(m.load_coefficient / ms);
            let y = m.decay_rate_per_s * dt_s;
            let gain = dt_s * one_minus_exp_over(y); // (1 − e^{−DfΔt})/Df
            s.decay.push(flush_negligible((-y).exp()));
            s.gain_impedance.push(gain * rho_c);
            s.gain_load.push(gain * m.incident_rate_coefficient);
            // Initial condition V̇(0) = 2c·P0/ms.
            // V̇(0) = (c·P0 + p(0))/ms: 2c·P0/ms for the isolated plate (Sec. 2.1).
            s.accel_lagged
                .push((m.load_coefficient * p0 + m.initial_pressure_coefficient * p0) / ms);
        }
        s
    }

    /// The nine coefficient vectors in the order of [`ModeCoefficients`] (for the blocked
    /// loops of [`super::blocked`]).
    pub fn coefficient_rows(&self) -> [&[f64]; 9] {
        [
            &self.cos,
            &self.sin_over_omega,
            &self.one_minus_cos_over_omega_sq,
            &self.omega_sin,
            &self.omega_sq,
            &self.load_over_mass,
            &self.decay,
            &self.gain_impedance,
            &self.gain_load,
        ]
    }

    /// The lagged acceleration V̇^i of (25d), per mode.
    pub fn lagged_acceleration(&self) -> &[f64] {
        &self.accel_lagged
    }

    pub fn coefficients_finite(&self) -> bool {
        self.coefficient_rows()
            .iter()
            .chain([&&self.accel_lagged[..]])
            .all(|v| v.iter().all(|x| x.is_finite()))
            && self.inv_mass.is_finite()
    }

    pub fn step(&mut self, system: &ModalSystem, st: &mut ModalStates, t_n_s: f64) {
        let inc = Incident::at(system, t_n_s);
        let (pi, dpi, inv_ms) = (inc.pressure_pa, inc.rate_pa_per_s, self.inv_mass);
        let n = self.cos.len();
        // Equal-length slices: the bounds checks vanish and the loop vectorizes across modes.
        let (cos, so, omc, osin) = (
            &self.cos[..n],
            &self.sin_over_omega[..n],
            &self.one_minus_cos_over_omega_sq[..n],
            &self.omega_sin[..n],
        );
        let (w2, c_ms, e) = (
            &self.omega_sq[..n],
            &self.load_over_mass[..n],
            &self.decay[..n],
        );
        let (g_rc, g_c) = (&self.gain_impedance[..n], &self.gain_load[..n]);
        let a_lag = &mut self.accel_lagged[..n];
        let (w, v, p) = (&mut st.w_m[..n], &mut st.v_m_per_s[..n], &mut st.p_pa[..n]);
        for k in 0..n {
            let c = ModeCoefficients {
                cos: cos[k],
                sin_over_omega: so[k],
                one_minus_cos_over_omega_sq: omc[k],
                omega_sin: osin[k],
                omega_sq: w2[k],
                load_over_mass: c_ms[k],
                decay: e[k],
                gain_impedance: g_rc[k],
                gain_load: g_c[k],
            };
            let mut s = ModeState {
                w: w[k],
                v: v[k],
                p: p[k],
                accel_lagged: a_lag[k],
            };
            update(&c, &mut s, pi, dpi, inv_ms);
            (w[k], v[k], p[k], a_lag[k]) = (s.w, s.v, s.p, s.accel_lagged);
        }
    }

    /// Operations and right-hand-side evaluations of one mode's step, counted on the very
    /// update the step loop runs ([`super::real`]).
    pub fn counted_mode_step() -> super::real::Counts {
        super::real::count(|counter| {
            let t = |x: f64| Tally::new(x, counter);
            let c = ModeCoefficients {
                cos: t(0.9),
                sin_over_omega: t(1e-7),
                one_minus_cos_over_omega_sq: t(5e-15),
                omega_sin: t(1e3),
                omega_sq: t(1e8),
                load_over_mass: t(0.1),
                decay: t(0.5),
                gain_impedance: t(1e-4),
                gain_load: t(1e-8),
            };
            let mut s = ModeState {
                w: t(1e-4),
                v: t(1.0),
                p: t(1e6),
                accel_lagged: t(1e4),
            };
            update(&c, &mut s, t(1e6), t(-1e9), t(0.1));
        })
    }
}

/// One mode's NSFD coefficients (see [`Nsfd`]).
#[derive(Debug, Clone, Copy)]
pub struct ModeCoefficients<T> {
    pub cos: T,
    pub sin_over_omega: T,
    pub one_minus_cos_over_omega_sq: T,
    pub omega_sin: T,
    pub omega_sq: T,
    pub load_over_mass: T,
    pub decay: T,
    pub gain_impedance: T,
    pub gain_load: T,
}

/// One mode's NSFD state: W, V, p and the lagged acceleration V̇^i of (25d).
#[derive(Debug, Clone, Copy)]
pub struct ModeState<T> {
    pub w: T,
    pub v: T,
    pub p: T,
    pub accel_lagged: T,
}

/// One NSFD step of one mode, Eqs. (25a)–(25d) as printed (module doc).
#[inline(always)]
pub fn update<T: Real>(c: &ModeCoefficients<T>, s: &mut ModeState<T>, pi: T, dpi: T, inv_ms: T) {
    let (w0, v0, p0) = (s.w, s.v, s.p);
    let g = c.load_over_mass * pi + p0 * inv_ms; // g^i = (c·Pi^i + p^i)/ms
    s.w = w0 * c.cos + v0 * c.sin_over_omega + g * c.one_minus_cos_over_omega_sq; // (25a)
    s.v = v0 * c.cos - w0 * c.omega_sin + g * c.sin_over_omega; // (25b)
    let accel_next = g - c.omega_sq * w0; // (25c)
    s.p = p0 * c.decay - c.gain_impedance * s.accel_lagged + c.gain_load * dpi; // (25d) with V̇^i
    s.accel_lagged = accel_next;
}
