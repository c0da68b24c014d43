//! The TOML sections of a scenario and their translation into model types, each value checked
//! for finiteness and range ([`super::ranges`]) with the field named in every error.
//!
//! The file is read in two passes (see [`super::Scenario::parse`]); this module holds the typed
//! shells of the second pass.

use super::ranges::*;
use super::{FluidModel, Scenario, Strength, TntCharge};
use crate::error::InputError;
use crate::model::daa1::{RigidPlate, Structure};
use crate::model::fluid::Fluid;
use crate::model::fluid::added_mass::AddedMassModel;
use crate::model::load::incident::IncidentWave;
use crate::model::load::similitude::SimilitudeConstants;
use crate::model::membrane::InplaneEdges;
use crate::model::plate::Plate;
use crate::model::plate::laminate::{Lamina, Laminate};
use crate::model::two_step::Approach;
use crate::schemes::Scheme;
use crate::simulate::Solver;
use crate::sweep::{Spacing, SweepAxis, SweepGrid};
use serde::Deserialize;
use std::path::Path;

mod load;
mod material;
mod solver;
mod structure;
mod sweep;

pub(super) use load::{ExponentialLoad, StepLoad, TntLoad};
use material::{IsotropicMaterial, LaminateMaterial};
use solver::{RawSolver, check_approach, parse_approach, parse_solver};
use structure::{PlateSection, RigidSection};
use sweep::{RawSweep, parse_sweep};

// The file is read in two passes: first as a plain TOML table to find the `kind` of each tagged
// section, then into the typed shell of exactly those kinds, so that every error (unknown key,
// wrong type, missing key) is reported by the TOML parser with its line, column and key.

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct Shell<L, S> {
    fluid: Option<RawFluid>,
    load: Option<L>,
    structure: Option<S>,
    solver: Option<RawSolver>,
    sweep: Option<RawSweep>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct RawFluid {
    density: Option<f64>,
    sound_speed: Option<f64>,
    model: Option<String>,
}

/// A section that is absent from the file (its `Option` is always `None`).
#[derive(Debug, Deserialize)]
pub(super) struct Absent {}

pub(super) trait LoadSection: serde::de::DeserializeOwned {
    fn build(self, v: &Validator) -> Result<IncidentWave, InputError>;
    /// The charge of a TNT load (`None` for the other kinds).
    fn charge(&self) -> Option<TntCharge> {
        None
    }
}

pub(super) trait StructureSection: serde::de::DeserializeOwned {
    fn build(self, v: &Validator) -> Result<Structure, InputError>;
    /// `structure.baffle`: the plate set in an infinite rigid baffle (default false).
    fn baffle(&self) -> bool {
        false
    }
    /// Whether the section states the water-added mass (a rigid plate always does).
    fn states_added_mass(&self) -> bool {
        true
    }
    /// `structure.length_x`, `length_y` of a rigid plate (needed by the exact acoustics only).
    fn rigid_size(&self, _v: &Validator) -> Result<Option<(f64, f64)>, InputError> {
        Ok(None)
    }
    /// The material's strength, for a plate.
    fn strength(&self, _v: &Validator) -> Result<Option<Strength>, InputError> {
        Ok(None)
    }
    /// `structure.large_deflection` with its `inplane_edges` (`None`: the linear model).
    fn large_deflection(&self, _v: &Validator) -> Result<Option<InplaneEdges>, InputError> {
        Ok(None)
    }
}

pub(super) trait MaterialSection: serde::de::DeserializeOwned {
    fn build(self, v: &Validator) -> Result<Laminate, InputError>;
    /// What the stress output knows of the material.
    fn strength(&self, v: &Validator) -> Result<Strength, InputError>;
}

/// A number as a user would write it: plain for ordinary magnitudes, in exponent form for the
/// very small and very large (`1e-300`, not 300 zeros).
fn show(v: f64) -> String {
    if v == 0.0 || !v.is_finite() || (1e-4..1e16).contains(&v.abs()) {
        v.to_string()
    } else {
        format!("{v:e}")
    }
}

pub(super) struct Validator<'a> {
    pub(super) file: &'a Path,
}

impl Validator<'_> {
    pub(super) fn err(&self, field: &str, value: impl ToString, expected: &str) -> InputError {
        InputError::Field {
            file: self.file.to_path_buf(),
            field: field.to_string(),
            value: value.to_string(),
            expected: expected.to_string(),
        }
    }
    fn finite(&self, field: &str, v: f64) -> Result<f64, InputError> {
        if v.is_finite() {
            Ok(v)
        } else {
            Err(self.err(field, show(v), "a finite number"))
        }
    }
    fn positive(&self, field: &str, v: f64) -> Result<f64, InputError> {
        let v = self.finite(field, v)?;
        if v > 0.0 {
            Ok(v)
        } else {
            Err(self.err(field, show(v), "a number > 0"))
        }
    }
    fn non_negative(&self, field: &str, v: f64) -> Result<f64, InputError> {
        let v = self.finite(field, v)?;
        if v >= 0.0 {
            Ok(v)
        } else {
            Err(self.err(field, show(v), "a number ≥ 0"))
        }
    }
    /// A value > 0 (≥ 0 when the range starts at 0) within `range`.
    fn within(&self, field: &str, v: f64, range: Range) -> Result<f64, InputError> {
        let v = if range.lo == 0.0 {
            self.non_negative(field, v)?
        } else {
            self.positive(field, v)?
        };
        if (range.lo..=range.hi).contains(&v) {
            Ok(v)
        } else {
            Err(self.err(
                field,
                show(v),
                &format!(
                    "a value from {:e} to {:e} {} ({})",
                    range.lo, range.hi, range.unit, range.reason
                ),
            ))
        }
    }
}

