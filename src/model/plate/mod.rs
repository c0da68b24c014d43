//! The rectangular FSDT plate of Sec. 2.2: geometry, section, areal mass, its support and
//! readings, and the modal quantities (Kmn, ωmn, Mf_mn) every model shares; the shape functions
//! and modal factors come from its [`Basis`].

pub mod basis;
pub mod laminate;
pub mod navier;

use crate::model::fluid::Fluid;
use crate::model::fluid::added_mass::{AddedMassModel, areal_added_mass_kg_per_m2};
use crate::model::plate::basis::{Basis, RotationsPerDeflection, Support};
pub use crate::model::plate::basis::{Mode, odd_modes};
use crate::model::plate::laminate::{Laminate, SectionStiffness};
use crate::model::plate::navier::{
    Wavenumbers, flexural_omega_sq_with_rotary_inertia, modal_stiffness_n_per_m3,
};
use crate::model::readings::Reading;
use std::f64::consts::PI;

/// Largest w_max/h for which the linear (small-deflection) theory holds, Sec. 5.1: "the current
/// analytical (DAA1) results correlate well with those of LS-DYNA/USA (DAA1) up to
/// w_max/h ≤ 0.5".
pub const SMALL_DEFLECTION_LIMIT: f64 = 0.5;

/// Smallest τ/T0 (T0 = [`Plate::reference_period_t0_s`]) at which the paper finds DAA1 without
/// cavitation reliable for a plate, Sec. 5.2.2 and Fig. 10: it "works quite well for the region
/// bounded by τ/T0 ≥ 2.1"; below it cavitation, which the plate model does not carry, starts
/// to matter.
pub const MIN_DECAY_OVER_T0: f64 = 2.1;

/// A rectangular FSDT plate of size a × b (x, y), uniform density, layered section, with its
/// edge support and the readings of the paper's ambiguous formulas it is evaluated under.
#[derive(Debug, Clone, PartialEq)]
pub struct Plate {
    pub length_x_m: f64,
    pub length_y_m: f64,
    pub density_kg_per_m3: f64,
    pub laminate: Laminate,
    /// Shear correction factor k_s applied to A44, A55 (5/6 in the paper).
    pub shear_correction: f64,
    pub support: Support,
    /// The readings of Eqs. (A6), (26), (28) (the defaults are those Table 3 supports).
    pub reading: Reading,
    /// Include the rotatory inertia I2 = ρh³/12 of the FSDT rotations (Mindlin; Appendix A
    /// omits it, so the paper's model is `false`).
    pub rotary_inertia: bool,
    /// The modal viscous damping ratio ζ of the structure, the same for every mode (beyond the
    /// paper, whose plate is undamped: 0). Each mode's equation gains 2ζω_k·Ẇ_k with ω_k its
    /// in-air frequency ([`crate::model::daa1::ModeCoefficients::structural_damping_per_s`]).
    pub structural_damping_ratio: f64,
}

impl Plate {
    /// A simply-supported plate under the default readings.
    pub fn new(
        length_x_m: f64,
        length_y_m: f64,
        density_kg_per_m3: f64,
        laminate: Laminate,
        shear_correction: f64,
    ) -> Plate {
        Plate {
            length_x_m,
            length_y_m,
            density_kg_per_m3,
            laminate,
            shear_correction,
            support: Support::SimplySupported,
            reading: Reading::default(),
            rotary_inertia: false,
            structural_damping_ratio: 0.0,
        }
    }

    /// The same plate with or without rotatory inertia.
    pub fn with_rotary_inertia(mut self, rotary_inertia: bool) -> Plate {
        self.rotary_inertia = rotary_inertia;
        self
    }

    /// The same plate with the modal structural damping ratio ζ (0: the paper's undamped plate).
    pub fn with_structural_damping(mut self, ratio: f64) -> Plate {
        self.structural_damping_ratio = ratio;
        self
    }

    /// I2 = ρh³/12 \[kg\], the rotatory inertia per unit area (uniform density).
    pub fn rotary_inertia_kg(&self) -> f64 {
        self.density_kg_per_m3 * self.thickness_m().powi(3) / 12.0
    }

    /// ω² \[1/s²\] of the flexural mode with the translational areal mass m0 (ms in air,
    /// ms + Mf in water): Kmn/m0 (Eq. 18) as in the paper, or with rotatory inertia the lowest
    /// root of the 3 × 3 Navier problem ([`flexural_omega_sq_with_rotary_inertia`]).
    pub fn flexural_omega_sq(&self, mode: Mode, translational_mass_kg_per_m2: f64) -> f64 {
        self.flexural_omega_sq_of(&self.section(), mode, translational_mass_kg_per_m2)
    }

