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

use crate::model::fluid::Fluid;
use crate::model::fluid::added_mass::AddedMassModel;
use crate::model::fluid::rayleigh::ModalAddedMass;
use crate::model::load::incident::IncidentWave;
use crate::model::membrane::{InplaneEdges, MembraneError, VonKarman};
use crate::model::plate::{Mode, Plate};
use nalgebra::DMatrix;

mod finite;
mod spec;
pub use finite::NonFinite;
pub use spec::{StructureRef, SystemSpec};

/// The spring-supported rigid plate of Sec. 2.1.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RigidPlate {
    pub areal_mass_kg_per_m2: f64,
    /// K [N/m³]: spring stiffness per unit plate area, ω = √(K/ms), Eq. (3).
    pub areal_stiffness_n_per_m3: f64,
    /// Mf \[kg/m²\], Eq. (5).
    pub added_mass_kg_per_m2: f64,
}

/// A structure the model can simulate: the rigid plate, or the plate with its modes.
#[derive(Debug, Clone, PartialEq)]
pub enum Structure {
    Rigid(RigidPlate),
    Plate {
        plate: Plate,
        modes_per_direction: u32,
        added_mass: AddedMassModel,
    },
}

/// Coefficients of one mode of the coupled system.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ModeCoefficients {
    /// ω² \[1/s²\].
    pub omega_sq_per_s2: f64,
    /// The coefficient of the incident pressure Pi in V̇: c, the projection of a uniform
    /// pressure on the mode (1 for the rigid plate); 2c for a baffled plate, which carries the
    /// blocked pressure 2Pi ([`ModalSystem::baffled`]).
    pub load_coefficient: f64,
    /// The coefficient of Ṗi in ṗ: c for the isolated plate of Eq. (5), whose scattered pressure
    /// p contains the reflection of the incident wave; 0 baffled (p is the radiated pressure).
    pub incident_rate_coefficient: f64,
    /// p(0)/P0: c for the isolated plate (Sec. 2.1: p(0) = c·P0); 0 baffled.
    pub initial_pressure_coefficient: f64,
    /// Df = ρw cw / Mf \[1/s\]; 0 for Taylor.
    pub decay_rate_per_s: f64,
    /// Strain energy per W²: ½·Kmn·Af/4 for a plate mode \[J/m²\], so Σ e·W² is in J; ½·K for
    /// the rigid plate \[J/m⁴\], so e·W² is an energy per unit plate area \[J/m²\].
    pub strain_energy_per_w2: f64,
    /// 2ζω \[1/s\]: the structure's modal viscous damping, ζ = [`Plate::structural_damping_ratio`]
    /// and ω the mode's in-air frequency, so the mode's equation is Ẅ + 2ζωẆ + ω²W = (c·Pi + p)/ms
    /// (Eq. (23) plus the damping term; beyond the paper, whose modes are undamped: 0).
    pub structural_damping_per_s: f64,
}

/// The rotations of one mode with rotatory inertia (`Plate::rotary_inertia`): the 3 × 3 Navier
/// problem M ẍ + K x = f, x = (W, Ψx, Ψy), M = diag(ms, I2, I2), the pressure acting on W.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RotaryMode {
    /// K, rows and columns (W, Ψx, Ψy) (Appendix A, Eqs. (A2)–(A7) before condensation).
    pub stiffness: [[f64; 3]; 3],
    /// I2 = ρh³/12 \[kg\] per unit area.
    pub rotary_inertia_kg: f64,
    /// ½·Af·(norm fraction): the strain energy is this times xᵀKx \[J per (N/m³·m²)\].
    pub energy_scale_m2: f64,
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
    /// The fluid's coupling of the modes, D = ρw·cw·𝓜⁻¹ \[1/s\], when the added mass is the full
    /// modal matrix 𝓜 ([`AddedMassModel::RayleighCoupled`]): the DAA1 equation is then
    /// ṗ = −D p − ρw cw V̇ + c Ṗi for the vector of modal pressures (Geers 1978,
    /// 𝓜 ṗ + ρw cw p = ρw cw 𝓜 u̇). `None`: each mode on its own, D = diag(Df).
    pub fluid_coupling: Option<DMatrix<f64>>,
    /// The rotations of each mode when the plate carries rotatory inertia (integrated as states
    /// by the exact scheme only); `None`: the paper's Appendix A, rotations condensed out.
    pub rotary: Option<Vec<RotaryMode>>,
    /// The plate is set in an infinite rigid baffle ([`ModalSystem::baffled`]): the total
    /// pressure is 2Pi + p with p the radiated pressure. `false`: the paper's isolated plate,
    /// total pressure Pi + p with p the scattered pressure of Eq. (5).
    pub baffle: bool,
    /// The von Kármán membrane when the plate is in large deflection
    /// ([`ModalSystem::with_membrane`]): each mode carries the restoring pressure g_k(W) of
    /// [`crate::model::membrane`] beside its linear stiffness. `None`: the paper's linear
    /// model.
    pub membrane: Option<std::sync::Arc<VonKarman>>,
    /// V_k(0) \[m/s\] per mode when the run starts in motion (the two-step approach's stage II,
    /// [`crate::model::two_step`]: the Taylor velocity projected on the modes); empty: at rest,
    /// W = V = 0 (Sec. 2.1).
    pub initial_velocity_m_per_s: Vec<f64>,
}

