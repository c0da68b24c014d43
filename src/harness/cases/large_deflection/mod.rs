//! Large deflection (beyond the paper): the von Kármán membrane of
//! [`crate::model::membrane`] on the paper's thin steel plate (Sec. 5.1, Fig. 8(a): a = 400 mm,
//! a/h = 69.4, step loads of 10–100 kPa), against the exact solution of its one-mode equations,
//! its own small-load and late-time limits, and the paper's Sec. 5.1 statements about large
//! deflection re-examined from the computed peaks.
//!
//! Levy's (1942, NACA Report 737 = TN 846) Tables 6, 9 and 10 are checked as a public repository
//! reads them from the NTRS scan (16 values: w_c/h for both in-plane edge conditions and the
//! average edge tension), and two of his points as a second one reads them (`levy.rs`). The
//! reports themselves were not reachable here, so Levy's stress columns and Wang's (1948, NACA TN
//! 1462) tables are listed as untestable rather than typed from memory.

mod levy;

use crate::harness::HarnessError;
use crate::harness::claims::{Claim, Untestable};
use crate::harness::compare::{Check, CheckList, Kind, Relation, Tolerance};
use crate::harness::figure::{Figure, Panel, Series};
use crate::harness::{Block, CaseOutput, Section, Table};
use crate::model::daa1::ModalSystem;
use crate::model::fluid::Fluid;
use crate::model::fluid::added_mass::AddedMassModel;
use crate::model::load::incident::IncidentWave;
use crate::model::membrane::{InplaneEdges, VonKarman, static_response};
use crate::model::plate::Plate;
use crate::model::plate::basis::Mode;
use crate::numfmt::{percent, sig};
use crate::paper::{self, Paper};
use crate::reference::ReferenceStore;
use crate::schemes::Scheme;
use crate::simulate::solver;
use std::f64::consts::PI;

pub const NAME: &str = "large_deflection";
pub const TITLE: &str =
    "Large deflection (beyond the paper): von Kármán membrane on the thin steel plate";

/// Modes per direction of the dynamic runs: the thin plate's centre peak moves by < 0.1 % from
/// 3 × 3 to 6 × 6 modes (the deflection converges fast, `literature`'s mode table), at a quarter
/// of the membrane's cost.
const MODES: u32 = 3;
/// Step and duration of the thin plate's step runs: the linear first peak is at about 6 ms, the
/// membrane's earlier.
const TIME_STEP_S: f64 = 4e-6;
const DURATION_S: f64 = 8e-3;
/// The step pressures of Fig. 8(a) this case runs [Pa].
const PRESSURES_PA: [f64; 3] = [40e3, 70e3, 100e3];
/// The pressures of the figure's curves of the dynamic peaks: Fig. 8(a)'s range, 10 to 100 kPa
/// every 10 (the checked pressures among them).
const CURVE_PRESSURES_PA: [f64; 10] = [10e3, 20e3, 30e3, 40e3, 50e3, 60e3, 70e3, 80e3, 90e3, 100e3];
/// The paper's stated band about its analytical results (Sec. 5.1: "A relative error of ±15 %
/// (with respect to the analytical results) is shown in both plots").
const PAPER_BAND: f64 = 0.15;

fn step_system(
    plate: &Plate,
    p0_pa: f64,
    edges: Option<InplaneEdges>,
) -> Result<ModalSystem, HarnessError> {
    let linear = ModalSystem::plate(
        Fluid::SEA_WATER,
        IncidentWave::Step {
            peak_pressure_pa: p0_pa,
        },
        plate,
        MODES,
        AddedMassModel::PAPER_IMPROVED,
    );
    Ok(match edges {
        Some(e) => linear
            .with_membrane(plate, e)
            .map_err(crate::simulate::SimulationError::from)?,
        None => linear,
    })
}

/// Peak centre deflection over h of the thin plate's step run: the largest |w| over every step
/// (the run outputs once, at the end; its peak is taken on the Δt grid, as `simulate`'s is).
/// It was read off output rows every 50 steps, up to 0.155 % low (0.7289 against 0.72999 at
/// 100 kPa, immovable).
fn peak_over_h(
    plate: &Plate,
    p0_pa: f64,
    edges: Option<InplaneEdges>,
) -> Result<f64, HarnessError> {
    let system = step_system(plate, p0_pa, edges)?;
    let mut s = solver(Scheme::Exact, TIME_STEP_S, DURATION_S);
    s.output_every = crate::simulate::step_count(TIME_STEP_S, DURATION_S);
    let summary = crate::simulate::run(
        &system,
        &s,
        &[],
        crate::simulate::RunControl::default(),
        |_, _, _| Ok(()),
    )?;
    Ok(summary.peak_abs_deflection_m / plate.thickness_m())
}

