//! Scenario files (TOML, SI units): the user's own fluid, load, structure and solver.
//! One parser serves `modes` (which reads only `\[fluid\]` and a `\[structure\]` of kind "plate")
//! and `simulate` (which needs all four sections). Unknown or misspelt keys are errors naming
//! the key; every value is checked for finiteness and range, and errors name file, field and
//! value.
//!
//! ```toml
//! [fluid]        # optional: density = 1025, sound_speed = 1500, model = "daa1" | "retarded"
//!                #   ("retarded": exact acoustics of the baffled structure: a rigid plate
//!                #   with length_x, length_y, cavitation allowed, or a plate with modes ≤ 6,
//!                #   no rotary inertia)
//! [load]         # kind = "exponential" (peak_pressure, decay_time) | "step" (peak_pressure)
//!                # | "tnt" (charge_mass [kg], standoff [m]; Eq. (2), Reid 1996 constants)
//! [structure]    # kind = "rigid" (areal_mass, areal_stiffness, added_mass)
//!                # | "plate" (length_x, length_y, density, modes, added_mass = "greenspon" |
//!                #   "improved" | "rayleigh" | "rayleigh_coupled" (DAA1 runs only: `modes` and the
//!                #   exact acoustics need none), rotary_inertia = false, damping_ratio = 0
//!                #   (modal viscous ζ, scheme "exact"),
//!                #   shear_correction = 5/6, material = { kind = "isotropic", youngs_modulus,
//!                #   poisson_ratio, thickness, yield_stress (optional) } | { kind = "laminate", e1,
//!                #   e2, nu12, g12, g13, g23, ply_thickness, angles_deg = [...], optional strengths
//!                #   xt, xc, yt, yc, s12 (all or none), s23, interlaminar_shear (the
//!                #   delamination index of the transverse shear), failure_criterion = "tsai_wu" |
//!                #   "max_stress" | "tsai_hill" | "hashin" (for `simulate --stresses`) }), large_deflection =
//!                #   false (true: the von Kármán membrane, with inplane_edges = "immovable" |
//!                #   "movable", scheme "exact"); either kind: baffle = false (true: set in an
//!                #   infinite rigid baffle)
//! [solver]       # scheme = "nsfd" | "rk4" | "exact", time_step (s, or "auto"), duration,
//!                # cavitation = false, output_every = 1 (or output_interval with "auto")
//! [sweep]        # optional, for `sweep`: charge_mass = { from, to, points, spacing = "log" |
//!                #   "linear" } [kg], standoff = { … } [m]
//! ```

mod ranges;
mod sections;
mod setup_work;
mod sweep_inputs;
mod warnings;
pub use setup_work::{MAX_SETUP_BYTES, MAX_SETUP_WORK, SetupFor};

pub use ranges::*;

use crate::error::InputError;
use crate::model::daa1::Structure;
use crate::model::fluid::Fluid;
use crate::model::load::incident::IncidentWave;
use crate::model::plate::Plate;
use crate::simulate::Solver;
use sections::{Absent, ExponentialLoad, StepLoad, TntLoad, Validator, parse_structure_kind};
use std::path::{Path, PathBuf};

/// A plate material's strength, as far as the stress output uses it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Strength {
    /// An isotropic plate: von Mises stresses, and the first yield when `yield_stress` is given.
    Isotropic { yield_stress_pa: Option<f64> },
    /// A laminate: ply stresses, and the failure index of `criterion` when the strengths are
    /// given.
    Laminate {
        strengths: Option<crate::model::stress::failure::LaminaStrengths>,
        criterion: crate::model::stress::failure::FailureCriterion,
    },
}

/// The fluid model of a scenario (`[fluid] model`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum FluidModel {
    /// DAA1, Eq. (5) (Geers 1978).
    Daa1,
    /// Exact linear acoustics of the baffled rigid plate or plate (`model = "retarded"`).
    Retarded,
}

/// What `fluid.model = "retarded"` integrates: the baffled rigid plate of known size, or the
/// baffled plate with its M × M odd modes.
#[derive(Debug, Clone, PartialEq)]
pub enum RetardedStructure {
    Rigid {
        rigid: crate::model::daa1::RigidPlate,
        /// (length_x, length_y) \[m\].
        size_m: (f64, f64),
    },
    Plate {
        plate: Plate,
        modes_per_direction: u32,
    },
}

