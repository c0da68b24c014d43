//! The summary, sections and notes of the `cfrp_exponential` case.

use super::*;
use crate::harness::Table;
use crate::harness::added_mass_study::AddedMassStudy;

/// The case's output from its runs, measures, checks and figures.
pub(super) fn output(
    r: &Runs,
    m: &Measures,
    added_mass: &AddedMassStudy,
    checks: CheckList,
    figures: Vec<Figure>,
    slot_table: Table,
) -> CaseOutput {
    let (sg, greenspon_11, exact_11) = (
        &m.improved_against_original,
        m.greenspon_11_kg_per_m2,
        m.exact_11_kg_per_m2,
    );
    let Measures {
        p0,
        tau,
        f0,
        t0,
        w_orig,
        t_orig,
        w_impr,
        t_impr,
        w_coarse,
        min_p,
        hf_orig,
        hf_impr,
        ..
    } = *m;
    let summary = format!(
        "Peak central deflection: Greenspon {} mm at {} ms, improved {} mm at {} ms ({} change; Sprague–Geers M = {}, P = {}, C = {} between the two histories). \
         (M, N) = (6, 6): {} mm. Minimum P_tot/P0 = {} (no cavitation). High-frequency RMS of P_tot/P0: Greenspon {}, improved {}. \
         f0 = {} Hz, T0 = 1/(4 f0) = {} µs, τ/T0 = {}; the paper's step rule π/(200 ω11) = {} µs.\n",
        sig(w_orig * 1e3, 5),
        sig(t_orig * 1e3, 4),
        sig(w_impr * 1e3, 5),
        sig(t_impr * 1e3, 4),
        percent((w_impr - w_orig) / w_orig),
        sig(sg.sg_magnitude, 3),
        sig(sg.sg_phase, 3),
        sig(sg.sg_comprehensive, 3),
        sig(w_coarse * 1e3, 5),
        sig(min_p / p0, 3),
        sig(hf_orig, 3),
        sig(hf_impr, 3),
        sig(f0, 5),
        sig(t0 * 1e6, 4),
        sig(tau / t0, 4),
        sig(r.original_sys.paper_step_rule_s() * 1e6, 3)
    );
    let show = |t: &Option<f64>| t.map_or("never".into(), |t| format!("{} µs", sig(t * 1e6, 3)));
    CaseOutput {
        name: NAME.into(),
        title: TITLE.into(),
        reproduces: "Figs. 5 and 6: DAA1 (144 modes, Δt = 0.1 µs) with the original and improved added mass, Taylor 1D and 2D, for the CFRP plate \
                     under P0 = 1.5 MPa, τ = 1.3 ms; the stated times and the claims about pressure oscillations; Fig. 11: ply stresses from the same modal solution."
            .into(),
        checks: checks.records,
        sections: vec![
            Section::new("Results", vec![Block::Text(summary)]),
            Section::new(
                "Exact added mass in the time domain (beyond the paper)",
                vec![
                    Block::Text(format!(
                        "{}\nSec. 3.3 finds the period of its DAA1 result (Greenspon) \"slightly shorter\" than LS-DYNA/USA's; with the exact coupled added mass standing in for LS-DYNA/USA's (its f_water/f_air meets LS-DYNA/USA's for every CFRP mode of Table 3 within the 1.5 % declared there), \"slightly\" is {}: Greenspon's Eq. (26) gives the fundamental {} less added mass than the exact value ({} against {} kg/m²).\n",
                        added_mass.summary(),
                        added_mass.greenspon_period_shortfall().map_or("not measurable".into(), percent),
                        percent(1.0 - greenspon_11 / exact_11),
                        sig(greenspon_11, 4),
                        sig(exact_11, 4)
                    )),
                    Block::Table(added_mass.table()),
                    Block::Text(TABLE_NOTE.into()),
                ],
            ),
            Section::new("LS-DYNA/USA curves (validation)", vec![Block::Table(slot_table)]),
        ],
        figures,
        notes: [
            "Fig. 11(a) (the stress evaluation points) is not available; stresses are shown at the centre of the wet-face ply, in its own axes.".into(),
            format!(
                "The 15 µs claim refers to Fig. 5(b) (pressure), but the centre pressure parts from Taylor 2D at {} for 2 %, 5 %, 10 % of 2P0: the high modes' scattered pressure decays at Df up to {} 1/s in DAA1 only, so the pressure's parting time is set by the threshold. The gated check uses the central deflection.",
                m.pressure_parting.iter().map(show).collect::<Vec<_>>().join(", "),
                sig(r.original_sys.modes.iter().map(|m| m.decay_rate_per_s).fold(0.0, f64::max), 2)
            ),
        ]
        .into_iter()
        .chain(m.suction.iter().map(|w| {
            format!("Fig. 5(b)'s negative pressure, as `simulate` of this scenario warns of it: {w}.")
        }))
        .collect(),
        untestable: vec![
            Untestable::new(
                "Sec. 3.3",
                "the effect of cavitation is not significant in this case study since the two numerical results with/without cavitation are nearly identical",
                "needs the LS-DYNA/USA curves of Fig. 5 (awaiting digitization)",
            ),
            Untestable::new(
                "Sec. 3.3",
                "the period is slightly shorter for the analytical (DAA1) result than that of LS-DYNA/USA (DAA1)",
                "needs the LS-DYNA/USA curve of Fig. 5(a); with the exact coupled added mass standing in for LS-DYNA/USA's, see the check \"period of w(t): Greenspon shorter than exact coupled added mass\"",
            ),
            Untestable::new(
                "Sec. 4.1",
                "the period of oscillation becomes more comparable to LS-DYNA/USA (DAA1)",
                "needs the LS-DYNA/USA curve of Fig. 6(a); with the exact coupled added mass standing in for LS-DYNA/USA's, see the check \"period of w(t): improved closer to exact coupled than Greenspon\"",
            ),
        ],
        ..CaseOutput::default()
    }
}