    /// [`Plate::flexural_omega_sq`] and [`Plate::modal_stiffness_n_per_m3`] of many modes, the
    /// section stiffnesses computed once: (ω², Kmn) per mode.
    pub fn flexural_omega_sq_and_stiffness(
        &self,
        modes: &[Mode],
        translational_mass_kg_per_m2: f64,
    ) -> Vec<(f64, f64)> {
        let section = self.section();
        modes
            .iter()
            .map(|&mode| {
                (
                    self.flexural_omega_sq_of(&section, mode, translational_mass_kg_per_m2),
                    self.modal_stiffness_of(&section, mode),
                )
            })
            .collect()
    }

    fn flexural_omega_sq_of(
        &self,
        section: &SectionStiffness,
        mode: Mode,
        translational_mass_kg_per_m2: f64,
    ) -> f64 {
        if !self.rotary_inertia {
            return self.modal_stiffness_of(section, mode) / translational_mass_kg_per_m2;
        }
        match self.support {
            Support::SimplySupported => flexural_omega_sq_with_rotary_inertia(
                section,
                self.wavenumbers(mode),
                self.reading.twist_coupling,
                translational_mass_kg_per_m2,
                self.rotary_inertia_kg(),
            ),
        }
    }

    /// The wavenumbers of a sine mode of this plate's basis, for the Navier stiffness.
    fn wavenumbers(&self, mode: Mode) -> Wavenumbers {
        let (alpha_per_m, beta_per_m) = self.basis().wavenumbers(mode);
        Wavenumbers {
            alpha_per_m,
            beta_per_m,
        }
    }

    /// The same plate under other readings.
    pub fn with_reading(mut self, reading: Reading) -> Plate {
        self.reading = reading;
        self
    }

    /// The plate's modes of `per_direction` terms per direction ([`Basis::modes`]).
    pub fn modes(&self, per_direction: u32) -> Vec<Mode> {
        self.basis().modes(per_direction)
    }

    /// The modal basis of this plate's support.
    pub fn basis(&self) -> Basis {
        Basis {
            support: self.support,
            length_x_m: self.length_x_m,
            length_y_m: self.length_y_m,
        }
    }

    pub fn thickness_m(&self) -> f64 {
        self.laminate.thickness_m()
    }

    /// ms = ρs·h \[kg/m²\].
    pub fn areal_mass_kg_per_m2(&self) -> f64 {
        self.density_kg_per_m3 * self.thickness_m()
    }

    pub fn section(&self) -> SectionStiffness {
        self.laminate.section_stiffness(self.shear_correction)
    }

    /// Area of the wetted face, Af = ab \[m²\].
    pub fn area_m2(&self) -> f64 {
        self.length_x_m * self.length_y_m
    }

    /// Kmn \[N/m³\], Eq. (A1) for the simply-supported plate.
    pub fn modal_stiffness_n_per_m3(&self, mode: Mode) -> f64 {
        self.modal_stiffness_of(&self.section(), mode)
    }

    fn modal_stiffness_of(&self, section: &SectionStiffness, mode: Mode) -> f64 {
        match self.support {
            Support::SimplySupported => modal_stiffness_n_per_m3(
                section,
                self.wavenumbers(mode),
                self.reading.twist_coupling,
            ),
        }
    }

    /// The 3 × 3 Navier stiffness of a mode, rows (W, Ψx, Ψy) (Eqs. (A2)–(A7)).
    pub fn navier_matrix(&self, mode: Mode) -> [[f64; 3]; 3] {
        self.navier_matrix_of(&self.section(), mode)
    }

    fn navier_matrix_of(&self, section: &SectionStiffness, mode: Mode) -> [[f64; 3]; 3] {
        match self.support {
            Support::SimplySupported => crate::model::plate::navier::navier_matrix(
                section,
                self.wavenumbers(mode),
                self.reading.twist_coupling,
            ),
        }
    }

    /// The rotations per unit deflection (Ψx, Ψy) = R_mn·W_mn of a mode, condensed from its
    /// Navier matrix with the plate's `section` (Eq. (A1)).
    pub fn rotations_per_deflection(
        &self,
        section: &SectionStiffness,
        mode: Mode,
    ) -> RotationsPerDeflection {
        let k = self.navier_matrix_of(section, mode);
        let (x_per_m, y_per_m) = crate::model::plate::navier::rotations_per_deflection(&k);
        RotationsPerDeflection { x_per_m, y_per_m }
    }