impl RetardedStructure {
    /// The exact system on the time step `dt_s`.
    pub fn system(
        &self,
        fluid: &Fluid,
        dt_s: f64,
    ) -> crate::model::fluid::retarded::RetardedSystem {
        match self {
            RetardedStructure::Rigid { rigid, size_m } => {
                crate::model::fluid::retarded::RetardedSystem::rigid(
                    fluid,
                    rigid.areal_mass_kg_per_m2,
                    rigid.areal_stiffness_n_per_m3,
                    size_m.0,
                    size_m.1,
                    dt_s,
                )
            }
            RetardedStructure::Plate {
                plate,
                modes_per_direction,
            } => crate::model::fluid::retarded_plate::baffled_plate_system(
                fluid,
                plate,
                &plate.modes(*modes_per_direction),
                dt_s,
            ),
        }
    }
}

/// A TNT charge and its standoff, the inputs of Eq. (2).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TntCharge {
    pub charge_mass_kg: f64,
    pub standoff_m: f64,
}

/// A parsed, validated scenario; `load` and `solver` are absent in a `modes`-only file.
#[derive(Debug, Clone, PartialEq)]
pub struct Scenario {
    pub file: PathBuf,
    pub fluid: Fluid,
    pub load: Option<IncidentWave>,
    /// The charge, when the load is given as `kind = "tnt"`.
    pub tnt: Option<TntCharge>,
    /// `structure.baffle = true`: the structure is set in an infinite rigid baffle
    /// ([`crate::model::daa1::ModalSystem::baffled`]); false (default) the paper's isolated plate.
    pub baffle: bool,
    /// `structure.large_deflection = true` with its `inplane_edges`: the plate carries the von
    /// Kármán membrane ([`crate::model::daa1::ModalSystem::with_membrane`]); `None` (default)
    /// the paper's linear model.
    pub large_deflection: Option<crate::model::membrane::InplaneEdges>,
    /// `fluid.model`: DAA1 (default) or the exact retarded-potential acoustics of the baffled
    /// rigid plate ([`crate::model::fluid::retarded`]) or plate ([`crate::model::fluid::retarded_plate`]).
    pub fluid_model: FluidModel,
    /// `structure.length_x`, `length_y` of a rigid plate \[m\], when given.
    pub rigid_size_m: Option<(f64, f64)>,
    /// What the stress output knows of a plate's material (none for a rigid plate).
    pub strength: Option<Strength>,
    pub structure: Option<Structure>,
    pub solver: Option<Solver>,
    /// `solver.approach`: which model answers a run ([`crate::model::two_step::Approach`]);
    /// "daa1" (default) the paper's.
    pub approach: crate::model::two_step::Approach,
    /// The charge–standoff grid of `sweep` (`[sweep]`); `simulate` runs the `[load]` point.
    pub sweep: Option<crate::sweep::SweepGrid>,
    /// Fields given that `fluid.model = "retarded"` does not use (the exact acoustics has its
    /// own integrator and carries the water's inertia itself).
    pub unused_by_retarded: Vec<&'static str>,
    /// A plate's `structure.added_mass` was not given: `modes` and the exact acoustics do not
    /// need it, a DAA1 run ([`Scenario::simulation`]) refuses its absence.
    pub added_mass_missing: bool,
}

impl Scenario {
    pub fn load(path: &Path) -> Result<Scenario, InputError> {
        let text = crate::files::input::read_text(path, crate::files::input::MAX_SCENARIO_BYTES)?;
        Scenario::parse(path, &text)
    }

