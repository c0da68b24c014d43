//! The system's coefficients checked finite and in their physical range before any run.

use super::ModalSystem;

/// A coefficient of the system that is not a finite number in its physical range: the inputs
/// are outside what double precision can represent for this model.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error(
    "{quantity} of mode {mode} is {value}, not a finite number: the inputs are outside what double precision can represent for this model ({inputs})"
)]
pub struct NonFinite {
    pub quantity: &'static str,
    pub mode: String,
    pub value: f64,
    /// The inputs the quantity is computed from.
    pub inputs: &'static str,
}

impl ModalSystem {
    /// Every coefficient finite and in its physical range (ω² ≥ 0, Df ≥ 0, ms > 0): extreme but
    /// finite inputs can overflow or underflow them.
    pub fn check_finite(&self) -> Result<(), NonFinite> {
        let ms = self.areal_mass_kg_per_m2;
        if !(ms.is_finite() && ms > 0.0) {
            return Err(NonFinite {
                quantity: "the areal mass ms",
                mode: "(all)".into(),
                value: ms,
                inputs: "structure.density × thickness, or structure.areal_mass",
            });
        }
        let p0 = self.wave.peak_pressure_pa();
        let s = self.wave.exponent_per_s();
        if !(p0.is_finite() && s.is_finite()) {
            return Err(NonFinite {
                quantity: "the incident wave's peak pressure or decay rate",
                mode: "(all)".into(),
                value: if p0.is_finite() { s } else { p0 },
                inputs: "[load]",
            });
        }
        if let Some(d) = &self.fluid_coupling
            && let Some(bad) = d.iter().find(|x| !x.is_finite())
        {
            return Err(NonFinite {
                quantity: "the fluid coupling ρw·cw·𝓜⁻¹",
                mode: "(all)".into(),
                value: *bad,
                inputs: "the plate's dimensions and modes (the exact added-mass matrix)",
            });
        }
        for (k, m) in self.modes.iter().enumerate() {
            let checks: [(&'static str, f64, &'static str, bool); 4] = [
                (
                    "ω² (the squared natural frequency)",
                    m.omega_sq_per_s2,
                    "structure lengths, thickness, moduli and density",
                    m.omega_sq_per_s2 >= 0.0,
                ),
                (
                    "Df = ρw·cw/Mf",
                    m.decay_rate_per_s,
                    "[fluid] and the added mass (structure lengths, structure.added_mass)",
                    m.decay_rate_per_s >= 0.0,
                ),
                (
                    "the load coefficient",
                    m.load_coefficient,
                    "the mode numbers",
                    true,
                ),
                (
                    "the strain energy coefficient",
                    m.strain_energy_per_w2,
                    "structure lengths, thickness and moduli",
                    true,
                ),
            ];
            for (quantity, value, inputs, in_range) in checks {
                if !value.is_finite() || !in_range {
                    return Err(NonFinite {
                        quantity,
                        mode: self.mode_label(k),
                        value,
                        inputs,
                    });
                }
            }
        }
        Ok(())
    }
}
