//! Classical fourth-order Runge–Kutta on the first-order system of [`crate::model::daa1`] (W, V, p per
//! mode), with the forcing Pi, Ṗi evaluated at the stage times t, t + Δt/2, t + Δt. Four
//! right-hand-side evaluations per mode and step — the "additional function evaluations" the
//! paper says NSFD avoids; they are counted on the update itself ([`Rk4::counted_mode_step`]).
//! Explicit: stable only below the step [`super::stability`] computes for each system.

use super::real::{Real, Tally};
use super::{Incident, ModalStates};
use crate::model::daa1::ModalSystem;

#[derive(Debug, Clone)]
pub struct Rk4 {
    dt_s: f64,
}

/// One mode's coefficients, as the right-hand side uses them.
#[derive(Debug, Clone, Copy)]
pub struct ModeCoefficients<T> {
    pub omega_sq: T,
    pub load: T,
    /// The coefficient of Ṗi in ṗ.
    pub rate: T,
    pub decay_rate: T,
}

/// The forcing and constants of one stage.
#[derive(Debug, Clone, Copy)]
pub struct Stage<T> {
    pub pi: T,
    pub dpi: T,
}

/// Constants of one step, shared by all modes.
#[derive(Debug, Clone, Copy)]
pub struct StepConstants<T> {
    pub h: T,
    pub half_h: T,
    pub sixth_h: T,
    pub two: T,
    pub areal_mass: T,
    pub impedance: T,
}

/// (Ẇ, V̇, ṗ) of one mode at y = (W, V, p): the right-hand side of the DAA1 system. Each
/// evaluation is counted on [`super::real::Tally`] ([`Rk4::counted_mode_step`]).
#[inline(always)]
pub(crate) fn rate<T: Real>(
    m: &ModeCoefficients<T>,
    y: [T; 3],
    f: &Stage<T>,
    k: &StepConstants<T>,
) -> [T; 3] {
    T::right_hand_side_evaluated();
    let a = -m.omega_sq * y[0] + (m.load * f.pi + y[2]) / k.areal_mass;
    [
        y[1],
        a,
        -m.decay_rate * y[2] - k.impedance * a + m.rate * f.dpi,
    ]
}

/// One RK4 step of one mode.
#[inline(always)]
pub fn update<T: Real>(
    m: &ModeCoefficients<T>,
    y: &mut [T; 3],
    stages: &[Stage<T>; 3],
    k: &StepConstants<T>,
) {
    let add = |a: [T; 3], b: [T; 3], s: T| [a[0] + s * b[0], a[1] + s * b[1], a[2] + s * b[2]];
    let k1 = rate(m, *y, &stages[0], k);
    let k2 = rate(m, add(*y, k1, k.half_h), &stages[1], k);
    let k3 = rate(m, add(*y, k2, k.half_h), &stages[1], k);
    let k4 = rate(m, add(*y, k3, k.h), &stages[2], k);
    for i in 0..3 {
        y[i] = y[i] + k.sixth_h * (k1[i] + k.two * k2[i] + k.two * k3[i] + k4[i]);
    }
}

impl Rk4 {
    pub fn new(_system: &ModalSystem, dt_s: f64) -> Rk4 {
        Rk4 { dt_s }
    }

    pub fn step(&mut self, system: &ModalSystem, st: &mut ModalStates, t_n_s: f64) {
        let h = self.dt_s;
        let stage = |i: Incident| Stage {
            pi: i.pressure_pa,
            dpi: i.rate_pa_per_s,
        };
        let stages = [
            stage(Incident::at(system, t_n_s)),
            stage(Incident::at(system, t_n_s + 0.5 * h)),
            stage(Incident::at(system, t_n_s + h)),
        ];
        let k = StepConstants {
            h,
            half_h: 0.5 * h,
            sixth_h: h / 6.0,
            two: 2.0,
            areal_mass: system.areal_mass_kg_per_m2,
            impedance: system.fluid.impedance_pa_s_per_m(),
        };
        for (i, m) in system.modes.iter().enumerate() {
            let c = ModeCoefficients {
                omega_sq: m.omega_sq_per_s2,
                load: m.load_coefficient,
                rate: m.incident_rate_coefficient,
                decay_rate: m.decay_rate_per_s,
            };
            let mut y = [st.w_m[i], st.v_m_per_s[i], st.p_pa[i]];
            update(&c, &mut y, &stages, &k);
            (st.w_m[i], st.v_m_per_s[i], st.p_pa[i]) = (y[0], y[1], y[2]);
        }
    }

    /// Operations and right-hand-side evaluations of one mode's step, counted on the update
    /// the step runs.
    pub fn counted_mode_step() -> super::real::Counts {
        super::real::count(|counter| {
            let (c, f, k, mut y) = tallied_inputs(counter);
            update(&c, &mut y, &[f, f, f], &k);
        })
    }
}

/// One mode's inputs of plausible size as [`Tally`] values on `counter`: what the counts run
/// the update (or the right-hand side) on.
type TalliedInputs<'a> = (
    ModeCoefficients<Tally<'a>>,
    Stage<Tally<'a>>,
    StepConstants<Tally<'a>>,
    [Tally<'a>; 3],
);

fn tallied_inputs(counter: &std::cell::Cell<u64>) -> TalliedInputs<'_> {
    let t = |x: f64| Tally::new(x, counter);
    (
        ModeCoefficients {
            omega_sq: t(1e8),
            load: t(0.5),
            rate: t(0.5),
            decay_rate: t(1e4),
        },
        Stage {
            pi: t(1e6),
            dpi: t(-1e9),
        },
        StepConstants {
            h: t(1e-7),
            half_h: t(5e-8),
            sixth_h: t(1e-7 / 6.0),
            two: t(2.0),
            areal_mass: t(10.0),
            impedance: t(1.5e6),
        },
        [t(1e-4), t(1.0), t(1e6)],
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::schemes::{Scheme, Stepper};

    /// The counts are measurements of the code: the counter sees each call of the right-hand
    /// side (two calls count 2), RK4's update makes four, NSFD's and the exact one's none.
    #[test]
    fn right_hand_side_evaluations_are_counted_where_they_happen() {
        let twice = super::super::real::count(|counter| {
            let (c, f, k, y) = tallied_inputs(counter);
            rate(&c, y, &f, &k);
            rate(&c, y, &f, &k);
        });
        assert_eq!(twice.rhs_evaluations, 2);
        assert_eq!(Stepper::rhs_evaluations_per_mode_step(Scheme::Rk4), 4);
        assert_eq!(Stepper::rhs_evaluations_per_mode_step(Scheme::Nsfd), 0);
        assert_eq!(Stepper::rhs_evaluations_per_mode_step(Scheme::Exact), 0);
    }
}