pub(super) fn parse_structure_kind<L: LoadSection>(
    file: &Path,
    text: &str,
    table: toml::Table,
    v: &Validator,
    structure: Option<&str>,
    material: Option<&str>,
) -> Result<Scenario, InputError> {
    match (structure, material) {
        (Some("rigid"), _) => parse_typed::<L, RigidSection>(file, text, table, v),
        (Some("plate"), Some("isotropic")) => {
            parse_typed::<L, PlateSection<IsotropicMaterial>>(file, text, table, v)
        }
        (Some("plate"), _) => {
            parse_typed::<L, PlateSection<LaminateMaterial>>(file, text, table, v)
        }
        _ => parse_typed::<L, Absent>(file, text, table, v),
    }
}

/// `text`, already parsed into `table` for its kinds, as the typed sections. The table is
/// deserialized directly (the text is not parsed a second time); only if that fails is the text
/// parsed again, for the error message with its line, column and excerpt of the file.
fn parse_typed<L: LoadSection, S: StructureSection>(
    file: &Path,
    text: &str,
    table: toml::Table,
    v: &Validator,
) -> Result<Scenario, InputError> {
    let raw: Shell<L, S> = match table.try_into() {
        Ok(raw) => raw,
        Err(_) => toml::from_str(text).map_err(|e| InputError::Malformed {
            file: file.to_path_buf(),
            message: e.to_string().trim_end().to_string(),
        })?,
    };
    let fluid_model = match raw.fluid.as_ref().and_then(|f| f.model.as_deref()) {
        None | Some("daa1") => FluidModel::Daa1,
        Some("retarded") => FluidModel::Retarded,
        Some(other) => return Err(v.err("fluid.model", other, "\"daa1\" or \"retarded\"")),
    };
    let rigid_size_m = match raw.structure.as_ref() {
        Some(s) => s.rigid_size(v)?,
        None => None,
    };
    let strength = match raw.structure.as_ref() {
        Some(s) => s.strength(v)?,
        None => None,
    };
    let large_deflection = match raw.structure.as_ref() {
        Some(s) => s.large_deflection(v)?,
        None => None,
    };
    let fluid = match raw.fluid {
        None => Fluid::SEA_WATER,
        Some(f) => Fluid {
            density_kg_per_m3: v.within(
                "fluid.density",
                f.density.unwrap_or(1025.0),
                FLUID_DENSITY_KG_PER_M3,
            )?,
            sound_speed_m_per_s: v.within(
                "fluid.sound_speed",
                f.sound_speed.unwrap_or(1500.0),
                SOUND_SPEED_M_PER_S,
            )?,
        },
    };
    // What the exact acoustics does not use, said once as a warning ([`Scenario::warnings`]).
    let mut unused_by_retarded = Vec::new();
    if fluid_model == FluidModel::Retarded
        && raw.solver.as_ref().is_some_and(|s| s.scheme.is_some())
    {
        unused_by_retarded.push("solver.scheme");
    }
    let baffle = raw.structure.as_ref().is_some_and(StructureSection::baffle);
    let added_mass_missing = raw
        .structure
        .as_ref()
        .is_some_and(|s| !s.states_added_mass());
    let structure = raw.structure.map(|s| s.build(v)).transpose()?;
    if large_deflection.is_some()
        && let Some(Structure::Plate { plate, .. }) = &structure
        && let Err(e) =
            crate::model::membrane::MembraneCompliance::of(&plate.laminate.membrane_stiffness())
    {
        return Err(v.err(
            "structure.material.angles_deg",
            format!("{:?}", plate.laminate.angles_deg),
            &format!("a stack the large-deflection model covers with structure.large_deflection = true: {e}"),
        ));
    }
    if large_deflection.is_some() && fluid_model == FluidModel::Retarded {
        return Err(v.err(
            "structure.large_deflection",
            "true",
            "false with fluid.model = \"retarded\" (the exact acoustics drives the linear plate)",
        ));
    }
    if fluid_model == FluidModel::Retarded && matches!(structure, Some(Structure::Rigid(_))) {
        // A rigid plate's areal added mass (a required field of its section).
        unused_by_retarded.push("structure.added_mass");
    }
    let approach = parse_approach(v, raw.solver.as_ref())?;
    let scenario = Scenario {
        file: file.to_path_buf(),
        approach,
        unused_by_retarded,
        added_mass_missing,
        fluid,
        tnt: raw.load.as_ref().and_then(LoadSection::charge),
        baffle,
        large_deflection,
        fluid_model,
        rigid_size_m,
        strength,
        load: raw.load.map(|l| l.build(v)).transpose()?,
        structure,
        solver: raw
            .solver
            .map(|s| parse_solver(v, s, fluid_model))
            .transpose()?,
        sweep: raw.sweep.map(|s| parse_sweep(v, s)).transpose()?,
    };
    check_approach(v, approach, &scenario)?;
    Ok(scenario)
}

fn absent_error(v: &Validator, what: &str) -> InputError {
    InputError::Malformed {
        file: v.file.to_path_buf(),
        message: format!("internal: section [{what}] parsed as absent"),
    }
}

impl LoadSection for Absent {
    fn build(self, v: &Validator) -> Result<IncidentWave, InputError> {
        Err(absent_error(v, "load"))
    }
}

impl StructureSection for Absent {
    fn build(self, v: &Validator) -> Result<Structure, InputError> {
        Err(absent_error(v, "structure"))
    }
}
