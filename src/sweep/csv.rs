//! `sweep.csv`: its headers and one row per point.

use super::SweepPoint;
use crate::model::stress::field::Verdict;
use crate::model::two_step::Region;

/// Header of `sweep.csv`.
pub const CSV_HEADER: &str = "charge_mass_kg,standoff_m,peak_pressure_pa,decay_time_s,shock_factor,psi,w_max_m,t_max_s,w_max_over_h,tau_over_t0,min_p_total_pa,valid,invalid_reason";

/// Header of the `sweep.csv` of a large-deflection sweep: the largest slope after w_max/h.
pub const CSV_HEADER_LARGE_DEFLECTION: &str = "charge_mass_kg,standoff_m,peak_pressure_pa,decay_time_s,shock_factor,psi,w_max_m,t_max_s,w_max_over_h,largest_slope_rad,tau_over_t0,min_p_total_pa,valid,invalid_reason";

/// The columns a sweep with stresses appends to its header: an isotropic plate's von Mises
/// stress and its fraction of yield_stress, or a laminate's failure index; then `fails`.
pub const CSV_STRESS_COLUMNS: &str = "max_stress_pa,stress_over_yield,fails";
pub const CSV_FAILURE_COLUMNS: &str = "max_failure_index,fails";

/// The columns a sweep with `solver.approach` other than "daa1" appends after `invalid_reason`:
/// the model that answered ("daa1", "two_step" or "band") and, in the band, the spread between
/// the two models' peaks (|Δw|/the larger; empty elsewhere).
pub const CSV_APPROACH_COLUMNS: &str = "approach,model_spread";

/// The column a sweep with `solver.time_step = "auto"` appends after those: each point's
/// chosen step \[s\].
pub const CSV_AUTO_STEP_COLUMN: &str = "time_step_s";

impl SweepPoint {
    /// The `invalid_reason` cell ([`super::validity::InvalidReason::label`]; "large_rotation" in place of
    /// "large_deflection" for a large-deflection point), empty when valid.
    pub fn invalid_label(&self) -> String {
        self.invalid_reason
            .map_or(String::new(), |r| r.label(self.largest_slope_rad.is_some()))
    }
}

/// `sweep.csv`: the header and one row per point (ten significant digits); with `stresses`,
/// the verdict's columns last.
pub fn to_csv(points: &[SweepPoint], stresses: Option<Verdict>) -> String {
    use crate::numfmt::sig10;
    let large = points.iter().any(|p| p.largest_slope_rad.is_some());
    let answered = points.iter().any(|p| p.answered_by.is_some());
    let base = match (large, answered) {
        (false, false) => CSV_HEADER.to_string(),
        (true, false) => CSV_HEADER_LARGE_DEFLECTION.to_string(),
        (false, true) => format!("{CSV_HEADER},{CSV_APPROACH_COLUMNS}"),
        (true, true) => format!("{CSV_HEADER_LARGE_DEFLECTION},{CSV_APPROACH_COLUMNS}"),
    };
    let auto = points.iter().any(|p| p.time_step_s.is_some());
    let base = if auto {
        format!("{base},{CSV_AUTO_STEP_COLUMN}")
    } else {
        base
    };
    let header = match stresses {
        None => base.to_string(),
        Some(Verdict::VonMises { .. }) => format!("{base},{CSV_STRESS_COLUMNS}"),
        Some(Verdict::Lamina { .. }) => format!("{base},{CSV_FAILURE_COLUMNS}"),
    };
    crate::export::to_string(
        &header,
        points.iter().map(|p| {
            let mut numbers = vec![
                p.charge_mass_kg,
                p.standoff_m,
                p.peak_pressure_pa,
                p.decay_time_s,
                p.shock_factor,
                p.psi,
                p.w_max_m,
                p.t_max_s,
                p.w_max_over_h,
            ];
            if large {
                numbers.push(p.largest_slope_rad.unwrap_or(f64::NAN));
            }
            numbers.push(p.tau_over_t0);
            numbers.push(p.min_p_total_pa);
            let mut cells: Vec<String> = numbers.into_iter().map(sig10).collect();
            cells.push(p.valid().to_string());
            cells.push(p.invalid_label());
            if answered {
                cells.push(p.answered_by.map_or("daa1", Region::name).to_string());
                cells.push(p.model_spread.map_or(String::new(), sig10));
            }
            if auto {
                cells.push(p.time_step_s.map_or(String::new(), sig10));
            }
            if let (Some(verdict), Some(st)) = (stresses, p.stress) {
                cells.push(sig10(st.max_judged));
                if matches!(verdict, Verdict::VonMises { .. }) {
                    cells.push(sig10(st.failure_ratio));
                }
                cells.push(st.fails.to_string());
            }
            cells
        }),
    )
}
