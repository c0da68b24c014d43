//! What `sweep` runs at every grid point, read from the scenario.

use super::*;

impl Scenario {
    pub fn sweep_inputs(
        &self,
    ) -> Result<(crate::sweep::SweepInputs<'_>, crate::sweep::SweepGrid), InputError> {
        if self.fluid_model == FluidModel::Retarded {
            // A sweep point must be exactly `simulate` of that point: refuse rather than run
            // DAA1 in place of the exact acoustics the file names.
            return Err(InputError::Field {
                file: self.file.clone(),
                field: "fluid.model".into(),
                value: "retarded".into(),
                expected: "\"daa1\": `sweep` runs the DAA1 model at every point; the exact acoustics (\"retarded\") is for `simulate` of one point".into(),
            });
        }
        let (_, structure, solver) = self.simulation()?;
        let grid = self.sweep.ok_or_else(|| InputError::Malformed {
            file: self.file.clone(),
            message: "`sweep` needs a [sweep] section: charge_mass = { from, to, points, spacing } [kg] and standoff = { … } [m]".into(),
        })?;
        if self.tnt.is_none() {
            return Err(InputError::Field {
                file: self.file.clone(),
                field: "load.kind".into(),
                value: match self.load {
                    Some(IncidentWave::Exponential { .. }) => "exponential".into(),
                    Some(IncidentWave::Step { .. }) => "step".into(),
                    None => "(none)".into(),
                },
                expected: "\"tnt\": `sweep` varies its charge_mass and standoff".into(),
            });
        }
        let Structure::Plate {
            plate,
            modes_per_direction,
            added_mass,
        } = structure
        else {
            return Err(InputError::Field {
                file: self.file.clone(),
                field: "structure.kind".into(),
                value: "rigid".into(),
                expected: "\"plate\": `sweep` maps w_max/h".into(),
            });
        };
        // `sweep::run` chooses its own stepping (`sweep::with_fastest_stepping`): a sweep
        // writes no time series.
        Ok((
            crate::sweep::SweepInputs {
                fluid: self.fluid,
                plate,
                modes_per_direction: *modes_per_direction,
                added_mass: *added_mass,
                solver,
                constants: crate::model::load::similitude::SimilitudeConstants::REID_1996,
                baffle: self.baffle,
                large_deflection: self.large_deflection,
                stresses: self.stress_verdict().filter(|v| v.judges()),
                approach: self.approach,
            },
            grid,
        ))
    }
}