    pub fn parse(file: &Path, text: &str) -> Result<Scenario, InputError> {
        let malformed = |e: toml::de::Error| InputError::Malformed {
            file: file.to_path_buf(),
            message: e.to_string().trim_end().to_string(),
        };
        let table: toml::Table = toml::from_str(text).map_err(malformed)?;
        let v = Validator { file };
        let kind = |section: &[&str], allowed: &[&str]| -> Result<Option<String>, InputError> {
            let mut node = &table;
            for (i, key) in section.iter().enumerate() {
                match node.get(*key) {
                    None => return Ok(None),
                    Some(toml::Value::Table(t)) => node = t,
                    Some(other) if i + 1 == section.len() => {
                        return Err(v.err(&section.join("."), other, "a table"));
                    }
                    Some(_) => return Ok(None),
                }
            }
            let field = format!("{}.kind", section.join("."));
            match node.get("kind") {
                None => Err(InputError::Malformed {
                    file: file.to_path_buf(),
                    message: format!(
                        "missing field `{field}`: expected one of {}",
                        allowed.join(", ")
                    ),
                }),
                Some(toml::Value::String(k)) if allowed.contains(&k.as_str()) => {
                    Ok(Some(k.clone()))
                }
                Some(other) => Err(v.err(&field, other, &format!("one of {}", allowed.join(", ")))),
            }
        };
        let load = kind(&["load"], &["exponential", "step", "tnt"])?;
        let structure = kind(&["structure"], &["rigid", "plate"])?;
        let material = if structure.as_deref() == Some("plate") {
            kind(&["structure", "material"], &["isotropic", "laminate"])?
        } else {
            None
        };
        // The load's kind picks the typed shell the file is read into.
        let parse = match load.as_deref() {
            Some("exponential") => parse_structure_kind::<ExponentialLoad>,
            Some("step") => parse_structure_kind::<StepLoad>,
            Some("tnt") => parse_structure_kind::<TntLoad>,
            _ => parse_structure_kind::<Absent>,
        };
        parse(
            file,
            text,
            table,
            &v,
            structure.as_deref(),
            material.as_deref(),
        )
    }

    fn missing(&self, section: &str, purpose: &str) -> InputError {
        InputError::Malformed {
            file: self.file.clone(),
            message: format!("missing section [{section}]: {purpose} needs it"),
        }
    }

    /// The plate of a `modes` scenario.
    pub fn plate_for_modes(&self) -> Result<(&Plate, u32), InputError> {
        match &self.structure {
            Some(Structure::Plate {
                plate,
                modes_per_direction,
                ..
            }) => Ok((plate, *modes_per_direction)),
            Some(Structure::Rigid(_)) => Err(InputError::Field {
                file: self.file.clone(),
                field: "structure.kind".into(),
                value: "rigid".into(),
                expected: "\"plate\": `modes` lists the modes of a plate".into(),
            }),
            None => Err(self.missing("structure", "`modes`")),
        }
    }

    /// What a DAA1 run (`simulate`, each point of `sweep`) needs: a load, the structure with
    /// its water-added mass, and the solver, each refusal naming the field or section.
    pub fn simulation(&self) -> Result<(IncidentWave, &Structure, Solver), InputError> {
        let inputs = self.run_inputs()?;
        if self.added_mass_missing {
            return Err(InputError::Field {
                file: self.file.clone(),
                field: "structure.added_mass".into(),
                value: "(missing)".into(),
                expected: "\"greenspon\" (Eq. (26)), \"improved\" (Eq. (28)), \"rayleigh\" or \"rayleigh_coupled\" (exact): a DAA1 run needs the plate's water-added mass (`modes` and fluid.model = \"retarded\" do not)".into(),
            });
        }
        Ok(inputs)
    }

    /// The modal system of a DAA1 run of this scenario under `wave` (its structure, baffle and
    /// membrane: [`crate::model::daa1::SystemSpec`], the builder `sweep`'s points share), a
    /// membrane the laminate cannot carry refused naming `structure.material.angles_deg`.
    pub fn system(
        &self,
        wave: IncidentWave,
        structure: &Structure,
    ) -> Result<crate::model::daa1::ModalSystem, InputError> {
        let spec = crate::model::daa1::SystemSpec {
            fluid: self.fluid,
            structure: structure.into(),
            baffle: self.baffle,
            large_deflection: self.large_deflection,
        };
        spec.build(wave, None).map_err(|e| {
            let angles = match structure {
                Structure::Plate { plate, .. } => format!("{:?}", plate.laminate.angles_deg),
                Structure::Rigid(_) => String::new(),
            };
            InputError::Field {
                file: self.file.clone(),
                field: "structure.material.angles_deg".into(),
                value: angles,
                expected: e.to_string(),
            }
        })
    }

    /// The load, structure and solver of a run, any fluid model.
    fn run_inputs(&self) -> Result<(IncidentWave, &Structure, Solver), InputError> {
        let load = self
            .load
            .ok_or_else(|| self.missing("load", "`simulate`"))?;
        let structure = self
            .structure
            .as_ref()
            .ok_or_else(|| self.missing("structure", "`simulate`"))?;
        let solver = self
            .solver
            .ok_or_else(|| self.missing("solver", "`simulate`"))?;
        let rigid = matches!(structure, Structure::Rigid(..));
        if solver.cavitation && !crate::simulate::cavitation_modelled(rigid) {
            return Err(InputError::Field {
                file: self.file.clone(),
                field: "solver.cavitation".into(),
                value: "true".into(),
                expected: "false for a plate: cavitation is modelled for the rigid plate only (Sec. 2.1); the paper's plate results are all without cavitation".into(),
            });
        }
        Ok((load, structure, solver))
    }

