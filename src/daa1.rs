//! DAA1 fluid–structure coupling in modal form, Secs. 2.1–2.2: the spring-supported rigid plate
//! (Eqs. (3)–(8)) and the simply-supported plate (Eqs. (17)–(25)) are the same linear system
//! with one or many modes, which every time scheme integrates.
//!
//! Per mode k (for the rigid plate: one mode with c = 1, φ = 1):
//! ```text
//! Ẇ = V
//! V̇ = −ω² W + (c·Pi(t) + p)/ms                    (3), (18) with (24)
//! ṗ = −Df p − ρw cw V̇ + c·Ṗi(t)                   (5), (23)
//! c = 16/(mnπ²) (uniform-load coefficient), Df = ρw cw / Mf
//! W(0) = V(0) = 0,  p(0) = c·P0,  V̇(0) = 2c·P0/ms   (Sec. 2.1 initial conditions)
//! ```
//! Outputs at a point are Σ φ_k·(·)_k with φ_k the mode shape there (±1 at the centre), plus the
//! uniform incident pressure for the total pressure.
//!
//! Taylor (1941) is the same system with Df = 0 (no added mass: Mf → ∞), for which p = Pi − ρw cw V
//! and the total pressure is 2Pi − ρw cw V: the plane-wave, early-time theory. "Taylor 1D rigid"
//! is one rigid mode; "Taylor 2D" is every plate mode with Df = 0 (Hoo Fatt and Sirivolu 2017).

use crate::added_mass::AddedMassModel;
use crate::fluid::Fluid;
use crate::incident::IncidentWave;
use crate::interpretation::Reading;
use crate::plate::{Mode, Plate, odd_modes};
use crate::scenario::RigidPlate;

/// Coefficients of one mode of the coupled system.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ModeCoefficients {
    /// ω² [1/s²].
    pub omega_sq_per_s2: f64,
    /// c: projection of a uniform pressure on the mode (1 for the rigid plate).
    pub load_coefficient: f64,
    /// Df = ρw cw / Mf [1/s]; 0 for Taylor.
    pub decay_rate_per_s: f64,
    /// Strain energy per W²: ½·Kmn·Af/4 for a plate mode [J/m²], so Σ e·W² is in J; ½·K for
    /// the rigid plate [J/m⁴], so e·W² is an energy per unit plate area [J/m²].
    pub strain_energy_per_w2: f64,
}

/// The coupled system: fluid, incident wave, plate areal mass and its modes.
#[derive(Debug, Clone, PartialEq)]
pub struct ModalSystem {
    pub fluid: Fluid,
    pub wave: IncidentWave,
    pub areal_mass_kg_per_m2: f64,
    pub modes: Vec<ModeCoefficients>,
    /// The plate modes (m, n), empty for the rigid plate.
    pub plate_modes: Vec<Mode>,
    /// φ_k at the output point (the plate centre unless changed).
    pub probe: Vec<f64>,
}

impl ModalSystem {
    /// The spring-supported rigid plate of Sec. 2.1.
    pub fn rigid(fluid: Fluid, wave: IncidentWave, rigid: &RigidPlate) -> ModalSystem {
        ModalSystem {
            fluid,
            wave,
            areal_mass_kg_per_m2: rigid.areal_mass_kg_per_m2,
            modes: vec![ModeCoefficients {
                omega_sq_per_s2: rigid.areal_stiffness_n_per_m3 / rigid.areal_mass_kg_per_m2,
                load_coefficient: 1.0,
                decay_rate_per_s: fluid.impedance_pa_s_per_m() / rigid.added_mass_kg_per_m2,
                strain_energy_per_w2: 0.5 * rigid.areal_stiffness_n_per_m3,
            }],
            plate_modes: Vec::new(),
            probe: vec![1.0],
        }
    }

    /// Taylor's 1D rigid plate backed by a linear spring (Df = 0).
    pub fn taylor_rigid(
        fluid: Fluid,
        wave: IncidentWave,
        areal_mass_kg_per_m2: f64,
        areal_stiffness_n_per_m3: f64,
    ) -> ModalSystem {
        let mut s = ModalSystem::rigid(
            fluid,
            wave,
            &RigidPlate {
                areal_mass_kg_per_m2,
                areal_stiffness_n_per_m3,
                added_mass_kg_per_m2: f64::INFINITY,
            },
        );
        s.modes[0].decay_rate_per_s = 0.0;
        s
    }

