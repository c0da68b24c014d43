//! What every strategy of a run reports to ([`Recorder`]): the output samples and what the run
//! records of them (peak |w|, strain energy, total pressure, extra probes), the probe
//! deflection of the steps between outputs, and the run's control (interrupt, progress). The
//! four ways a run is stepped ([`crate::schemes::plan::Drive`]) share it, so each check and
//! each record is written once.

use super::{RunControl, RunSummary, Sample, SimulationError};
use crate::model::daa1::ModalSystem;
use crate::schemes::ModalStates;

/// The output sample of the states `st` at `t_s`; in large deflection `membrane_pa` is the
/// membrane's restoring pressure g(W) at them when the step has it (else it is evaluated here),
/// whose share −Σφ·g/ms the acceleration carries.
fn sample(system: &ModalSystem, st: &ModalStates, t_s: f64, membrane_pa: Option<&[f64]>) -> Sample {
    let pi = system.wave.pressure_pa(t_s);
    let inv_ms = 1.0 / system.areal_mass_kg_per_m2;
    let (mut w, mut v, mut a, mut p) = (0.0, 0.0, 0.0, 0.0);
    let modes = system.modes.iter().zip(&system.probe);
    let state = st.w_m.iter().zip(&st.v_m_per_s).zip(&st.p_pa);
    for (k, ((m, phi), ((wk, vk), pk))) in modes.zip(state).enumerate() {
        w += phi * wk;
        v += phi * vk;
        p += phi * pk;
        // The elastic force per unit mass on W: ω²W, or with the rotations as states
        // (K11 W + K12 Ψx + K13 Ψy)/ms; plus the structural damping 2ζω·V.
        let elastic = match &system.rotary {
            Some(r) => {
                let (kk, x) = (r[k].stiffness[0], st.rotations[k]);
                (kk[0] * wk + kk[1] * x[0] + kk[2] * x[1]) * inv_ms
            }
            None => m.omega_sq_per_s2 * wk,
        } + m.structural_damping_per_s * vk;
        a += phi * (-elastic + (m.load_coefficient * pi + pk) * inv_ms);
    }
    if let Some(membrane) = &system.membrane {
        let evaluated;
        let g = match membrane_pa {
            Some(g) => g,
            None => {
                evaluated = membrane.restoring_pressure_pa(&st.w_m);
                &evaluated
            }
        };
        a -= system
            .probe
            .iter()
            .zip(g)
            .map(|(phi, g)| phi * g)
            .sum::<f64>()
            * inv_ms;
    }
    Sample {
        t_s,
        w_m: w,
        v_m_per_s: v,
        a_m_per_s2: a,
        p_total_pa: system.blocked_pressure_factor() * pi + p,
        p_scattered_pa: p,
    }
}

/// The strain energy of the states `st`: Σ e_k W_k² (½ xᵀKx over each mode's area with the
/// rotations as states, x = (W, Ψx, Ψy)), plus the membrane's in large deflection (from its
/// restoring pressure `membrane_pa` at `st` where given) \[J for a plate, J/m² for the rigid
/// plate\].
fn strain_energy(system: &ModalSystem, st: &ModalStates, membrane_pa: Option<&[f64]>) -> f64 {
    let bending: f64 = match &system.rotary {
        Some(r) => r
            .iter()
            .enumerate()
            .map(|(k, rm)| {
                let x = [st.w_m[k], st.rotations[k][0], st.rotations[k][1]];
                let quad: f64 = (0..3)
                    .map(|i| {
                        (0..3)
                            .map(|j| x[i] * rm.stiffness[i][j] * x[j])
                            .sum::<f64>()
                    })
                    .sum();
                rm.energy_scale_m2 * quad
            })
            .sum(),
        None => system
            .modes
            .iter()
            .zip(&st.w_m)
            .map(|(m, w)| m.strain_energy_per_w2 * w * w)
            .sum(),
    };
    bending
        + system
            .membrane
            .as_ref()
            .map_or(0.0, |membrane| match membrane_pa {
                Some(g) => membrane.membrane_energy_from_restoring_j(&st.w_m, g),
                None => membrane.membrane_energy_j(&st.w_m),
            })
}

/// The first non-finite modal state, named, and its value.
pub(super) fn first_non_finite(st: &ModalStates) -> Option<(&'static str, f64)> {
    let bad = |v: &[f64]| v.iter().copied().find(|x| !x.is_finite());
    bad(&st.w_m)
        .map(|v| ("a modal deflection", v))
        .or_else(|| bad(&st.v_m_per_s).map(|v| ("a modal velocity", v)))
        .or_else(|| bad(&st.p_pa).map(|v| ("a modal scattered pressure", v)))
        .or_else(|| {
            st.rotations
                .iter()
                .flatten()
                .copied()
                .find(|x| !x.is_finite())
                .map(|v| ("a modal rotation", v))
        })
}

/// The centre (probe) deflection Σ φ_k W_k \[m\].
pub(super) fn probe_deflection_m(system: &ModalSystem, st: &ModalStates) -> f64 {
    system
        .probe
        .iter()
        .zip(&st.w_m)
        .map(|(phi, w)| phi * w)
        .sum()
}