pub fn run(store: &ReferenceStore) -> Result<CaseOutput, HarnessError> {
    let paper = Paper::load(store)?;
    let plate = paper.steel_plate(paper::THIN_SIDE_M);
    let mut checks = CheckList::new(NAME);
    let static_table = static_one_mode(&paper, &plate, &mut checks)?;
    let sweep = Sweep::run(&plate)?;
    let sweep_table = stiffening_checks(&sweep, &mut checks);
    small_load_checks(&plate, &sweep, &mut checks)?;
    let reading = limit_check(store, &plate, &sweep, &mut checks)?;
    let figure = figure(store, &sweep)?;
    let levy_tables = levy::levy_tables(store, &mut checks)?;
    let levy = levy::levy_points(store, &mut checks)?;
    Ok(CaseOutput {
        name: NAME.into(),
        title: TITLE.into(),
        reproduces: "Beyond the paper: the von Kármán membrane against the exact solution of its one-mode equations and its own small-load limit, Levy's (1942) static tables of the square plate (second-hand), and the paper's Sec. 5.1 statements about large deflection re-examined on Fig. 8(a)'s thin steel plate.".into(),
        checks: checks.records,
        sections: vec![
            Section::new(
                "Static one-mode response against its closed form",
                vec![
                    Block::Text("The square plate's one-mode membrane force is κ·W³ with κ by hand (movable κ = Eh·α⁴/8; immovable edges add Eh·α⁴/(4(1 − ν))); the static Newton solve of `src/model/membrane/mod.rs` against the real root of K·W + κ·W³ = c·q.\n\n".into()),
                    Block::Table(static_table),
                ],
            ),
            levy_tables,
            levy,
            Section::new(
                "Fig. 8(a) with the membrane",
                vec![
                    Block::Text(format!("Step pressures on the thin plate, {MODES} × {MODES} modes, improved added mass, the exact scheme with the membrane's kicks at Δt = {} µs over {} ms.\n\n", sig(TIME_STEP_S * 1e6, 2), sig(DURATION_S * 1e3, 2))),
                    Block::Table(sweep_table),
                    Block::Text(format!("\n{reading}\n")),
                ],
            ),
        ],
        figures: vec![figure],
        untestable: vec![
            Untestable::new(
                "Levy 1942 (NACA Report 737), first-hand, and its stress columns",
                "the membrane and extreme-fibre bending stresses of the simply-supported square plate under uniform pressure, against the load",
                "the report itself was not reachable here; the transcription this case checks (Tables 6, 9 and 10) carries only the centre deflection and the average edge tension",
            ),
            Untestable::new(
                "Wang 1948 (NACA TN 1462)",
                "centre deflection, membrane and extreme-fibre bending stresses of plates with a/b = 1.5 and 2 against the pressure",
                "the report was not reachable here, and no transcription of its tables was found",
            ),
        ],
        ..CaseOutput::default()
    })
}