    /// Mf_mn \[kg/m²\], Eq. (26) or (28).
    pub fn added_mass_kg_per_m2(&self, fluid: &Fluid, mode: Mode, model: AddedMassModel) -> f64 {
        areal_added_mass_kg_per_m2(fluid, &self.basis(), mode, model, &self.reading)
    }

    /// In-air natural frequency f = √(Kmn/ms)/2π \[Hz\], Eq. (18) (with rotatory inertia when
    /// the plate has it).
    pub fn frequency_in_air_hz(&self, mode: Mode) -> f64 {
        self.flexural_omega_sq(mode, self.areal_mass_kg_per_m2())
            .sqrt()
            / (2.0 * PI)
    }

    /// The paper's reference time T0 = 1/(4 f0) \[s\], f0 the in-air fundamental frequency
    /// (Sec. 3.3: "T0 = 1/(4f0) = 86 µs"; the τ/T0 axis of Fig. 10 and the bound
    /// [`MIN_DECAY_OVER_T0`] of Sec. 5.2.2 use it).
    pub fn reference_period_t0_s(&self) -> f64 {
        1.0 / (4.0 * self.frequency_in_air_hz(Mode { m: 1, n: 1 }))
    }

    /// In-water natural frequency f = √(Kmn/(ms + Mf_mn))/2π \[Hz\] (the wetted frequency of (C2)).
    pub fn frequency_in_water_hz(&self, fluid: &Fluid, mode: Mode, model: AddedMassModel) -> f64 {
        let mass = self.areal_mass_kg_per_m2() + self.added_mass_kg_per_m2(fluid, mode, model);
        self.flexural_omega_sq(mode, mass).sqrt() / (2.0 * PI)
    }
}

/// In-air and in-water frequencies of one mode, the `modes` command's row.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ModeFrequencies {
    pub mode: Mode,
    pub f_air_hz: f64,
    pub f_water_greenspon_hz: f64,
    pub f_water_improved_hz: f64,
    /// With the exact added mass of each mode on its own (the diagonal of the Rayleigh matrix).
    pub f_water_rayleigh_hz: f64,
}

/// Frequencies of the M × M odd modes (Table 3 layout for M = 2).
pub fn mode_frequencies(plate: &Plate, fluid: &Fluid, per_direction: u32) -> Vec<ModeFrequencies> {
    let modes = plate.modes(per_direction);
    // The exact uncoupled added mass of the whole set at once (one grid for all modes; its
    // diagonal only).
    let exact = crate::model::fluid::rayleigh::diagonal_added_mass(fluid, &plate.basis(), &modes);
    let ms = plate.areal_mass_kg_per_m2();
    modes
        .into_iter()
        .enumerate()
        .map(|(k, mode)| ModeFrequencies {
            mode,
            f_water_rayleigh_hz: plate.flexural_omega_sq(mode, ms + exact[k]).sqrt() / (2.0 * PI),
            f_air_hz: plate.frequency_in_air_hz(mode),
            f_water_greenspon_hz: plate.frequency_in_water_hz(
                fluid,
                mode,
                AddedMassModel::Greenspon,
            ),
            f_water_improved_hz: plate.frequency_in_water_hz(
                fluid,
                mode,
                AddedMassModel::PAPER_IMPROVED,
            ),
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn steel(a: f64, b: f64) -> Plate {
        crate::model::fixtures::steel_plate(a, b)
    }

    #[test]
    fn isotropic_square_plate_has_degenerate_13_31_pair() {
        let p = steel(0.1, 0.1);
        let f13 = p.frequency_in_air_hz(Mode { m: 1, n: 3 });
        let f31 = p.frequency_in_air_hz(Mode { m: 3, n: 1 });
        crate::assert_rel!(f13, f31, 1e-12);
    }

    #[test]
    fn swapping_sides_swaps_mode_indices() {
        let (p, q) = (steel(0.1, 0.25), steel(0.25, 0.1));
        let f = |pl: &Plate, m, n| {
            pl.frequency_in_water_hz(&Fluid::SEA_WATER, Mode { m, n }, AddedMassModel::Greenspon)
        };
        crate::assert_rel!(f(&p, 1, 3), f(&q, 3, 1), 1e-12);
    }

    #[test]
    fn water_lowers_every_frequency() {
        let p = steel(0.4, 0.4);
        for row in mode_frequencies(&p, &Fluid::SEA_WATER, 3) {
            assert!(
                row.f_water_improved_hz < row.f_air_hz && row.f_water_greenspon_hz < row.f_air_hz,
                "{row:?}"
            );
        }
    }
}