/// The record of a run as it is stepped: its [`RunSummary`], the caller's observer of the
/// output samples, and the run's control.
pub(super) struct Recorder<'a, F> {
    system: &'a ModalSystem,
    extra_probes: &'a [Vec<f64>],
    extra: Vec<f64>,
    pub(super) summary: RunSummary,
    control: RunControl<'a>,
    observe: F,
}

impl<'a, F> Recorder<'a, F>
where
    F: FnMut(&Sample, &[f64], &[f64]) -> std::io::Result<()>,
{
    pub(super) fn new(
        system: &'a ModalSystem,
        steps: u64,
        extra_probes: &'a [Vec<f64>],
        control: RunControl<'a>,
        observe: F,
    ) -> Self {
        Recorder {
            system,
            extra_probes,
            extra: vec![0.0; extra_probes.len()],
            summary: RunSummary {
                peak_abs_deflection_m: 0.0,
                peak_time_s: 0.0,
                peak_strain_energy: 0.0,
                first_cavitation_s: None,
                steps,
                samples: 0,
                peak_slope_rad: system.membrane.as_ref().map(|_| 0.0),
                pressure: super::PressureRecord::default(),
            },
            control,
            observe,
        }
    }

    /// The run's control (threads, interrupt, progress).
    pub(super) fn control(&self) -> RunControl<'a> {
        self.control
    }

    /// The output sample of the modal states `st` at `t_s` (`membrane_pa`: the membrane's
    /// restoring pressure the step has just evaluated at them, if it has), recorded.
    pub(super) fn states(
        &mut self,
        st: &ModalStates,
        t_s: f64,
        membrane_pa: Option<&[f64]>,
    ) -> Result<Sample, SimulationError> {
        // g(W) once, for the acceleration and the membrane energy, where the step has none.
        let evaluated;
        let membrane_pa = match (&self.system.membrane, membrane_pa) {
            (Some(membrane), None) => {
                evaluated = membrane.restoring_pressure_pa(&st.w_m);
                Some(evaluated.as_slice())
            }
            (_, given) => given,
        };
        let s = sample(self.system, st, t_s, membrane_pa);
        check_finite(&s)?;
        for (out, weights) in self.extra.iter_mut().zip(self.extra_probes) {
            *out = weights.iter().zip(&st.w_m).map(|(a, w)| a * w).sum();
        }
        self.output(s, strain_energy(self.system, st, membrane_pa), &st.w_m)
    }

    /// An output sample already summed over the modes (the blocked loops), with its strain
    /// energy, recorded.
    pub(super) fn sums(&mut self, s: Sample, energy: f64) -> Result<Sample, SimulationError> {
        check_finite(&s)?;
        self.output(s, energy, &[])
    }

    fn output(&mut self, s: Sample, energy: f64, w_m: &[f64]) -> Result<Sample, SimulationError> {
        let summary = &mut self.summary;
        summary.peak_strain_energy = summary.peak_strain_energy.max(energy);
        summary.pressure.observe(s.t_s, s.p_total_pa);
        self.step_deflection(s.w_m, s.t_s)?;
        self.summary.samples += 1;
        (self.observe)(&s, &self.extra, w_m).map_err(SimulationError::Output)?;
        Ok(s)
    }

    /// The probe deflection `w_m` of a step at `t_s`, for the peak |w| over the Δt grid: a
    /// non-finite one ends the run.
    pub(super) fn step_deflection(&mut self, w_m: f64, t_s: f64) -> Result<(), SimulationError> {
        if !w_m.is_finite() {
            return Err(SimulationError::Diverged {
                quantity: "the deflection",
                value: w_m,
                t_s,
            });
        }
        if w_m.abs() > self.summary.peak_abs_deflection_m {
            self.summary.peak_abs_deflection_m = w_m.abs();
            self.summary.peak_time_s = t_s;
        }
        Ok(())
    }

    /// The total pressure at the probe of a step between outputs, at `t_s`.
    pub(super) fn step_pressure(&mut self, t_s: f64, p_total_pa: f64) {
        self.summary.pressure.observe(t_s, p_total_pa);
    }

    /// The interrupt, polled at `t_s`: once asked, the run ends.
    pub(super) fn interrupted(&self, t_s: f64) -> Result<(), SimulationError> {
        if self.control.cancelled() {
            return Err(SimulationError::Interrupted { t_s });
        }
        Ok(())
    }

    /// The progress callback, with `done` of `steps` steps.
    pub(super) fn progress(&self, done: u64, steps: u64) {
        if let Some(progress) = self.control.progress {
            progress(done, steps);
        }
    }

    /// [`Self::interrupted`], then [`Self::progress`] (`done` steps of the run's, at `t_s`).
    pub(super) fn poll(&self, done: u64, t_s: f64) -> Result<(), SimulationError> {
        self.interrupted(t_s)?;
        self.progress(done, self.summary.steps);
        Ok(())
    }
}

/// A sample with a non-finite deflection, velocity, acceleration or total pressure ends the run
/// before anything of it is written.
fn check_finite(s: &Sample) -> Result<(), SimulationError> {
    for (quantity, value) in [
        ("the deflection", s.w_m),
        ("the velocity", s.v_m_per_s),
        ("the acceleration", s.a_m_per_s2),
        ("the total pressure", s.p_total_pa),
    ] {
        if !value.is_finite() {
            return Err(SimulationError::Diverged {
                quantity,
                value,
                t_s: s.t_s,
            });
        }
    }
    Ok(())
}