impl ModalSystem {
    /// Whether any mode carries structural damping ([`ModeCoefficients::structural_damping_per_s`]).
    pub fn structurally_damped(&self) -> bool {
        self.modes.iter().any(|m| m.structural_damping_per_s != 0.0)
    }

    /// ζ of the structural damping, read back from the first mode with a frequency (0 when
    /// undamped).
    pub fn structural_damping_ratio(&self) -> f64 {
        self.modes
            .iter()
            .find(|m| m.omega_sq_per_s2 > 0.0)
            .map_or(0.0, |m| {
                m.structural_damping_per_s / (2.0 * m.omega_sq_per_s2.sqrt())
            })
    }

    /// The spring-supported rigid plate of Sec. 2.1.
    pub fn rigid(fluid: Fluid, wave: IncidentWave, rigid: &RigidPlate) -> ModalSystem {
        ModalSystem {
            fluid,
            wave,
            areal_mass_kg_per_m2: rigid.areal_mass_kg_per_m2,
            modes: vec![ModeCoefficients {
                omega_sq_per_s2: rigid.areal_stiffness_n_per_m3 / rigid.areal_mass_kg_per_m2,
                load_coefficient: 1.0,
                incident_rate_coefficient: 1.0,
                initial_pressure_coefficient: 1.0,
                decay_rate_per_s: fluid.impedance_pa_s_per_m() / rigid.added_mass_kg_per_m2,
                strain_energy_per_w2: 0.5 * rigid.areal_stiffness_n_per_m3,
                structural_damping_per_s: 0.0,
            }],
            plate_modes: Vec::new(),
            probe: vec![1.0],
            fluid_coupling: None,
            rotary: None,
            baffle: false,
            membrane: None,
            initial_velocity_m_per_s: Vec::new(),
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

    /// The plate of Sec. 2.2 with its M × M odd modes.
    pub fn plate(
        fluid: Fluid,
        wave: IncidentWave,
        plate: &Plate,
        per_direction: u32,
        added_mass: AddedMassModel,
    ) -> ModalSystem {
        let plate_modes = plate.modes(per_direction);
        // The exact added mass is computed once for the whole mode set.
        let exact = matches!(
            added_mass,
            AddedMassModel::Rayleigh | AddedMassModel::RayleighCoupled
        )
        .then(|| {
            crate::model::fluid::rayleigh::modal_added_mass(&fluid, &plate.basis(), &plate_modes)
        });
        ModalSystem::plate_with(fluid, wave, plate, &plate_modes, added_mass, exact.as_ref())
    }

    /// The plate with the exact modal added mass `exact` already computed for its modes (they
    /// are the system's modes), for [`AddedMassModel::Rayleigh`] and
    /// [`AddedMassModel::RayleighCoupled`]; the other models ignore it.
    pub fn plate_with_exact_added_mass(
        fluid: Fluid,
        wave: IncidentWave,
        plate: &Plate,
        added_mass: AddedMassModel,
        exact: &ModalAddedMass,
    ) -> ModalSystem {
        ModalSystem::plate_with(fluid, wave, plate, &exact.modes, added_mass, Some(exact))
    }

    fn plate_with(
        fluid: Fluid,
        wave: IncidentWave,
        plate: &Plate,
        plate_modes: &[Mode],
        added_mass: AddedMassModel,
        exact: Option<&ModalAddedMass>,
    ) -> ModalSystem {
        let ms = plate.areal_mass_kg_per_m2();
        let basis = plate.basis();
        let exact = exact.filter(|_| {
            matches!(
                added_mass,
                AddedMassModel::Rayleigh | AddedMassModel::RayleighCoupled
            )
        });
        let plate_modes = plate_modes.to_vec();
        let rho_c = fluid.impedance_pa_s_per_m();
        let fluid_coupling = match (exact, added_mass.is_coupled()) {
            // 𝓜 is symmetric positive definite; should its factorization fail numerically, the
            // coupling is NaN and `check_finite` refuses the system.
            (Some(m), true) => Some(
                m.areal_kg_per_m2
                    .clone()
                    .cholesky()
                    .map(|c| c.inverse() * rho_c)
                    .unwrap_or_else(|| {
                        DMatrix::from_element(m.modes.len(), m.modes.len(), f64::NAN)
                    }),
            ),
            _ => None,
        };
        let omega_sq_and_k = plate.flexural_omega_sq_and_stiffness(&plate_modes, ms);
        let modes = plate_modes
            .iter()
            .zip(omega_sq_and_k)
            .enumerate()
            .map(|(index, (&mode, (omega_sq_per_s2, k)))| {
                let mf = match exact {
                    Some(m) => m.diagonal(index),
                    None => plate.added_mass_kg_per_m2(&fluid, mode, added_mass),
                };
                let decay_rate_per_s = match &fluid_coupling {
                    Some(d) => d[(index, index)],
                    None => rho_c / mf,
                };
                ModeCoefficients {
                    // With rotatory inertia, the flexural root in air (for the step rule and
                    // the summaries; the exact scheme integrates the rotations themselves).
                    omega_sq_per_s2,
                    load_coefficient: basis.uniform_load_coefficient(mode),
                    incident_rate_coefficient: basis.uniform_load_coefficient(mode),
                    initial_pressure_coefficient: basis.uniform_load_coefficient(mode),
                    decay_rate_per_s,
                    strain_energy_per_w2: 0.5 * k * plate.area_m2() * basis.norm_fraction(mode),
                    structural_damping_per_s: 2.0
                        * plate.structural_damping_ratio
                        * omega_sq_per_s2.max(0.0).sqrt(),
                }
            })
            .collect();
        let probe = plate_modes
            .iter()
            .map(|&m| basis.shape(m, plate.length_x_m / 2.0, plate.length_y_m / 2.0))
            .collect();
        let rotary = plate.rotary_inertia.then(|| {
            plate_modes
                .iter()
                .map(|&mode| RotaryMode {
                    stiffness: plate.navier_matrix(mode),
                    rotary_inertia_kg: plate.rotary_inertia_kg(),
                    energy_scale_m2: 0.5 * plate.area_m2() * basis.norm_fraction(mode),
                })
                .collect()
        });
        ModalSystem {
            fluid,
            wave,
            areal_mass_kg_per_m2: ms,
            modes,
            plate_modes,
            probe,
            fluid_coupling,
            rotary,
            baffle: false,
            membrane: None,
            initial_velocity_m_per_s: Vec::new(),
        }
    }

    /// The same plate set in an infinite rigid baffle: the baffle sustains the reflection of the
    /// incident wave, so the plate carries the blocked pressure 2Pi (incident plus reflected),
    /// and DAA1 (Geers 1978) applies to the pressure radiated by its motion alone,
    /// ṗ_r + Df p_r = −ρw cw V̇, p_r(0) = 0, total pressure 2Pi + p_r. Per mode: the load
    /// coefficient doubles, and Ṗi and the initial pressure leave the pressure equation. At
    /// t = 0⁺ the total pressure is 2P0 as for the isolated plate; at late times the isolated
    /// plate's scattered pressure relaxes to zero (total Pi) while the baffled plate keeps 2Pi.
    pub fn baffled(mut self) -> ModalSystem {
        for m in &mut self.modes {
            m.load_coefficient *= 2.0;
            m.incident_rate_coefficient = 0.0;
            m.initial_pressure_coefficient = 0.0;
        }
        self.baffle = true;
        self
    }

    /// The same plate in large deflection (von Kármán, [`crate::model::membrane`]) with the
    /// in-plane edge condition `edges`: the membrane of `plate`'s laminate over the system's
    /// modes. The linear part of every mode is unchanged.
    pub fn with_membrane(
        mut self,
        plate: &Plate,
        edges: InplaneEdges,
    ) -> Result<ModalSystem, MembraneError> {
        let membrane = VonKarman::new(
            &plate.basis(),
            &plate.laminate.membrane_stiffness(),
            &self.plate_modes,
            edges,
        )?;
        self.membrane = Some(std::sync::Arc::new(membrane));
        Ok(self)
    }

    /// The factor on Pi in the total pressure: 2 baffled (blocked pressure), 1 isolated.
    pub fn blocked_pressure_factor(&self) -> f64 {
        if self.baffle { 2.0 } else { 1.0 }
    }

    /// Taylor 2D: the plate's modes with Df = 0 (no added mass, plane-wave radiation only).
    pub fn taylor_plate(
        fluid: Fluid,
        wave: IncidentWave,
        plate: &Plate,
        per_direction: u32,
    ) -> ModalSystem {
        let mut s =
            ModalSystem::plate(fluid, wave, plate, per_direction, AddedMassModel::Greenspon);
        for m in &mut s.modes {
            m.decay_rate_per_s = 0.0;
        }
        s
    }

    /// Move the output point to (x, y) of `plate`.
    pub fn with_probe_at(mut self, plate: &Plate, x_m: f64, y_m: f64) -> ModalSystem {
        let basis = plate.basis();
        self.probe = self
            .plate_modes
            .iter()
            .map(|&m| basis.shape(m, x_m, y_m))
            .collect();
        self
    }

    /// "(m,n)" of mode `k`, or "(rigid)" for the rigid plate.
    pub fn mode_label(&self, k: usize) -> String {
        match self.plate_modes.get(k) {
            Some(m) => format!("({},{})", m.m, m.n),
            None => "(rigid)".into(),
        }
    }

    /// The fundamental ω \[rad/s\] (first mode).
    pub fn fundamental_omega_rad_per_s(&self) -> f64 {
        self.modes.first().map_or(0.0, |m| m.omega_sq_per_s2.sqrt())
    }

    /// The paper's step rule Δt ≤ π/(200ω) (Sec. 2.1), for the fundamental mode.
    pub fn paper_step_rule_s(&self) -> f64 {
        std::f64::consts::PI / (200.0 * self.fundamental_omega_rad_per_s())
    }
}