    /// The simply-supported plate of Sec. 2.2 with its M × M odd modes.
    pub fn plate(
        fluid: Fluid,
        wave: IncidentWave,
        plate: &Plate,
        per_direction: u32,
        added_mass: AddedMassModel,
        reading: &Reading,
    ) -> ModalSystem {
        let ms = plate.areal_mass_kg_per_m2();
        let plate_modes = odd_modes(per_direction);
        let modes = plate_modes
            .iter()
            .map(|&mode| {
                let k = plate.modal_stiffness_n_per_m3(mode, reading);
                let mf = plate.added_mass_kg_per_m2(&fluid, mode, added_mass, reading);
                ModeCoefficients {
                    omega_sq_per_s2: k / ms,
                    load_coefficient: mode.uniform_load_coefficient(),
                    decay_rate_per_s: fluid.impedance_pa_s_per_m() / mf,
                    strain_energy_per_w2: 0.5 * k * plate.area_m2() / 4.0,
                }
            })
            .collect();
        let probe = plate_modes
            .iter()
            .map(|m| m.shape(plate, plate.length_x_m / 2.0, plate.length_y_m / 2.0))
            .collect();
        ModalSystem {
            fluid,
            wave,
            areal_mass_kg_per_m2: ms,
            modes,
            plate_modes,
            probe,
        }
    }

    /// Taylor 2D: the plate's modes with Df = 0 (no added mass, plane-wave radiation only).
    pub fn taylor_plate(
        fluid: Fluid,
        wave: IncidentWave,
        plate: &Plate,
        per_direction: u32,
        reading: &Reading,
    ) -> ModalSystem {
        let mut s = ModalSystem::plate(
            fluid,
            wave,
            plate,
            per_direction,
            AddedMassModel::Greenspon,
            reading,
        );
        for m in &mut s.modes {
            m.decay_rate_per_s = 0.0;
        }
        s
    }

    /// Move the output point to (x, y) of `plate`.
    pub fn with_probe_at(mut self, plate: &Plate, x_m: f64, y_m: f64) -> ModalSystem {
        self.probe = self
            .plate_modes
            .iter()
            .map(|m| m.shape(plate, x_m, y_m))
            .collect();
        self
    }

    /// The largest ω [rad/s] among the modes.
    pub fn max_omega_rad_per_s(&self) -> f64 {
        self.modes
            .iter()
            .map(|m| m.omega_sq_per_s2.sqrt())
            .fold(0.0, f64::max)
    }

    /// The fundamental ω [rad/s] (first mode).
    pub fn fundamental_omega_rad_per_s(&self) -> f64 {
        self.modes.first().map_or(0.0, |m| m.omega_sq_per_s2.sqrt())
    }

    /// The paper's step rule Δt ≤ π/(200ω) (Sec. 2.1), for the fundamental mode.
    pub fn paper_step_rule_s(&self) -> f64 {
        std::f64::consts::PI / (200.0 * self.fundamental_omega_rad_per_s())
    }
}

/// State of one mode.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct ModeState {
    pub w_m: f64,
    pub v_m_per_s: f64,
    /// Modal scattered pressure p [Pa].
    pub p_pa: f64,
}

thread_local! {
    /// Right-hand-side evaluations on this thread, counted so the claim "NSFD needs no additional
    /// function evaluations" is measured rather than asserted ([`rate_evaluations`]).
    static RATE_EVALUATIONS: std::cell::Cell<u64> = const { std::cell::Cell::new(0) };
}

/// Right-hand-side evaluations ([`ModeCoefficients::rate`]) made on this thread so far.
pub fn rate_evaluations() -> u64 {
    RATE_EVALUATIONS.with(|c| c.get())
}

/// Record `n` evaluations; a scheme counts its calls of [`ModeCoefficients::rate`] in a local
/// and reports them once per step (a thread-local update per call would double RK4's cost).
pub(crate) fn record_rate_evaluations(n: u64) {
    RATE_EVALUATIONS.with(|c| c.set(c.get() + n));
}

impl ModeCoefficients {
    /// V̇ = −ω² W + (c Pi + p)/ms.
    pub fn acceleration(&self, s: &ModeState, incident_pa: f64, areal_mass: f64) -> f64 {
        -self.omega_sq_per_s2 * s.w_m + (self.load_coefficient * incident_pa + s.p_pa) / areal_mass
    }

    /// (Ẇ, V̇, ṗ) at a state, the right-hand side every scheme shares.
    pub fn rate(
        &self,
        s: &ModeState,
        incident_pa: f64,
        incident_rate_pa_per_s: f64,
        areal_mass: f64,
        impedance: f64,
    ) -> ModeState {
        let a = self.acceleration(s, incident_pa, areal_mass);
        ModeState {
            w_m: s.v_m_per_s,
            v_m_per_s: a,
            p_pa: -self.decay_rate_per_s * s.p_pa - impedance * a
                + self.load_coefficient * incident_rate_pa_per_s,
        }
    }

    /// Initial state: W = V = 0, p = c·P0 (Sec. 2.1).
    pub fn initial_state(&self, wave: &IncidentWave) -> ModeState {
        ModeState {
            w_m: 0.0,
            v_m_per_s: 0.0,
            p_pa: self.load_coefficient * wave.peak_pressure_pa(),
        }
    }
}