/// Part 1: the static one-mode response against the closed form of its cubic.
fn static_one_mode(
    paper: &Paper,
    plate: &Plate,
    checks: &mut CheckList,
) -> Result<Table, HarnessError> {
    let h = plate.thickness_m();
    let basis = plate.basis();
    let one = [Mode { m: 1, n: 1 }];
    let steel = &paper.steel;
    let (e, nu) = (steel.youngs_modulus_pa, steel.poisson_ratio);
    let alpha = PI / plate.length_x_m;
    let k11 = plate.modal_stiffness_n_per_m3(one[0]);
    let c11 = basis.uniform_load_coefficient(one[0]);
    let mut static_table = Table::new(&[
        "edges",
        "q [kPa]",
        "W11/h, Newton",
        "W11/h, closed-form cubic",
        "W11/h, linear",
    ]);
    for edges in EDGES_BOTH {
        let vk = VonKarman::new(&basis, &plate.laminate.membrane_stiffness(), &one, edges)
            .map_err(crate::simulate::SimulationError::from)?;
        // Square plate, one mode: g = κ·W³ with κ = Eh·α⁴/8 (movable), plus
        // 2α²·Eh α²/(8(1 − ν)) for immovable edges (see the module tests of von_karman).
        let kappa = e
            * h
            * alpha.powi(4)
            * match edges {
                InplaneEdges::Movable => 1.0 / 8.0,
                InplaneEdges::Immovable => 1.0 / 8.0 + 1.0 / (4.0 * (1.0 - nu)),
            };
        for q in [20e3, 100e3] {
            let f = c11 * q;
            let newton = static_response(&vk, &[k11], &[f])
                .map_err(crate::simulate::SimulationError::from)?
                .w_m[0];
            // The real root of κW³ + K W − f = 0 (Cardano: one real root, K, κ > 0).
            let (p3, q2) = (k11 / (3.0 * kappa), -f / (2.0 * kappa));
            let root = (q2 * q2 + p3.powi(3)).sqrt();
            let cubic = (-q2 + root).cbrt() + (-q2 - root).cbrt();
            static_table.row(vec![
                edges.name().into(),
                sig(q / 1e3, 3),
                sig(newton / h, 6),
                sig(cubic / h, 6),
                sig(f / k11 / h, 4),
            ]);
            checks.add(
                Kind::Verification,
                format!("static_one_mode/{}/{}kpa", edges.name(), q / 1e3),
                Check {
                    name: format!(
                        "one-mode static W11 under {} kPa, {} edges: Newton solve vs the cubic",
                        sig(q / 1e3, 3),
                        edges.name()
                    ),
                    source: "exact solution: the real root of K·W + κ·W³ = c·q, the one-mode equations of src/model/membrane/mod.rs with κ by hand (Cardano)".into(),
                    computed: newton,
                    reference: cubic,
                    unit: "m".into(),
                    tolerance: Tolerance::relative(
                        1e-9,
                        "the Newton solve stops at a relative residual of 1e-12; Cardano's formula carries a few ulps",
                    ),
                    ..Check::default()
                },
            );
        }
    }
    Ok(static_table)
}

/// The in-plane edge conditions, immovable first.
const EDGES_BOTH: [InplaneEdges; 2] = [InplaneEdges::Immovable, InplaneEdges::Movable];

/// Part 2: Fig. 8(a)'s thin plate with and without the membrane, at the checked pressures
/// and the figure's.
struct Sweep {
    /// The runs' w_max/h: the linear one at the top pressure, then (immovable, movable) at
    /// each checked pressure, then at each of the figure's.
    runs: Vec<f64>,
    /// w_max/h per pascal of the linear model.
    unit: f64,
    /// (linear, immovable, movable) per checked pressure, flat.
    peaks: Vec<f64>,
}

impl Sweep {
    fn run(plate: &Plate) -> Result<Sweep, HarnessError> {
        // The linear model is linear in P0 (`step_sweep` checks it to 1e-9), so its peak is run
        // once, at the highest pressure, and scaled.
        let top_pa = PRESSURES_PA[PRESSURES_PA.len() - 1];
        // The checked pressures first, then the figure's curves.
        let jobs: Vec<(f64, Option<InplaneEdges>)> = std::iter::once((top_pa, None))
            .chain(
                PRESSURES_PA
                    .iter()
                    .chain(&CURVE_PRESSURES_PA)
                    .flat_map(|&p| [(p, Some(EDGES_BOTH[0])), (p, Some(EDGES_BOTH[1]))]),
            )
            .collect();
        let runs = crate::parallel::map(jobs.len(), threads(), &|k| {
            peak_over_h(plate, jobs[k].0, jobs[k].1)
        })
        .into_iter()
        .collect::<Result<Vec<f64>, HarnessError>>()?;
        // w_max/h per pascal of the linear model.
        let unit = runs[0] / top_pa;
        // (linear, immovable, movable) per pressure, flat.
        let peaks: Vec<f64> = PRESSURES_PA
            .iter()
            .enumerate()
            .flat_map(|(i, &p)| [unit * p, runs[1 + 2 * i], runs[2 + 2 * i]])
            .collect();
        Ok(Sweep { runs, unit, peaks })
    }
}

/// Threads for the case's parallel runs.
fn threads() -> usize {
    std::thread::available_parallelism().map_or(1, |n| n.get())
}

