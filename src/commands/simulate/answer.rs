//! What `simulate`'s summary says of the model that answered ([`Answer`]).

use crate::model::two_step::{Approach, Region, StageOne, TWO_STEP_MAX_DECAY_OVER_T0};
use crate::numfmt::sig;
use crate::simulate::answer::Answer;

/// The summary's notes of `answer`.
pub(super) fn notes(answer: &Answer) -> Notes {
    Notes {
        lines: lines(answer),
        daa1_alone: answer.region == Region::Daa1,
        pressure_modelled: !answer.by_two_step(),
    }
}

/// Taylor's stage I for every exponential wave, and, with an approach other than DAA1,
/// which model answered and why.
fn lines(answer: &Answer) -> Vec<String> {
    let mut lines = Notes::of_stage(answer.stage.as_ref()).lines;
    if answer.approach == Approach::Daa1 {
        return lines;
    }
    let why = match (answer.approach, answer.tau_over_t0) {
        (Approach::ByRegion, Some(r)) => answer.region.why(r),
        (_, Some(r)) => format!("as solver.approach asks, at τ/T0 = {}", sig(r, 3)),
        (_, None) => "as solver.approach asks".into(),
    };
    lines.push(format!(
        "approach = \"{}\": answered by {} ({why})",
        answer.approach.name(),
        match (answer.region, answer.by_two_step()) {
            (Region::Daa1, _) => "DAA1",
            (Region::TwoStep, _) => "the two-step approach",
            (Region::Band, true) => "the two-step approach, the larger of the two peaks",
            (Region::Band, false) => "DAA1, the larger of the two peaks",
        }
    ));
    if answer.by_two_step() {
        lines.push("two-step: stage II, the wet plate's free vibration (Eq. (C2)), starts at t = 0 from the Taylor velocity, as Appendix C's sin(ω t) does; stage I ends at τc (above); no load and no radiation act in stage II, so the CSV's pressures are 0 by the model (the water has cavitated), and nothing but structure.damping_ratio takes energy out: its peak is over the whole solver.duration".into());
    }
    if let (Some((w_daa1, w_two)), Some(spread)) = (answer.band, answer.model_spread()) {
        lines.push(format!(
            "band: peak |w| = {} m by DAA1, {} m by the two-step; model spread |ΔW|/max = {} (the stated model uncertainty between the paper's two regions)",
            sig(w_daa1, 4),
            sig(w_two, 4),
            crate::numfmt::percent(spread)
        ));
    }
    if let (Region::TwoStep, Some(r)) = (answer.region, answer.tau_over_t0)
        && !Region::TwoStep.holds(r)
    {
        lines.push(format!(
            "warning: τ/T0 = {} is outside the two-step's region τ/T0 < {TWO_STEP_MAX_DECAY_OVER_T0} (Sec. 5.2.2); in DAA1's region τ/T0 ≥ 2.1 the paper finds \"all the results of analytical (two-step) approach are underestimated\"",
            sig(r, 3)
        ));
    }
    lines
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
