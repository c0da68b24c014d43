//! Which model answers a run (`solver.approach`, [`Approach`]): DAA1, the two-step approach of
//! Appendix C, or, `by_region`, the model of the load's region of Sec. 5.2.2 with both run in
//! the band between and the larger peak answering. `simulate` answers through it; the
//! `psi_sweep` and `impulse_sweep` cases check the paper's loads through it.

use crate::model::daa1::ModalSystem;
use crate::model::load::incident::IncidentWave;
use crate::model::plate::Plate;
use crate::model::two_step::{self, Approach, Region, StageOne};
use crate::simulate::{self, RunControl, SimulationError, Solver};

/// The answering model of a run.
#[derive(Debug, Clone)]
pub struct Answer {
    pub approach: Approach,
    pub region: Region,
    /// τ/T0 of the load on the plate (`None`: a rigid plate, or a step wave).
    pub tau_over_t0: Option<f64>,
    /// Stage I of Appendix C, for an exponential wave.
    pub stage: Option<StageOne>,
    /// In the band: the peak |w| \[m\] of DAA1 and of the two-step, each over the whole run.
    pub band: Option<(f64, f64)>,
    /// The system that answers: DAA1's, or the two-step's stage II.
    pub system: ModalSystem,
}

impl Answer {
    /// The answer of `approach` for the DAA1 system `daa1` of `plate` (`None`: the rigid
    /// plate), under the system's own wave and fluid: in the band both models are run without
    /// output (`solver`) and the one with the larger peak answers. A system stage II cannot be
    /// written from is an error naming its field ([`two_step::free_response`]).
    pub fn of(
        approach: Approach,
        plate: Option<&Plate>,
        daa1: ModalSystem,
        solver: &Solver,
    ) -> Result<Answer, SimulationError> {
        let wave = daa1.wave;
        let tau_over_t0 = plate
            .filter(|_| matches!(wave, IncidentWave::Exponential { .. }))
            .map(|p| wave.decay_time_s() / p.reference_period_t0_s());
        let stage = two_step::stage_one(&daa1.fluid, &wave, daa1.areal_mass_kg_per_m2);
        let region = match tau_over_t0 {
            Some(r) => approach.region(r),
            None if approach == Approach::TwoStep => Region::TwoStep,
            None => Region::Daa1,
        };
        let free = |daa1: &ModalSystem| two_step::two_step_of(daa1).map(|(_, free)| free);
        let (system, band) = match region {
            Region::Daa1 => (daa1, None),
            Region::TwoStep => (free(&daa1)?, None),
            Region::Band => {
                let two = free(&daa1)?;
                let (w_daa1, w_two) = (quiet_peak(&daa1, solver)?, quiet_peak(&two, solver)?);
                let system = if w_two > w_daa1 { two } else { daa1 };
                (system, Some((w_daa1, w_two)))
            }
        };
        Ok(Answer {
            approach,
            region,
            tau_over_t0,
            stage,
            band,
            system,
        })
    }

    /// Whether the answering system is the two-step's (its pressures are zero by the model).
    pub fn by_two_step(&self) -> bool {
        !self.system.initial_velocity_m_per_s.is_empty()
    }

    /// In the band, |w_DAA1 − w_two-step| / the larger: the stated model uncertainty.
    pub fn model_spread(&self) -> Option<f64> {
        self.band
            .map(|(w_daa1, w_two)| two_step::model_spread(w_daa1, w_two))
    }
}

/// The peak |w| \[m\] of a run without output.
fn quiet_peak(system: &ModalSystem, solver: &Solver) -> Result<f64, SimulationError> {
    let flag = crate::files::interrupt::flag();
    let (checked, _) = simulate::accuracy::checked_run(system, solver, None, Some(flag))?;
    let control = RunControl {
        cancel: Some(flag),
        ..RunControl::default()
    };
    Ok(checked
        .run(&[], control, |_, _, _| Ok(()))?
        .peak_abs_deflection_m)
}