/// The sweep's table, and its checks of the membrane's stiffening at the top pressure.
fn stiffening_checks(sweep: &Sweep, checks: &mut CheckList) -> Table {
    let peaks = &sweep.peaks;
    let mut sweep_table = Table::new(&[
        "P0 [kPa]",
        "w_max/h, linear",
        "w_max/h, immovable",
        "change",
        "w_max/h, movable",
        "change",
    ]);
    let mut series: [Vec<(f64, f64)>; 3] = Default::default();
    for (i, &p0) in PRESSURES_PA.iter().enumerate() {
        let (lin, imm, mov) = (peaks[3 * i], peaks[3 * i + 1], peaks[3 * i + 2]);
        sweep_table.row(vec![
            sig(p0 / 1e3, 3),
            sig(lin, 4),
            sig(imm, 4),
            percent(imm / lin - 1.0),
            sig(mov, 4),
            percent(mov / lin - 1.0),
        ]);
        for (s, v) in series.iter_mut().zip([lin, imm, mov]) {
            s.push((p0 / 1e3, v));
        }
    }
    let last = PRESSURES_PA.len() - 1;
    let (lin_top, imm_top, mov_top) = (peaks[3 * last], peaks[3 * last + 1], peaks[3 * last + 2]);
    checks.add(
        Kind::Verification,
        "stiffening/immovable_below_movable",
        Check {
            name: "at 100 kPa immovable edges lower the peak more than movable ones".into(),
            source: "model vs model: w_max/h with immovable edges (computed) against movable (reference); the immovable membrane carries the mean stretching the movable one releases".into(),
            computed: imm_top,
            reference: mov_top,
            unit: "-".into(),
            relation: Relation::AtMost,
            tolerance: Tolerance::absolute(0.0, "one-sided"),
            ..Check::default()
        },
    );
    checks.add(
        Kind::Verification,
        "stiffening/movable_below_linear",
        Check {
            name: "at 100 kPa the movable membrane lowers the peak below the linear one".into(),
            source: "model vs model: w_max/h with movable edges (computed) against the linear model (reference)".into(),
            computed: mov_top,
            reference: lin_top,
            unit: "-".into(),
            relation: Relation::AtMost,
            tolerance: Tolerance::absolute(0.0, "one-sided"),
            ..Check::default()
        },
    );
    sweep_table
}

/// Part 3: the small-load limit, a load whose linear peak is w_max/h = 0.1 (by
/// proportionality).
fn small_load_checks(
    plate: &Plate,
    sweep: &Sweep,
    checks: &mut CheckList,
) -> Result<(), HarnessError> {
    let unit = sweep.unit;
    let small_pa = 0.1 / unit;
    let small = crate::parallel::map(2, threads(), &|k| {
        peak_over_h(plate, small_pa, Some(EDGES_BOTH[k]))
    })
    .into_iter()
    .collect::<Result<Vec<f64>, HarnessError>>()?;
    for (k, edges) in EDGES_BOTH.iter().enumerate() {
        checks.add(
            Kind::Verification,
            format!("small_load_limit/{}", edges.name()),
            Check {
                name: format!(
                    "at a linear w_max/h of 0.1 the {} membrane leaves the peak within 1 %",
                    edges.name()
                ),
                source: format!(
                    "model vs model: w_max/h with the membrane (computed) against the linear model's 0.1 (reference, the linear peak scaled to P0 = {} kPa)",
                    sig(small_pa / 1e3, 4)
                ),
                computed: small[k],
                reference: unit * small_pa,
                unit: "-".into(),
                tolerance: Tolerance::relative(
                    0.01,
                    "the issue's small-load bound: the membrane force is cubic, of order (w/h)² against bending",
                ),
                ..Check::default()
            },
        );
    }
    Ok(())
}

