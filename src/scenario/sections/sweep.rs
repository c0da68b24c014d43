//! `[sweep]`: the charge–standoff grid of `sweep` and its axes.

use super::*;

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub(in crate::scenario) struct RawSweep {
    charge_mass: RawAxis,
    standoff: RawAxis,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub(in crate::scenario) struct RawAxis {
    from: f64,
    to: f64,
    points: i64,
    spacing: Option<String>,
}

pub(super) fn parse_axis(
    v: &Validator,
    name: &str,
    a: RawAxis,
    range: Range,
) -> Result<SweepAxis, InputError> {
    let from = v.within(&format!("sweep.{name}.from"), a.from, range)?;
    let to = v.within(&format!("sweep.{name}.to"), a.to, range)?;
    if !(1..=MAX_SWEEP_POINTS_PER_AXIS).contains(&a.points) {
        return Err(v.err(
            &format!("sweep.{name}.points"),
            a.points,
            &format!("an integer from 1 to {MAX_SWEEP_POINTS_PER_AXIS}"),
        ));
    }
    if a.points > 1 && to <= from {
        return Err(v.err(
            &format!("sweep.{name}.to"),
            to,
            &format!("a value above sweep.{name}.from = {from} (with more than one point)"),
        ));
    }
    let spacing = match a.spacing.as_deref() {
        None | Some("log") => Spacing::Log,
        Some("linear") => Spacing::Linear,
        Some(other) => {
            return Err(v.err(
                &format!("sweep.{name}.spacing"),
                other,
                "\"log\" or \"linear\"",
            ));
        }
    };
    Ok(SweepAxis {
        from,
        to,
        points: a.points as usize,
        spacing,
    })
}

pub(super) fn parse_sweep(v: &Validator, s: RawSweep) -> Result<SweepGrid, InputError> {
    Ok(SweepGrid {
        charge_mass_kg: parse_axis(v, "charge_mass", s.charge_mass, CHARGE_MASS_KG)?,
        standoff_m: parse_axis(v, "standoff", s.standoff, STANDOFF_M)?,
    })
}
