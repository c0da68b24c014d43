//! The one builder of a scenario's modal system ([`SystemSpec`]), for `simulate` and for every
//! point of `sweep`.

use super::{ModalSystem, RigidPlate, Structure};
use crate::model::fluid::Fluid;
use crate::model::fluid::added_mass::AddedMassModel;
use crate::model::fluid::rayleigh::ModalAddedMass;
use crate::model::load::incident::IncidentWave;
use crate::model::membrane::{InplaneEdges, MembraneError};
use crate::model::plate::Plate;

/// A structure as a system is built from it: the rigid plate, or a plate with its modes and
/// added mass (borrowed: a `sweep` builds every point's system from one plate).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum StructureRef<'a> {
    Rigid(&'a RigidPlate),
    Plate {
        plate: &'a Plate,
        modes_per_direction: u32,
        added_mass: AddedMassModel,
    },
}

impl<'a> From<&'a Structure> for StructureRef<'a> {
    fn from(s: &'a Structure) -> StructureRef<'a> {
        match s {
            Structure::Rigid(r) => StructureRef::Rigid(r),
            Structure::Plate {
                plate,
                modes_per_direction,
                added_mass,
            } => StructureRef::Plate {
                plate,
                modes_per_direction: *modes_per_direction,
                added_mass: *added_mass,
            },
        }
    }
}

/// Everything a run's modal system is built from but its load: the one builder of the system
/// of a scenario, for `simulate` and for every point of `sweep` ([`SystemSpec::build`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SystemSpec<'a> {
    pub fluid: Fluid,
    pub structure: StructureRef<'a>,
    /// Set in an infinite rigid baffle ([`ModalSystem::baffled`]).
    pub baffle: bool,
    /// The von Kármán membrane with these in-plane edges ([`ModalSystem::with_membrane`]).
    pub large_deflection: Option<InplaneEdges>,
}

impl SystemSpec<'_> {
    /// The system under `wave`; `exact` is the plate's exact added-mass matrix when it is
    /// already computed (a `sweep` computes it once for all its points; `None`: computed here
    /// when the added-mass model needs it).
    pub fn build(
        &self,
        wave: IncidentWave,
        exact: Option<&ModalAddedMass>,
    ) -> Result<ModalSystem, MembraneError> {
        let system = match (self.structure, exact) {
            (StructureRef::Rigid(r), _) => ModalSystem::rigid(self.fluid, wave, r),
            (
                StructureRef::Plate {
                    plate, added_mass, ..
                },
                Some(exact),
            ) => {
                ModalSystem::plate_with_exact_added_mass(self.fluid, wave, plate, added_mass, exact)
            }
            (
                StructureRef::Plate {
                    plate,
                    modes_per_direction,
                    added_mass,
                },
                None,
            ) => ModalSystem::plate(self.fluid, wave, plate, modes_per_direction, added_mass),
        };
        let system = if self.baffle {
            system.baffled()
        } else {
            system
        };
        match (self.large_deflection, self.structure) {
            (Some(edges), StructureRef::Plate { plate, .. }) => system.with_membrane(plate, edges),
            _ => Ok(system),
        }
    }
}
