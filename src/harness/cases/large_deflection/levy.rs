//! Levy (1942): the simply-supported square plate's large-deflection tables (NACA Report 737,
//! Tables 6, 9 and 10, second-hand) and two of their points as a second transcription reads
//! them, against the static von Kármán solution of [`crate::model::membrane`].

use crate::error::InputError;
use crate::harness::HarnessError;
use crate::harness::compare::{Check, CheckList, Kind, Tolerance};
use crate::harness::{Block, Section, Table};
use crate::model::membrane::{InplaneEdges, VonKarman, static_response, static_response_from};
use crate::model::plate::laminate::{Lamina, Laminate};
use crate::model::plate::{Plate, odd_modes};
use crate::numfmt::sig;
use crate::reference::ReferenceStore;

const FILE: &str = "literature/levy_square_simply_supported_points.csv";
const TABLES_FILE: &str = "literature/levy_1942_square_tables.csv";
/// The converged reference of our truncation: each load is solved again at 9 × 9 odd modes and
/// the difference is the tolerance's truncation share at that load.
const CONVERGED_MODES_PER_DIRECTION: u32 = 9;
/// Odd modes per direction: the centre deflection moves by 2e-4 of w/h from 5 to 7 (measured
/// while writing this case, at a/h = 200), far inside the points' ranges; 7 made the whole
/// case twice as slow (0.28 s against 0.14 s).
const MODES_PER_DIRECTION: u32 = 5;
/// Side-to-thickness ratio of the plate: thin enough that FSDT's shear (order (h/a)²) is far
/// below the points' reading range; Levy's plate is a classical (Kirchhoff) plate.
const A_OVER_H: f64 = 1000.0;

/// The `inplane_edges` cell of row `i` of the reference table `t` (the file `file`).
fn inplane_edges(
    store: &ReferenceStore,
    file: &str,
    t: &crate::reference::ReferenceTable,
    i: usize,
) -> Result<InplaneEdges, HarnessError> {
    match t.text(i, "inplane_edges")? {
        "immovable" => Ok(InplaneEdges::Immovable),
        "movable" => Ok(InplaneEdges::Movable),
        other => Err(InputError::Malformed {
            file: store.root.join(file),
            message: format!(
                "row {}: inplane_edges = {other:?}, expected \"immovable\" or \"movable\"",
                i + 1
            ),
        }
        .into()),
    }
}

/// The points against the model's static large-deflection solution; returns the section.
pub(super) fn levy_points(
    store: &ReferenceStore,
    checks: &mut CheckList,
) -> Result<Section, HarnessError> {
    let t = store.table(FILE)?;
    let mut table = Table::new(&[
        "in-plane edges",
        "q a⁴/(E h⁴)",
        "w_c/h, Levy (as read second-hand)",
        "w_c/h, ours",
        "w_c/h, linear",
    ]);
    for i in 0..t.rows.len() {
        let edges = inplane_edges(store, FILE, &t, i)?;
        let p_bar = t.number_where(i, "p_bar", |x| x > 0.0, "a load q a⁴/(E h⁴) > 0")?;
        let nu = t.number_where(i, "nu", |x| x > -1.0 && x < 0.5, "-1 < ν < 0.5")?;
        let from = t.number_where(i, "w_over_h_from", |x| x > 0.0, "w/h > 0")?;
        let to = t.number_where(i, "w_over_h_to", |x| x >= from, "w/h ≥ w_over_h_from")?;
        let solved = solve(edges, p_bar, nu, MODES_PER_DIRECTION, None)?;
        let ours = solved.w_center_over_h;
        table.row(vec![
            edges.name().to_string(),
            sig(p_bar, 4),
            format!("{} to {}", sig(from, 4), sig(to, 4)),
            sig(ours, 5),
            sig(solved.linear_w_center_over_h, 4),
        ]);
        checks.add(
            Kind::BeyondThePaper,
            format!("levy_1942/{}", edges.name()),
            Check {
                name: format!(
                    "Levy (1942), simply-supported square plate, {} edges, ν = {}: centre deflection w_c/h at q a⁴/(E h⁴) = {}",
                    edges.name(),
                    sig(nu, 3),
                    sig(p_bar, 4)
                ),
                source: format!(
                    "S. Levy, NACA TN 846 (1942), sections \"Edge Displacement Zero\" (immovable) and \"Edge Compression Zero\" (movable), as read in AnatoDu/plate-solver/src/plate_solver/benchmarks.py, commit 23b6c36 (reference/{FILE}, row {}); ours: static von Kármán Newton solve, {MODES_PER_DIRECTION} × {MODES_PER_DIRECTION} odd modes, a/h = {A_OVER_H}",
                    i + 1
                ),
                computed: ours,
                reference: 0.5 * (from + to),
                unit: "1".into(),
                tolerance: Tolerance::absolute(
                    0.5 * (to - from),
                    "the transcription gives the point only as the range w_c/h = from … to (its reading of Levy's table), so the check is that range",
                ),
                ..Check::default()
            },
        );
    }
    Ok(Section::new(
        "Levy (1942): two bracketed points, as a second transcription reads them",
        vec![
            Block::Text(format!(
                "The simply-supported square plate under uniform pressure, static, against two points of Levy's tables as a public repository reads them (reference/literature/README.md): w_c/h at one load for immovable and for movable (straight, force-free) edges, each given as a range. Ours: the static Newton solve of the same von Kármán equations the time-domain runs use, {MODES_PER_DIRECTION} × {MODES_PER_DIRECTION} odd modes, a/h = {A_OVER_H} (Levy's plate is classical). Levy's tables themselves, as a second transcription reads them, are the section above; Wang's (NACA TN 1462) remain unread.\n\n"
            )),
            Block::Table(table),
        ],
    ))
}