/// Part 4: Sec. 5.1 re-examined, the linear w_max/h at which the membrane moves the peak by the
/// paper's ±15 % band, by linear interpolation in the sweep. Returns the reading.
fn limit_check(
    store: &ReferenceStore,
    plate: &Plate,
    sweep: &Sweep,
    checks: &mut CheckList,
) -> Result<String, HarnessError> {
    let (peaks, unit) = (&sweep.peaks, sweep.unit);
    let crossing = |with: usize| -> Option<f64> {
        let change = |i: usize| 1.0 - peaks[3 * i + with] / peaks[3 * i];
        (1..PRESSURES_PA.len()).find_map(|i| {
            let (c0, c1) = (change(i - 1), change(i));
            (c0 < PAPER_BAND && c1 >= PAPER_BAND).then(|| {
                let f = (PAPER_BAND - c0) / (c1 - c0);
                peaks[3 * (i - 1)] + f * (peaks[3 * i] - peaks[3 * (i - 1)])
            })
        })
    };
    let limit = paper_limit(store)?;
    let at_limit_pa = limit / unit;
    let at_limit = crate::parallel::map(2, threads(), &|k| {
        peak_over_h(plate, at_limit_pa, Some(EDGES_BOTH[k]))
    })
    .into_iter()
    .collect::<Result<Vec<f64>, HarnessError>>()?;
    let valid_claim = Claim::new(
        "Sec. 5.1",
        "the current analytical (DAA1) results correlate well with those of LS-DYNA/USA (DAA1) up to w_max/h ≤ 0.5",
    );
    checks.add(
        Kind::Reproduction,
        "claim/membrane_within_band_at_the_limit",
        Check {
            name: "at the stated limit w_max/h = 0.5 the immovable membrane moves the thin plate's peak by less than the paper's ±15 % band".into(),
            source: valid_claim.cited_with(&format!(
                "1 − (w_max/h with immovable edges)/(linear w_max/h) at the P0 = {} kPa of a linear w_max/h of 0.5 (computed) against the ±15 % band of Fig. 8 (reference)",
                sig(at_limit_pa / 1e3, 4)
            )),
            computed: 1.0 - at_limit[0] / limit,
            reference: PAPER_BAND,
            unit: "-".into(),
            relation: Relation::AtMost,
            tolerance: Tolerance::absolute(0.0, "one-sided: the band is the paper's own"),
            claim: Some(valid_claim),
            ..Check::default()
        },
    );
    let mut reading = format!(
        "At the paper's limit, a linear w_max/h of 0.5 (P0 = {} kPa), the membrane lowers the thin plate's peak by {} (immovable edges) and {} (movable).",
        sig(at_limit_pa / 1e3, 4),
        percent(1.0 - at_limit[0] / limit),
        percent(1.0 - at_limit[1] / limit)
    );
    for (label, with) in [("immovable", 1), ("movable", 2)] {
        reading.push_str(&match crossing(with) {
            Some(w) => format!(
                " With {label} edges the change reaches the paper's ±15 % band at a linear w_max/h of about {} (interpolated in the sweep).",
                sig(w, 2)
            ),
            None => format!(
                " With {label} edges the change stays below the paper's ±15 % band over the sweep."
            ),
        });
    }
    Ok(reading)
}

/// The dynamic peaks as curves against the load, beside Levy's static curves.
fn figure(store: &ReferenceStore, sweep: &Sweep) -> Result<Figure, HarnessError> {
    let (runs, unit) = (&sweep.runs, sweep.unit);
    // From zero (the linear one through the origin).
    let curve = |with: usize| -> Vec<(f64, f64)> {
        let offset = 1 + 2 * PRESSURES_PA.len();
        std::iter::once((0.0, 0.0))
            .chain(CURVE_PRESSURES_PA.iter().enumerate().map(|(i, &p)| {
                let v = match with {
                    0 => unit * p,
                    _ => runs[offset + 2 * i + with - 1],
                };
                (p / 1e3, v)
            }))
            .collect()
    };
    let line = |label: &str, points: Vec<(f64, f64)>| Series {
        label: label.into(),
        points,
        markers: false,
        point_labels: Vec::new(),
    };
    let levy_panel = levy::static_curves(store)?;
    Ok(Figure::new(
        "large_deflection_thin_steel.svg",
        "Left: Fig. 8(a)'s thin steel plate (a/h = 69.4) under step pressures, the peak w_max/h of the linear model and of the von Kármán membrane against the load (10 to 100 kPa every 10; the table above holds the checked pressures). Right: the static centre deflection of the square plate against Levy's load q a⁴/(E h⁴), from zero to his largest load, with both in-plane edge conditions and his printed values",
        vec![
            Panel {
                title: "Thin steel plate, step load (3 × 3 modes)".into(),
                x_label: "P0 [kPa]".into(),
                y_label: "w_max/h [-]".into(),
                series: vec![
                    line("linear (the paper's model)", curve(0)),
                    line("von Kármán, immovable edges", curve(1)),
                    line("von Kármán, movable edges", curve(2)),
                ],
            },
            levy_panel,
        ],
        2,
    ))
}

/// The paper's stated validity limit w_max/h (Sec. 5.1), from the prose reference.
fn paper_limit(store: &ReferenceStore) -> Result<f64, HarnessError> {
    Ok(crate::harness::prose::Prose::load(store)?
        .get("validity_deflection_ratio")?
        .printed
        .value)
}
