//! Time integration of a [`ModalSystem`] with a chosen scheme: the output history at a point
//! (deflection, velocity, acceleration, total and scattered pressure), peaks, and the cavitation
//! clamp of Sec. 2.1: whenever the total pressure is ≤ 0, only the scattered pressure is changed,
//! so that the total pressure is 0 (applied after every step, identically in every scheme).

use crate::daa1::ModalSystem;
use crate::scenario::{Scheme, Solver};
use crate::schemes::{ModalStates, Stepper};

/// One output sample at the probe point.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Sample {
    pub t_s: f64,
    pub w_m: f64,
    pub v_m_per_s: f64,
    pub a_m_per_s2: f64,
    pub p_total_pa: f64,
    pub p_scattered_pa: f64,
}

/// A run's output.
#[derive(Debug, Clone, PartialEq)]
pub struct History {
    pub samples: Vec<Sample>,
    /// Largest Σ e_k W_k² over the output samples [J for a plate, J/m² for the rigid plate].
    pub peak_strain_energy: f64,
    /// Time of the first output sample at which cavitation clamped the pressure, if any.
    pub first_cavitation_s: Option<f64>,
    /// Extra linear outputs Σ weight_k W_k (e.g. ply stresses), one series per probe.
    pub extra: Vec<Vec<f64>>,
}

impl History {
    /// (max w, time of max w) at the probe.
    pub fn peak_deflection(&self) -> (f64, f64) {
        self.samples
            .iter()
            .fold((f64::NEG_INFINITY, 0.0), |(w, t), s| {
                if s.w_m > w { (s.w_m, s.t_s) } else { (w, t) }
            })
    }
}

/// Errors of a simulation request that the scenario layer did not already reject.
#[derive(Debug, thiserror::Error, PartialEq)]
pub enum SimulationError {
    #[error(
        "cavitation is modelled for the one-mode rigid plate only (Sec. 2.1); this system has {modes} modes"
    )]
    CavitationNeedsRigidPlate { modes: usize },
    #[error("time_step {time_step_s} s must be > 0 and below duration {duration_s} s")]
    BadTimeStep { time_step_s: f64, duration_s: f64 },
}

fn sample(system: &ModalSystem, st: &ModalStates, t_s: f64) -> Sample {
    let pi = system.wave.pressure_pa(t_s);
    let inv_ms = 1.0 / system.areal_mass_kg_per_m2;
    let (mut w, mut v, mut a, mut p) = (0.0, 0.0, 0.0, 0.0);
    let modes = system.modes.iter().zip(&system.probe);
    let state = st.w_m.iter().zip(&st.v_m_per_s).zip(&st.p_pa);
    for ((m, phi), ((wk, vk), pk)) in modes.zip(state) {
        w += phi * wk;
        v += phi * vk;
        p += phi * pk;
        a += phi * (-m.omega_sq_per_s2 * wk + (m.load_coefficient * pi + pk) * inv_ms);
    }
    Sample {
        t_s,
        w_m: w,
        v_m_per_s: v,
        a_m_per_s2: a,
        p_total_pa: pi + p,
        p_scattered_pa: p,
    }
}

/// Number of steps covering `duration` with `time_step` (the last step ends at or just past it).
pub fn step_count(time_step_s: f64, duration_s: f64) -> u64 {
    (duration_s / time_step_s - 1e-9).ceil().max(1.0) as u64
}

/// Integrate `system` with `solver`; `extra_probes` are weight vectors on W (one per output).
pub fn simulate(
    system: &ModalSystem,
    solver: &Solver,
    extra_probes: &[Vec<f64>],
) -> Result<History, SimulationError> {
    if !(solver.time_step_s > 0.0 && solver.time_step_s < solver.duration_s) {
        return Err(SimulationError::BadTimeStep {
            time_step_s: solver.time_step_s,
            duration_s: solver.duration_s,
        });
    }
    if solver.cavitation && system.modes.len() != 1 {
        return Err(SimulationError::CavitationNeedsRigidPlate {
            modes: system.modes.len(),
        });
    }
    let dt = solver.time_step_s;
    let steps = step_count(dt, solver.duration_s);
    let every = solver.output_every.max(1);
    let mut stepper = Stepper::new(solver.scheme, system, dt);
    let mut st = ModalStates::initial(system);
    let capacity = (steps / every + 1) as usize;
    let mut history = History {
        samples: Vec::with_capacity(capacity),
        peak_strain_energy: 0.0,
        first_cavitation_s: None,
        extra: vec![Vec::with_capacity(capacity); extra_probes.len()],
    };
    let record = |h: &mut History, st: &ModalStates, t: f64| {
        h.samples.push(sample(system, st, t));
        let energy: f64 = system
            .modes
            .iter()
            .zip(&st.w_m)
            .map(|(m, w)| m.strain_energy_per_w2 * w * w)
            .sum();
        h.peak_strain_energy = h.peak_strain_energy.max(energy);
        for (series, weights) in h.extra.iter_mut().zip(extra_probes) {
            series.push(weights.iter().zip(&st.w_m).map(|(a, w)| a * w).sum());
        }
    };
    record(&mut history, &st, 0.0);
    for n in 0..steps {
        let t_n = n as f64 * dt;
        stepper.step(system, &mut st, t_n);
        let t_next = (n + 1) as f64 * dt;
        if solver.cavitation {
            let pi = system.wave.pressure_pa(t_next);
            if pi + st.p_pa[0] <= 0.0 {
                st.p_pa[0] = -pi;
                history.first_cavitation_s.get_or_insert(t_next);
            }
        }
        if (n + 1) % every == 0 {
            record(&mut history, &st, t_next);
        }
    }
    Ok(history)
}

/// A solver with defaults for library use.
pub fn solver(scheme: Scheme, time_step_s: f64, duration_s: f64) -> Solver {
    Solver {
        scheme,
        time_step_s,
        duration_s,
        cavitation: false,
        output_every: 1,
    }
}

/// The coupled system of a scenario's fluid, load and structure (plate readings: the defaults
/// the paper's evidence supports).
pub fn system_for(
    fluid: crate::fluid::Fluid,
    wave: crate::incident::IncidentWave,
    structure: &crate::scenario::Structure,
) -> ModalSystem {
    match structure {
        crate::scenario::Structure::Rigid(r) => ModalSystem::rigid(fluid, wave, r),
        crate::scenario::Structure::Plate {
            plate,
            modes_per_direction,
            added_mass,
        } => ModalSystem::plate(
            fluid,
            wave,
            plate,
            *modes_per_direction,
            *added_mass,
            &Default::default(),
        ),
    }
}

/// CSV header of `simulate`.
pub const CSV_HEADER: &str = "t_s,w_m,v_m_per_s,a_m_per_s2,p_total_pa";

/// The history as CSV (10 significant digits, deterministic).
pub fn to_csv(history: &History) -> String {
    use crate::numfmt::sig;
    let mut out = String::with_capacity(64 * (history.samples.len() + 1));
    out.push_str(CSV_HEADER);
    out.push('\n');
    for s in &history.samples {
        out.push_str(&format!(
            "{},{},{},{},{}\n",
            sig(s.t_s, 10),
            sig(s.w_m, 10),
            sig(s.v_m_per_s, 10),
            sig(s.a_m_per_s2, 10),
            sig(s.p_total_pa, 10)
        ));
    }
    out
}
