//! Which model answers a `simulate` run (`solver.approach`, [`Approach`]): DAA1, the two-step
//! approach of Appendix C, or, `by_region`, the model of the load's region of Sec. 5.2.2 with
//! both run in the band between and the larger peak answering.

use crate::model::daa1::ModalSystem;
use crate::model::load::incident::IncidentWave;
use crate::model::two_step::{self, Approach, Region, StageOne, TWO_STEP_MAX_DECAY_OVER_T0};
use crate::numfmt::sig;
use crate::scenario::Scenario;
use crate::simulate::{self, RunControl, SimulationError, Solver};

/// The answering model of a run and what the summary says of it.
pub(super) struct Answer {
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
    /// The answer of scenario `s` for its DAA1 system `daa1` under `wave`: in the band both
    /// models are run without output (`solver`) and the one with the larger peak answers.
    pub fn of(
        s: &Scenario,
        wave: &IncidentWave,
        daa1: ModalSystem,
        solver: &Solver,
    ) -> Result<Answer, SimulationError> {
        let plate = match &s.structure {
            Some(crate::model::daa1::Structure::Plate { plate, .. }) => Some(plate),
            _ => None,
        };
        let tau_over_t0 = plate
            .filter(|_| matches!(wave, IncidentWave::Exponential { .. }))
            .map(|p| wave.decay_time_s() / p.reference_period_t0_s());
        let stage = two_step::stage_one(&s.fluid, wave, daa1.areal_mass_kg_per_m2);
        let region = match tau_over_t0 {
            Some(r) => s.approach.region(r),
            None => Region::Daa1,
        };
        let free = |daa1: &ModalSystem| -> ModalSystem {
            // The scenario reader refused every case free_response cannot carry.
            let stage = stage.expect("an exponential wave (checked when read)");
            two_step::free_response(daa1, &stage).expect("a two-step system (checked when read)")
        };
        let (system, band) = match region {
            Region::Daa1 => (daa1, None),
            Region::TwoStep => (free(&daa1), None),
            Region::Band => {
                let two = free(&daa1);
                let (w_daa1, w_two) = (quiet_peak(&daa1, solver)?, quiet_peak(&two, solver)?);
                let system = if w_two > w_daa1 { two } else { daa1 };
                (system, Some((w_daa1, w_two)))
            }
        };
        Ok(Answer {
            approach: s.approach,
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

    /// What the summary says of the answer.
    pub fn notes(&self) -> Notes {
        Notes {
            lines: self.lines(),
            daa1_alone: self.region == Region::Daa1,
            pressure_modelled: !self.by_two_step(),
        }
    }

    /// Taylor's stage I for every exponential wave, and, with an approach other than DAA1,
    /// which model answered and why.
    fn lines(&self) -> Vec<String> {
        let mut lines = Notes::of_stage(self.stage.as_ref()).lines;
        if self.approach == Approach::Daa1 {
            return lines;
        }
        let why = match (self.approach, self.tau_over_t0) {
            (Approach::ByRegion, Some(r)) => self.region.why(r),
            (_, Some(r)) => format!("as solver.approach asks, at τ/T0 = {}", sig(r, 3)),
            (_, None) => "as solver.approach asks".into(),
        };
        lines.push(format!(
            "approach = \"{}\": answered by {} ({why})",
            self.approach.name(),
            match (self.region, self.by_two_step()) {
                (Region::Daa1, _) => "DAA1",
                (Region::TwoStep, _) => "the two-step approach",
                (Region::Band, true) => "the two-step approach, the larger of the two peaks",
                (Region::Band, false) => "DAA1, the larger of the two peaks",
            }
        ));
        if self.by_two_step() {
            lines.push("two-step: stage II, the wet plate's free vibration (Eq. (C2)), starts at t = 0 from the Taylor velocity, as Appendix C's sin(ω t) does; stage I ends at τc (above); no load and no radiation act in stage II, so the CSV's pressures are 0 by the model (the water has cavitated), and nothing but structure.damping_ratio takes energy out: its peak is over the whole solver.duration".into());
        }
        if let Some((w_daa1, w_two)) = self.band {
            let larger = w_daa1.max(w_two);
            lines.push(format!(
                "band: peak |w| = {} m by DAA1, {} m by the two-step; model spread |ΔW|/max = {} (the stated model uncertainty between the paper's two regions)",
                sig(w_daa1, 4),
                sig(w_two, 4),
                crate::numfmt::percent((w_daa1 - w_two).abs() / larger)
            ));
        }
        if let (Region::TwoStep, Some(r)) = (self.region, self.tau_over_t0)
            && r >= TWO_STEP_MAX_DECAY_OVER_T0
        {
            lines.push(format!(
                "warning: τ/T0 = {} is outside the two-step's region τ/T0 < {TWO_STEP_MAX_DECAY_OVER_T0} (Sec. 5.2.2); in DAA1's region τ/T0 ≥ 2.1 the paper finds \"all the results of analytical (two-step) approach are underestimated\"",
                sig(r, 3)
            ));
        }
        lines
    }
}

/// What the summary says of the model that answered.
pub(super) struct Notes {
    /// Lines after the load's.
    pub lines: Vec<String>,
    /// DAA1 answers by itself (its warning for τ/T0 < 2.1 applies).
    pub daa1_alone: bool,
    /// The run's pressures are a result (not the two-step's zero by the model).
    pub pressure_modelled: bool,
}

impl Notes {
    /// A DAA1 answer (or the exact acoustics), with Taylor's stage I of an exponential wave.
    pub fn of_stage(stage: Option<&StageOne>) -> Notes {
        Notes {
            lines: stage
                .map(|st| {
                    format!(
                        "Taylor (1941), Appendix C: τc = τ·ln ψ/(ψ − 1) = {} s (the free plate's cavitation inception), impulsive velocity vi = {} m/s (Eq. (C1))",
                        sig(st.cavitation_time_s, 4),
                        sig(st.impulsive_velocity_m_per_s, 4)
                    )
                })
                .into_iter()
                .collect(),
            daa1_alone: true,
            pressure_modelled: true,
        }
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