mod solve;
use solve::{Solved, Start, solve, solve_with};

/// The rows of Levy's tables whose printed value the model misses by more than the printed
/// digits and its own truncation at that load (measured when the tables were added,
/// 2026-12-22; the first, 29.4 and 99.4 were added on 2026-12-25, when the truncation share
/// became the one measured at each load instead of the largest load's, 15–25 times smaller):
/// (table, q a⁴/(E h⁴)). All share [`LEVY_SERIES_CAUSE`].
const DECLARED: &[(u32, f64)] = &[
    (9, 14.78),
    (9, 51.4),
    (9, 132.0),
    (9, 278.5),
    (10, 14.78),
    (10, 51.4),
    (10, 132.0),
    (10, 278.5),
    (6, 12.1),
    (6, 29.4),
    (6, 56.9),
    (6, 99.4),
    (6, 161.0),
    (6, 247.0),
    (6, 358.0),
    (6, 497.0),
];

/// Why the model and Levy's tables differ beyond his printed digits.
const LEVY_SERIES_CAUSE: &str = "Levy's values are those of a truncated double Fourier series (the transcription: his series \"oscillates in the centre deflection\" and he brackets the true value at the largest loads, 1.827 to 1.846 at 278.5 in Table 9 and 2.704 to 2.743 at 247 in Table 6, around his printed 1.846 and 2.742); ours moves by at most 5e-4 from 5 to 9 odd modes per direction (the tolerance's truncation share, measured at each load), so the 0.04-0.7 % gaps are taken as his series' error, which his stated accuracy (about 1 %) bounds";

/// Levy's stated accuracy of his series at the largest loads, as the transcription quotes it.
const LEVY_STATED_ACCURACY: f64 = 0.01;

/// The static load–deflection curves of the square plate, w_c/h against q a⁴/(E h⁴) from zero
/// to Levy's largest load of each edge condition (a load path of 24 solves each, continued from
/// the last), with Levy's printed deflections (Tables 9 and 6) as points.
pub(super) fn static_curves(
    store: &ReferenceStore,
) -> Result<crate::harness::figure::Panel, HarnessError> {
    use crate::harness::figure::{Panel, Series};
    let t = store.table(TABLES_FILE)?;
    let mut series = Vec::new();
    for (edges, table) in [(InplaneEdges::Immovable, 9.0), (InplaneEdges::Movable, 6.0)] {
        let mut printed = Vec::new();
        let mut nu = 0.316;
        for i in 0..t.rows.len() {
            if t.number(i, "table")? == table && t.text(i, "quantity")? == "w_center_over_h" {
                printed.push((t.number(i, "p_bar")?, t.printed(i, "value")?.value));
                nu = t.number(i, "nu")?;
            }
        }
        let largest = printed.iter().map(|p| p.0).fold(0.0, f64::max);
        let mut curve = vec![(0.0, 0.0)];
        let mut last: Option<Solved> = None;
        for k in 1..=24 {
            let p_bar = largest * k as f64 / 24.0;
            let s = solve(edges, p_bar, nu, MODES_PER_DIRECTION, last.as_ref())?;
            curve.push((p_bar, s.w_center_over_h));
            last = Some(s);
        }
        series.push(Series {
            label: format!("ours, {} edges (static Newton solve)", edges.name()),
            points: curve,
            markers: false,
            point_labels: Vec::new(),
        });
        series.push(Series {
            label: format!("Levy, Table {table} ({} edges)", edges.name()),
            points: printed,
            markers: true,
            point_labels: Vec::new(),
        });
    }
    Ok(Panel {
        title: "Square plate, uniform pressure, static (Levy 1942)".into(),
        x_label: "q a⁴/(E h⁴) [-]".into(),
        y_label: "w_c/h [-]".into(),
        series,
    })
}

