//! Table 3 laid out as three tables a reader can take in.

use super::*;

/// Table 3 as three tables a reader can take in (the paper's 18 columns side by side are too
/// wide to read): the analytical frequencies, printed and ours; the in-air column against
/// LS-DYNA/USA; the in-water columns against LS-DYNA/USA.
pub(super) struct Layout {
    pub(super) frequencies: Table,
    pub(super) in_air: Table,
    pub(super) in_water: Table,
}

pub(super) fn layout_tables() -> Layout {
    let keys = ["Material", "a/h", "Mode"];
    let with_keys = |rest: &[&str]| {
        let mut columns = keys.to_vec();
        columns.extend_from_slice(rest);
        Table::new(&columns)
    };
    Layout {
        frequencies: with_keys(&[
            "in air: paper [Hz]",
            "ours [Hz]",
            "in water, original²: paper [Hz]",
            "ours [Hz]",
            "in water, improved³: paper [Hz]",
            "ours [Hz]",
        ]),
        in_air: with_keys(&[
            "in air: LS-DYNA/USA [Hz]",
            "Discrep.¹ paper [%]",
            "recomputed [%]",
            "ours vs LS-DYNA/USA [%]",
        ]),
        in_water: with_keys(&[
            "in water: LS-DYNA/USA [Hz]",
            "Discrep. original paper [%]",
            "recomputed (ours) [%]",
            "Discrep. improved paper [%]",
            "recomputed (ours) [%]",
        ]),
    }
}

impl Layout {
    pub(super) fn row(&mut self, row: &Row, ours: &[f64; 3], recomputed: &[f64; 3]) {
        let ours_vs = |k: usize, numerical: f64| (ours[k] - numerical) / ours[k] * 100.0;
        let keys = || {
            vec![
                row.material.clone(),
                row.a_over_h.clone(),
                format!("[{},{}]", row.mode.m, row.mode.n),
            ]
        };
        let mut frequencies = keys();
        frequencies.extend([
            row.air.as_printed(),
            format!("{:.1}", ours[0]),
            row.water_original.as_printed(),
            format!("{:.1}", ours[1]),
            row.water_improved.as_printed(),
            format!("{:.1}", ours[2]),
        ]);
        self.frequencies.row(frequencies);
        let mut in_air = keys();
        in_air.extend([
            row.air_numerical.as_printed(),
            row.discrep_air.as_printed(),
            format!("{:.2}", recomputed[0]),
            format!("{:.1}", ours_vs(0, row.air_numerical.value)),
        ]);
        self.in_air.row(in_air);
        let mut in_water = keys();
        in_water.extend([
            row.water_numerical.as_printed(),
            row.discrep_original.as_printed(),
            format!(
                "{:.1} ({:.1})",
                recomputed[1],
                ours_vs(1, row.water_numerical.value)
            ),
            row.discrep_improved.as_printed(),
            format!(
                "{:.1} ({:.1})",
                recomputed[2],
                ours_vs(2, row.water_numerical.value)
            ),
        ]);
        self.in_water.row(in_water);
    }
}
