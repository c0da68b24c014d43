//! "Comparable until about t": the time at which an early-time theory (Taylor) parts from DAA1,
//! checked against a time the prose states. The word "comparable" is not quantified, so the
//! parting threshold is bracketed and its spread enters the tolerance.

use super::claims::Claim;
use super::compare::{Check, CheckList, Expected, Kind, Tolerance};
use super::curves::{Curve, parting_time};
use super::prose::ProseValue;
use crate::numfmt::sig;

/// Thresholds bracketing "comparable": two curves part when they differ by more than this
/// fraction of the reference curve's peak magnitude; 5 % is the gated value, 2 % and 10 %
/// bound the ambiguity of the word and set the tolerance.
pub const PARTING_FRACTIONS: [f64; 3] = [0.02, 0.05, 0.10];

/// The times at which `other` parts from `daa1` by more than each of [`PARTING_FRACTIONS`] of
/// `scale` (`None`: never within the curves).
pub fn parting_times(daa1: &Curve, other: &Curve, scale: f64) -> Vec<Option<f64>> {
    PARTING_FRACTIONS
        .iter()
        .map(|f| parting_time(daa1, other, f * scale))
        .collect()
}

/// Check the time at which `early` (Taylor) parts from `daa1` against a stated time; the
/// expected outcome is decided from the measured parting time (so a declared cause can quote
/// it). Returns the parting time at the gated threshold.
#[allow(clippy::too_many_arguments)]
pub fn parting_check(
    checks: &mut CheckList,
    id: &str,
    name: &str,
    daa1: &Curve,
    early: &Curve,
    stated: &ProseValue,
    stated_to_s: f64,
    expected: impl FnOnce(f64) -> Expected,
    claim: Option<Claim>,
) -> f64 {
    let scale = daa1.y.iter().fold(0.0f64, |m, y| m.max(y.abs()));
    let end = *daa1.t_s.last().unwrap_or(&0.0);
    let times: Vec<f64> = parting_times(daa1, early, scale)
        .into_iter()
        .map(|t| t.unwrap_or(end))
        .collect();
    let spread = (times[2] - times[0]).abs() / 2.0;
    let wording = stated.tolerance(stated_to_s);
    checks.add(Kind::Reproduction, id, Check {
        name: name.into(),
        source: format!(
            "{} (parting at 5 % of the DAA1 peak; 2 % / 10 % give {} s / {} s)",
            stated.source(),
            sig(times[0], 3),
            sig(times[2], 3)
        ),
        computed: times[1],
        reference: stated.si(stated_to_s),
        unit: "s".into(),
        tolerance: Tolerance::absolute(
            wording.abs + spread,
            format!(
                "{}; plus ±{} s: half the spread of the parting time between the 2 % and 10 % criteria (\"comparable\" is not quantified)",
                wording.reason,
                sig(spread, 2)
            ),
        ),
        expected: expected(times[1]),
        claim,
        ..Check::default()
    });
    times[1]
}
