//! `[load]`: the exponential wave, the step, the TNT charge (Eq. (2)), each checked.

use super::*;

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub(in crate::scenario) struct ExponentialLoad {
    #[allow(dead_code)]
    kind: String,
    peak_pressure: f64,
    decay_time: f64,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub(in crate::scenario) struct StepLoad {
    #[allow(dead_code)]
    kind: String,
    peak_pressure: f64,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub(in crate::scenario) struct TntLoad {
    #[allow(dead_code)]
    kind: String,
    charge_mass: f64,
    standoff: f64,
}

impl LoadSection for ExponentialLoad {
    fn build(self, v: &Validator) -> Result<IncidentWave, InputError> {
        Ok(IncidentWave::Exponential {
            peak_pressure_pa: v.within("load.peak_pressure", self.peak_pressure, PRESSURE_PA)?,
            decay_time_s: v.within("load.decay_time", self.decay_time, DECAY_TIME_S)?,
        })
    }
}

impl LoadSection for StepLoad {
    fn build(self, v: &Validator) -> Result<IncidentWave, InputError> {
        Ok(IncidentWave::Step {
            peak_pressure_pa: v.within("load.peak_pressure", self.peak_pressure, PRESSURE_PA)?,
        })
    }
}

impl LoadSection for TntLoad {
    fn charge(&self) -> Option<TntCharge> {
        Some(TntCharge {
            charge_mass_kg: self.charge_mass,
            standoff_m: self.standoff,
        })
    }
    fn build(self, v: &Validator) -> Result<IncidentWave, InputError> {
        Ok(SimilitudeConstants::REID_1996.wave(
            v.within("load.charge_mass", self.charge_mass, CHARGE_MASS_KG)?,
            v.within("load.standoff", self.standoff, STANDOFF_M)?,
        ))
    }
}
