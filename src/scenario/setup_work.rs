//! The set-up phases refused before they run for minutes (the exact added mass, the wet
//! eigenproblem, the coupled exponential).

use super::*;

impl Scenario {
    /// Refuse a set-up phase that would run for minutes before the first result: the exact
    /// added mass ([`crate::model::fluid::rayleigh::work_estimate`]), the wet eigenproblem of
    /// `modes --coupled` and the dense exponential of a coupled run, estimated from the mode
    /// count before any of it starts, the estimate in the message.
    pub fn check_setup_work(&self, purpose: SetupFor) -> Result<(), InputError> {
        use crate::model::fluid::added_mass::AddedMassModel;
        let Some(Structure::Plate {
            plate,
            modes_per_direction,
            added_mass,
        }) = &self.structure
        else {
            return Ok(());
        };
        let modes = plate.modes(*modes_per_direction);
        let n = modes.len() as f64;
        let states = if plate.rotary_inertia { 3.0 * n } else { n };
        let exact = matches!(
            added_mass,
            AddedMassModel::Rayleigh | AddedMassModel::RayleighCoupled
        );
        let (work, what) = match purpose {
            SetupFor::Modes => (
                crate::model::fluid::rayleigh::work_estimate(&modes, false),
                "the exact uncoupled added mass of every mode",
            ),
            SetupFor::ModesCoupled => (
                crate::model::fluid::rayleigh::work_estimate(&modes, true) + 30.0 * states.powi(3),
                "the full exact added-mass matrix and the wet eigenproblem",
            ),
            SetupFor::Run if *added_mass == AddedMassModel::RayleighCoupled => (
                crate::model::fluid::rayleigh::work_estimate(&modes, true)
                    + 30.0 * (if plate.rotary_inertia { 7.0 } else { 3.0 } * n).powi(3),
                "the full exact added-mass matrix and the coupled system's matrix exponential",
            ),
            SetupFor::Run if exact => (
                crate::model::fluid::rayleigh::work_estimate(&modes, true),
                "the exact added-mass matrix",
            ),
            SetupFor::Run => return Ok(()),
        };
        let too_many = |expected: String| InputError::Field {
            file: self.file.clone(),
            field: "structure.modes".into(),
            value: modes_per_direction.to_string(),
            expected,
        };
        let bytes = crate::model::fluid::rayleigh::memory_estimate_bytes(
            &modes,
            purpose != SetupFor::Modes,
        );
        if bytes > MAX_SETUP_BYTES {
            return Err(too_many(format!(
                "fewer modes: the exact added mass of {} modes needs a grid of {bytes:.1e} bytes, more than the limit of {MAX_SETUP_BYTES:.0e}; lower structure.modes",
                modes.len()
            )));
        }
        if work > MAX_SETUP_WORK {
            return Err(too_many(format!(
                "fewer modes: {what} for {} modes would take about {work:.1e} multiply–adds before the first result, more than the limit of {MAX_SETUP_WORK:.0e} (about a minute and a half); lower structure.modes{}",
                modes.len(),
                if exact && purpose == SetupFor::Run {
                    ", or use added_mass = \"greenspon\" or \"improved\" (closed forms)"
                } else {
                    ""
                }
            )));
        }
        Ok(())
    }
}

/// Most multiply–adds of a set-up phase before the first result (about 10⁹ a second on one
/// core here: a minute and a half).
pub const MAX_SETUP_WORK: f64 = 1e11;

/// Most memory \[bytes\] the exact added mass's grid may take (a quarter of this 24 GiB
/// machine's memory, so a typing slip in `modes` cannot exhaust it).
pub const MAX_SETUP_BYTES: f64 = 4e9;

/// Which set-up [`Scenario::check_setup_work`] estimates.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum SetupFor {
    /// `modes`: closed forms and the exact uncoupled added mass.
    Modes,
    /// `modes --coupled`.
    ModesCoupled,
    /// `simulate` and `sweep`: the modal system.
    Run,
}