    /// The inputs of `fluid.model = "retarded"`: the exact acoustics of a baffled rigid plate of
    /// known size (with or without cavitation) or of a baffled plate (Appendix A, without
    /// rotatory inertia or cavitation, refused as for DAA1).
    pub fn retarded(&self) -> Result<(IncidentWave, RetardedStructure, Solver), InputError> {
        let (wave, structure, solver) = self.run_inputs()?;
        let field = |field: &str, value: &str, expected: &str| InputError::Field {
            file: self.file.clone(),
            field: field.into(),
            value: value.into(),
            expected: expected.into(),
        };
        if !self.baffle {
            return Err(field(
                "structure.baffle",
                "false",
                "true with fluid.model = \"retarded\" (the exact reference is the baffled plate's)",
            ));
        }
        let retarded = match structure {
            Structure::Rigid(rigid) => {
                let size = self.rigid_size_m.ok_or_else(|| {
                    field(
                        "structure.length_x",
                        "(missing)",
                        "the plate's length_x and length_y [m] with fluid.model = \"retarded\"",
                    )
                })?;
                RetardedStructure::Rigid {
                    rigid: *rigid,
                    size_m: size,
                }
            }
            Structure::Plate {
                plate,
                modes_per_direction,
                ..
            } => {
                if plate.structural_damping_ratio != 0.0 {
                    return Err(field(
                        "structure.damping_ratio",
                        &plate.structural_damping_ratio.to_string(),
                        "0 with fluid.model = \"retarded\" (the exact acoustics drives the paper's undamped plate)",
                    ));
                }
                if plate.rotary_inertia {
                    return Err(field(
                        "structure.rotary_inertia",
                        "true",
                        "false with fluid.model = \"retarded\" (the exact acoustics drives the Appendix A plate, rotations condensed out)",
                    ));
                }
                if *modes_per_direction
                    > crate::model::fluid::retarded_plate::MAX_MODES_PER_DIRECTION
                {
                    return Err(field(
                        "structure.modes",
                        &modes_per_direction.to_string(),
                        &format!(
                            "at most {} with fluid.model = \"retarded\" (every pair of modes carries a memory kernel; the deflection converges by M = 3, Sec. 4.3)",
                            crate::model::fluid::retarded_plate::MAX_MODES_PER_DIRECTION
                        ),
                    ));
                }
                RetardedStructure::Plate {
                    plate: plate.clone(),
                    modes_per_direction: *modes_per_direction,
                }
            }
        };
        Ok((wave, retarded, solver))
    }

    /// What `sweep` runs at every point of `[sweep]`, and the grid: a TNT `[load]`, a plate,
    /// `[solver]` and `[sweep]` are needed, each refusal naming the field.
    /// The far-field measures of a TNT load ([`crate::model::load::far_field`]) at its charge and
    /// standoff, on the plate's size (a rigid plate's when given); `None` for the other loads,
    /// which state P0 directly.
    pub fn far_field(&self) -> Option<crate::model::load::far_field::FarField> {
        let tnt = self.tnt?;
        let size = match &self.structure {
            Some(Structure::Plate { plate, .. }) => Some((plate.length_x_m, plate.length_y_m)),
            _ => self.rigid_size_m,
        };
        Some(crate::model::load::far_field::FarField::of(
            &crate::model::load::similitude::SimilitudeConstants::REID_1996,
            tnt.charge_mass_kg,
            tnt.standoff_m,
            size,
            self.fluid.sound_speed_m_per_s,
        ))
    }

    /// How the stresses of the scenario's plate are judged (its material's strengths).
    pub fn stress_verdict(&self) -> Option<crate::model::stress::field::Verdict> {
        use crate::model::stress::field::Verdict;
        self.strength.map(|s| match s {
            Strength::Isotropic { yield_stress_pa } => Verdict::VonMises { yield_stress_pa },
            Strength::Laminate {
                strengths,
                criterion,
            } => Verdict::Lamina {
                strengths,
                criterion,
            },
        })
    }
}

#[cfg(test)]
mod tests;