/// One row of Levy's tables (`TABLES_FILE`).
struct LevyRow {
    table: u32,
    edges: InplaneEdges,
    p_bar: f64,
    edge_tension: bool,
    printed: crate::reference::PrintedValue,
    nu: f64,
}

/// The rows of `TABLES_FILE`, each field checked, naming the file, row and value.
fn read_levy_rows(store: &ReferenceStore) -> Result<Vec<LevyRow>, HarnessError> {
    let t = store.table(TABLES_FILE)?;
    let malformed = |i: usize, message: String| -> HarnessError {
        InputError::Malformed {
            file: store.root.join(TABLES_FILE),
            message: format!("row {}: {message}", i + 1),
        }
        .into()
    };
    let mut rows = Vec::new();
    for i in 0..t.rows.len() {
        let table = t.number_where(
            i,
            "table",
            |x| x >= 1.0 && x.fract() == 0.0,
            "a table number",
        )? as u32;
        let edges = inplane_edges(store, TABLES_FILE, &t, i)?;
        let edge_tension = match t.text(i, "quantity")? {
            "w_center_over_h" => false,
            "edge_tension" if edges == InplaneEdges::Immovable => true,
            other => {
                return Err(malformed(
                    i,
                    format!(
                        "quantity = {other:?}, expected \"w_center_over_h\", or \"edge_tension\" with immovable edges"
                    ),
                ));
            }
        };
        rows.push(LevyRow {
            table,
            edges,
            p_bar: t.number_where(i, "p_bar", |x| x > 0.0, "a load q a⁴/(E h⁴) > 0")?,
            edge_tension,
            printed: t.printed(i, "value")?,
            nu: t.number_where(i, "nu", |x| x > -1.0 && x < 0.5, "-1 < ν < 0.5")?,
        });
    }
    Ok(rows)
}

/// A load of Levy's tables: its edges, and the bits of its load and ν.
type LoadKey = (InplaneEdges, u64, u64);

/// One solve per load (a deflection and an edge tension share it), in ascending load per edge
/// condition, each continued from the last; and each load at the converged mode count too, our
/// truncation at that load.
fn solve_levy_loads(rows: &[LevyRow]) -> Result<Vec<(LoadKey, Solved, Solved)>, HarnessError> {
    let mut order: Vec<&LevyRow> = rows.iter().collect();
    order.sort_by(|x, y| {
        (x.edges.name(), x.nu, x.p_bar)
            .partial_cmp(&(y.edges.name(), y.nu, y.p_bar))
            .expect("finite loads")
    });
    let mut solved: Vec<(LoadKey, Solved, Solved)> = Vec::new();
    for row in order {
        let key = (row.edges, row.p_bar.to_bits(), row.nu.to_bits());
        if solved.iter().any(|(k, _, _)| *k == key) {
            continue;
        }
        let previous = solved
            .last()
            .filter(|((e, _, nu), _, _)| *e == row.edges && *nu == row.nu.to_bits());
        let next = solve(
            row.edges,
            row.p_bar,
            row.nu,
            MODES_PER_DIRECTION,
            previous.map(|(_, s, _)| s),
        )?;
        let converged = solve_with(
            row.edges,
            row.p_bar,
            row.nu,
            CONVERGED_MODES_PER_DIRECTION,
            Some(Start::Coarser(&next, MODES_PER_DIRECTION)),
        )?;
        solved.push((key, next, converged));
    }
    Ok(solved)
}

/// Levy's Tables 6, 9 and 10 (second-hand) against the static solution; returns the section.
pub(super) fn levy_tables(
    store: &ReferenceStore,
    checks: &mut CheckList,
) -> Result<Section, HarnessError> {
    let rows = read_levy_rows(store)?;
    let solved = solve_levy_loads(&rows)?;
    let mut table = Table::new(&[
        "Levy's table",
        "in-plane edges",
        "q a⁴/(E h⁴)",
        "quantity",
        "Levy (second-hand)",
        "ours",
        "gap",
        "linear w_c/h",
    ]);
    let mut largest_gap = 0.0f64;
    for (i, row) in rows.iter().enumerate() {
        let key = (row.edges, row.p_bar.to_bits(), row.nu.to_bits());
        let (_, ours, converged) = solved
            .iter()
            .find(|(k, _, _)| *k == key)
            .expect("solved above");
        let (computed, trunc, quantity, what) = if row.edge_tension {
            (
                ours.edge_tension,
                (ours.edge_tension - converged.edge_tension).abs(),
                "edge_tension",
                "average edge tension −p_x a²/(E h²) (the mean membrane stress of an edge over E h²/a²)",
            )
        } else {
            (
                ours.w_center_over_h,
                (ours.w_center_over_h - converged.w_center_over_h).abs(),
                "w_center_over_h",
                "centre deflection w_c/h",
            )
        };
        let gap = computed / row.printed.value - 1.0;
        largest_gap = largest_gap.max(gap.abs());
        table.row(vec![
            row.table.to_string(),
            row.edges.name().to_string(),
            sig(row.p_bar, 4),
            quantity.to_string(),
            row.printed.as_printed(),
            sig(computed, 5),
            crate::numfmt::percent(gap),
            sig(ours.linear_w_center_over_h, 4),
        ]);
        let declared = DECLARED
            .iter()
            .any(|&(table, p_bar)| table == row.table && p_bar == row.p_bar);
        checks.add(
            Kind::BeyondThePaper,
            format!("levy_1942/table_{}/{}/{}", row.table, quantity, sig(row.p_bar, 4)),
            Check {
                name: format!(
                    "Levy (1942), Table {}, simply-supported square plate, {} edges, ν = {}: {what} at q a⁴/(E h⁴) = {}",
                    row.table,
                    row.edges.name(),
                    sig(row.nu, 3),
                    sig(row.p_bar, 4)
                ),
                source: format!(
                    "S. Levy, NACA Report 737 (1942), Table {}, as read from the NTRS scan in validation/domains/plate.mjs of nathansenn/box3d-WEBGPU, commit 55777e3 (reference/{TABLES_FILE}, row {}); ours: static von Kármán Newton solve, {MODES_PER_DIRECTION} × {MODES_PER_DIRECTION} odd modes, a/h = {A_OVER_H}",
                    row.table,
                    i + 1
                ),
                computed,
                reference: row.printed.value,
                unit: "1".into(),
                tolerance: Tolerance::absolute(
                    row.printed.half_unit + trunc,
                    format!(
                        "half a unit of Levy's last printed digit ({}) plus our truncation at this load ({}: {MODES_PER_DIRECTION} against {CONVERGED_MODES_PER_DIRECTION} odd modes per direction)",
                        sig(row.printed.half_unit, 2),
                        sig(trunc, 2)
                    ),
                ),
                expected: if declared {
                    crate::harness::compare::Expected::KnownDiscrepancy {
                        cause: LEVY_SERIES_CAUSE.into(),
                        band: crate::harness::compare::Band::relative_around(
                            0.0,
                            LEVY_STATED_ACCURACY,
                            "the accuracy Levy states for his truncated series, about 1 % (quoted by the transcription)",
                        ),
                    }
                } else {
                    crate::harness::compare::Expected::Pass
                },
                ..Check::default()
            },
        );
    }
    checks.add(
        Kind::BeyondThePaper,
        "levy_1942/largest_gap",
        Check {
            name: format!(
                "largest relative gap between ours and the {} values of Levy's Tables 6, 9 and 10",
                rows.len()
            ),
            source: "S. Levy, NACA Report 737 (1942): the accuracy he states for his series, about 1 % at the largest loads, as quoted by the transcription (validation/domains/plate.mjs of nathansenn/box3d-WEBGPU)".into(),
            computed: largest_gap,
            reference: 0.0,
            unit: "1".into(),
            tolerance: Tolerance::absolute(
                LEVY_STATED_ACCURACY,
                "Levy's own statement of his series' accuracy (second-hand); it bounds the declared gaps above",
            ),
            ..Check::default()
        },
    );
    Ok(Section::new(
        "Levy (1942): Tables 6, 9 and 10 of the square plate, second-hand",
        vec![
            Block::Text(format!(
                "The simply-supported square plate under uniform pressure, ν = 0.316, static, against Levy's tables as a public repository reads them from the NTRS scan of NACA Report 737 (reference/literature/README.md): the centre deflection for immovable edges (Table 9) and for straight, force-free edges (Table 6), and the average edge tension for immovable edges (Table 10). Ours: the static Newton solve of the same von Kármán equations the time-domain runs use, {MODES_PER_DIRECTION} × {MODES_PER_DIRECTION} odd modes, a/h = {A_OVER_H}. The largest gap is {} of Levy's value, inside the about 1 % he states for his truncated series; the rows beyond his printed digits are declared with that cause.\n\n",
                crate::numfmt::percent(largest_gap)
            )),
            Block::Table(table),
        ],
    ))
}
#[cfg(test)]
mod tests;
