//! The plates of the "How good is DAA1?" case: the steel plate under the Sec. 3.2 step load and
//! the CFRP plate under the Sec. 3.3 wave, each set in an infinite rigid baffle. Exact acoustics
//! (the modal retarded kernels of [`crate::model::fluid::retarded_plate`]) against DAA1 baffled with
//! Greenspon's, the improved and the exact added mass (uncoupled and coupled), and the paper's
//! isolated plate for contrast, all on the same M × M odd modes so that only the fluid model
//! differs.

use crate::harness::HarnessError;
use crate::harness::compare::{Check, CheckList, Kind, Tolerance, slug};
use crate::harness::curves::{Curve, metrics_table};
use crate::harness::figure::{Figure, Panel, Series, history_series};
use crate::harness::output::Table;
use crate::harness::{Block, Section};
use crate::model::daa1::ModalSystem;
use crate::model::fluid::Fluid;
use crate::model::fluid::added_mass::AddedMassModel;
use crate::model::fluid::rayleigh::modal_added_mass;
use crate::model::fluid::retarded::RetardedSample;
use crate::model::fluid::retarded_plate::{
    ModalKernels, baffled_plate_system, modal_added_mass_by_distance,
};
use crate::model::load::incident::IncidentWave;
use crate::model::plate::Plate;
use crate::model::plate::basis::odd_modes;
use crate::numfmt::{percent, sig};
use crate::simulate::History;

/// Odd modes per direction of every model here: the paper finds M = 3 enough for the
/// deflection (Sec. 4.3), and the exact reference's peak moves by 0.035 % from M = 3 to 4 on
/// the steel plate (the convergence table of each section, and `tests/model/retarded.rs`).
pub const MODES_PER_DIRECTION: u32 = 3;
/// The step of the mode-convergence table (coarser than the comparison's 0.1 µs: it compares
/// mode counts with each other, at second order in Δt).
const CONVERGENCE_TIME_STEP_S: f64 = 2e-7;
/// The mode-convergence runs end at this multiple of the comparison's peak time (exact
/// acoustics, M = 3): the baffled plate's first peak is its largest (radiation damping), and
/// the table compares the peaks of the mode counts, not their late histories.
const CONVERGENCE_WINDOW_PER_PEAK_TIME: f64 = 2.0;

/// The span of the mode-convergence runs: twice the peak time, within the run's duration.
fn convergence_window_s(duration_s: f64, peak_time_s: f64) -> f64 {
    (CONVERGENCE_WINDOW_PER_PEAK_TIME * peak_time_s).min(duration_s)
}

/// Late time under a step load: both reach the static deflection of the same modes under 2P0.
const LATE_S: f64 = 0.02;
const LATE_TIME_STEP_S: f64 = 1e-6;
/// The kernels' late-time limit against the grid's modal added mass: the accuracy asserted
/// for the grid (`tests/model/added_mass.rs`: < 1e-4 of the diagonal).
const ADDED_MASS_AGREEMENT: f64 = 1e-4;

/// One baffled plate of the case.
pub struct PlateConfiguration {
    /// "steel plate, step load (Sec. 3.2)".
    pub label: &'static str,
    /// "steel" (check names).
    pub short: &'static str,
    /// "Steel, step 2.5 MPa" (figure titles: which plate and load).
    pub short_title: &'static str,
    pub plate: Plate,
    pub wave: IncidentWave,
    pub duration_s: f64,
    pub figure_file: &'static str,
    /// Check the kernels' two limits here (once per plate geometry: the kernels depend on the
    /// plate's size and the water only).
    pub check_kernel_limits: bool,
}

fn peak_of(s: &[RetardedSample]) -> (f64, f64) {
    s.iter().fold((f64::NEG_INFINITY, 0.0), |(w, t), x| {
        if x.w_m > w { (x.w_m, x.t_s) } else { (w, t) }
    })
}

fn exact_curve(s: &[RetardedSample], f: impl Fn(&RetardedSample) -> f64) -> Curve {
    Curve::new(s.iter().map(|x| x.t_s).collect(), s.iter().map(f).collect())
}

fn daa1_curve(h: &History, f: impl Fn(&crate::simulate::Sample) -> f64) -> Curve {
    Curve::new(
        h.samples.iter().map(|s| s.t_s).collect(),
        h.samples.iter().map(f).collect(),
    )
}

/// The section, its checks (added to `checks`) and its figure.
pub fn plate_section(
    checks: &mut CheckList,
    fluid: &Fluid,
    config: &PlateConfiguration,
    dt_s: f64,
    peak_accuracy: f64,
    static_accuracy: f64,
) -> Result<(Section, Figure), HarnessError> {
    let plate = &config.plate;
    let modes = odd_modes(MODES_PER_DIRECTION);
    let short = config.short;

    // The two limits in the kernels themselves.
    let kernels = ModalKernels::new(&plate.basis(), &modes);
    let n = modes.len();
    let grid = modal_added_mass(fluid, &plate.basis(), &modes);
    if config.check_kernel_limits {
        let size = format!(
            "{} m × {} m plate",
            sig(plate.length_x_m, 3),
            sig(plate.length_y_m, 3)
        );
        kernel_limit_checks(checks, fluid, &kernels, &grid, &size);
    }

    let (exact, histories) = histories(fluid, config, &grid, dt_s)?;
    let (w_exact, t_exact) = peak_of(&exact);
    let table = super::peak_table(
        "model (centre)",
        (w_exact, t_exact),
        histories
            .iter()
            .map(|(label, h)| (label.to_string(), h.peak_deflection())),
    );
    let coupled = &histories[3].1;
    let (w_coupled, _) = coupled.peak_deflection();
    checks.add(Kind::BeyondThePaper, format!("{}/daa1_peak", slug(short)), Check {
        name: format!("{short}: DAA1 baffled with the exact added-mass matrix, peak deflection against exact acoustics"),
        source: format!("exact solution: the modal retarded kernels of the baffled plate ({n} modes, Δt = {} µs, second order; src/model/fluid/retarded_plate.rs); DAA1 on the same modes with the exact integrator", sig(dt_s * 1e6, 2)),
        computed: w_coupled,
        reference: w_exact,
        unit: "m".into(),
        tolerance: Tolerance::relative(peak_accuracy, "declared before the run: DAA1 is exact at both ends, a few per cent expected in between"),
        ..Check::default()
    });

    late_time_checks(checks, fluid, config, &grid, static_accuracy)?;
    let convergence = convergence_table(fluid, config, t_exact);
    let exact_w = exact_curve(&exact, |s| s.w_m);
    let sg = |h: &History| crate::harness::curves::metrics(&exact_w, &daa1_curve(h, |s| s.w_m));
    let (w_greenspon, _) = histories[0].1.peak_deflection();
    let (greenspon, exact_mass) = (sg(&histories[0].1), sg(coupled));
    let greenspon_note = if (w_greenspon - w_exact).abs() < (w_coupled - w_exact).abs()
        && greenspon.sg_comprehensive > exact_mass.sg_comprehensive
    {
        format!(
            " Greenspon's peak is closer ({}), but its history is not (Sprague–Geers C {} against {}, phase P {} against {}): its added mass, below the exact one, offsets DAA1's low peak while its phase error grows.",
            percent((w_greenspon - w_exact) / w_exact),
            sig(greenspon.sg_comprehensive, 3),
            sig(exact_mass.sg_comprehensive, 3),
            sig(greenspon.sg_phase, 3),
            sig(exact_mass.sg_phase, 3)
        )
    } else {
        String::new()
    };
    let exact_p = exact_curve(&exact, |s| s.p_total_pa);
    let rows: Vec<(String, Curve)> = histories
        .iter()
        .map(|(label, h)| (format!("exact → {label}"), daa1_curve(h, |s| s.w_m)))
        .collect();
    let (metrics, metrics_note) = metrics_table(
        &rows
            .iter()
            .map(|(l, c)| (l.as_str(), &exact_w, c))
            .collect::<Vec<_>>(),
    );
    let pressure_rows: Vec<(String, Curve)> = histories
        .iter()
        .map(|(label, h)| (format!("exact → {label}"), daa1_curve(h, |s| s.p_total_pa)))
        .collect();
    let (pressure_metrics, _) = metrics_table(
        &pressure_rows
            .iter()
            .map(|(l, c)| (l.as_str(), &exact_p, c))
            .collect::<Vec<_>>(),
    );

    let figure = figure(config, &exact, &histories, &exact_w, &exact_p);
    let section = Section::new(
        &format!("The {}, baffled", config.label),
        vec![
            Block::Table(table),
            Block::Text(format!(
                "\nEvery model has the same {n} modes, so only the fluid differs. With the exact added-mass matrix (DAA1 in Geers's matrix form), DAA1's peak is {} from exact acoustics.{greenspon_note} The isolated plate of the paper is the contrast of configuration, not of the fluid model.\n",
                percent((w_coupled - w_exact) / w_exact)
            )),
            Block::Table(metrics),
            Block::Text(metrics_note),
            Block::Text("\nThe total pressure at the centre, the same modal sum in every model (2Pi + Σ φ_i p_i baffled, Pi + Σ φ_i p_i isolated):\n".into()),
            Block::Table(pressure_metrics),
            Block::Text(format!(
                "\nThe exact reference converges in the modes (Δt = {} µs, the peak over the first {} ms, twice the peak time above):\n",
                sig(CONVERGENCE_TIME_STEP_S * 1e6, 2),
                sig(convergence_window_s(config.duration_s, t_exact) * 1e3, 3)
            )),
            Block::Table(convergence),
        ],
    );
    Ok((section, figure))
}

/// The label of the paper's isolated plate among the histories.
const ISOLATED_LABEL: &str = "DAA1 isolated (the paper's model), Greenspon";

/// The histories: exact acoustics, DAA1 baffled with each added mass, the paper's isolated
/// plate (last).
#[allow(clippy::type_complexity)]
fn histories(
    fluid: &Fluid,
    config: &PlateConfiguration,
    grid: &crate::model::fluid::rayleigh::ModalAddedMass,
    dt_s: f64,
) -> Result<(Vec<RetardedSample>, Vec<(&'static str, History)>), HarnessError> {
    let plate = &config.plate;
    let modes = odd_modes(MODES_PER_DIRECTION);
    let steps = (config.duration_s / dt_s).round() as usize;
    let exact = baffled_plate_system(fluid, plate, &modes, dt_s).response(&config.wave, steps);
    let run = |system: &ModalSystem| super::run_daa1(system, dt_s, config.duration_s);
    let baffled = |added_mass: AddedMassModel| {
        ModalSystem::plate_with_exact_added_mass(*fluid, config.wave, plate, added_mass, grid)
            .baffled()
    };
    let daa1_models = [
        ("DAA1 baffled, Greenspon", AddedMassModel::Greenspon),
        ("DAA1 baffled, improved", AddedMassModel::PAPER_IMPROVED),
        (
            "DAA1 baffled, exact added mass (uncoupled)",
            AddedMassModel::Rayleigh,
        ),
        (
            "DAA1 baffled, exact added-mass matrix (coupled)",
            AddedMassModel::RayleighCoupled,
        ),
    ];
    let mut histories: Vec<(&'static str, History)> = Vec::new();
    for (label, model) in daa1_models {
        histories.push((label, run(&baffled(model))?));
    }
    let isolated = ModalSystem::plate_with_exact_added_mass(
        *fluid,
        config.wave,
        plate,
        AddedMassModel::Greenspon,
        grid,
    );
    histories.push((ISOLATED_LABEL, run(&isolated)?));
    Ok((exact, histories))
}

/// Late time under a step load of the same peak pressure: exact acoustics and DAA1 reach the
/// static deflection.
fn late_time_checks(
    checks: &mut CheckList,
    fluid: &Fluid,
    config: &PlateConfiguration,
    grid: &crate::model::fluid::rayleigh::ModalAddedMass,
    static_accuracy: f64,
) -> Result<(), HarnessError> {
    let (plate, short) = (&config.plate, config.short);
    let modes = odd_modes(MODES_PER_DIRECTION);
    let n = modes.len();
    let p0 = config.wave.peak_pressure_pa();
    let step = IncidentWave::Step {
        peak_pressure_pa: p0,
    };
    let late_steps = (LATE_S / LATE_TIME_STEP_S).round() as usize;
    let late_system = baffled_plate_system(fluid, plate, &modes, LATE_TIME_STEP_S);
    let static_w: f64 = (0..n)
        .map(|i| {
            late_system.probe[i] * 2.0 * late_system.load_coefficient[i] * p0
                / late_system.stiffness_n_per_m3[i]
        })
        .sum();
    let exact_late = late_system
        .response(&step, late_steps)
        .last()
        .map_or(f64::NAN, |s| s.w_m);
    let daa1_late = super::run_daa1(
        &ModalSystem::plate_with_exact_added_mass(
            *fluid,
            step,
            plate,
            AddedMassModel::RayleighCoupled,
            grid,
        )
        .baffled(),
        LATE_TIME_STEP_S,
        LATE_S,
    )?
    .samples
    .last()
    .map_or(f64::NAN, |s| s.w_m);
    for (label, w) in [
        ("exact acoustics", exact_late),
        ("DAA1 (exact added-mass matrix)", daa1_late),
    ] {
        checks.add(Kind::Verification, format!("{}/static/{}", slug(short), slug(label)), Check {
            name: format!("{short}: late time, {label} reaches the static deflection under a step load"),
            source: format!("exact solution: static equilibrium of the same {n} modes under the blocked pressure 2P0, Σ φ_i·2c_i·P0/K_i, at t = {LATE_S} s"),
            computed: w,
            reference: static_w,
            unit: "m".into(),
            tolerance: Tolerance::relative(static_accuracy, "radiation damping leaves the oscillation below 1e-3 of the static deflection"),
            ..Check::default()
        });
    }
    Ok(())
}

/// Convergence of the exact reference in the modes, over twice the peak time `t_exact`.
fn convergence_table(fluid: &Fluid, config: &PlateConfiguration, t_exact: f64) -> Table {
    let plate = &config.plate;
    let mut convergence = Table::new(&[
        "modes (M × M)",
        "peak w [mm], exact acoustics",
        "change from the previous M",
    ]);
    let mut previous: Option<f64> = None;
    let window_s = convergence_window_s(config.duration_s, t_exact);
    for m in 1..=MODES_PER_DIRECTION + 1 {
        let s = baffled_plate_system(fluid, plate, &odd_modes(m), CONVERGENCE_TIME_STEP_S)
            .response(
                &config.wave,
                (window_s / CONVERGENCE_TIME_STEP_S).round() as usize,
            );
        let (w, _) = peak_of(&s);
        table_convergence_row(&mut convergence, m, w, previous);
        previous = Some(w);
    }
    convergence
}

/// The figure: deflection and pressure of every model, and each baffled model minus exact.
fn figure(
    config: &PlateConfiguration,
    exact: &[RetardedSample],
    histories: &[(&'static str, History)],
    exact_w: &Curve,
    exact_p: &Curve,
) -> Figure {
    let n = odd_modes(MODES_PER_DIRECTION).len();
    let exact_series = |f: &dyn Fn(&RetardedSample) -> f64| Series {
        label: "exact acoustics, baffled".into(),
        points: exact
            .iter()
            .step_by(10)
            .map(|s| (s.t_s * 1e3, f(s)))
            .collect(),
        markers: false,
        point_labels: Vec::new(),
    };
    let mut w_series = vec![exact_series(&|s| s.w_m * 1e3)];
    for (label, h) in histories {
        w_series.push(history_series(label, h, |s| s.w_m * 1e3));
    }
    let mut p_series = vec![exact_series(&|s| s.p_total_pa / 1e6)];
    // The same models in the same order (and colours) as the deflection panel.
    for (label, h) in histories {
        p_series.push(history_series(label, h, |s| s.p_total_pa / 1e6));
    }
    // What the top panels cannot show (the DAA1 curves lie within a line width of each
    // other): each baffled DAA1 model minus exact acoustics, the exact zero line first so that
    // every model keeps its colour.
    let difference_series =
        |exact: &Curve, f: &dyn Fn(&crate::simulate::Sample) -> f64, scale: f64| {
            let mut series = vec![Series {
                label: "exact acoustics, baffled (zero)".into(),
                points: vec![(0.0, 0.0), (config.duration_s * 1e3, 0.0)],
                markers: false,
                point_labels: Vec::new(),
            }];
            for (label, h) in histories.iter().filter(|(l, _)| *l != ISOLATED_LABEL) {
                series.push(Series {
                    label: label.to_string(),
                    points: h
                        .samples
                        .iter()
                        .map(|s| (s.t_s * 1e3, (f(s) - exact.at(s.t_s)) * scale))
                        .collect(),
                    markers: false,
                    point_labels: Vec::new(),
                });
            }
            series
        };
    let w_difference = difference_series(exact_w, &|s| s.w_m, 1e6);
    let p_difference = difference_series(exact_p, &|s| s.p_total_pa, 1e-6);
    Figure::new(
        config.figure_file,
        &format!(
            "How good is DAA1? The {}, in an infinite baffle ({n} modes): exact acoustics against DAA1 with each added mass, and the paper's isolated plate",
            config.label
        ),
        vec![
            Panel {
                title: format!("{}: centre deflection", config.short_title),
                x_label: "t [ms]".into(),
                y_label: "w [mm]".into(),
                series: w_series,
            },
            Panel {
                title: format!("{}: total pressure at the centre", config.short_title),
                x_label: "t [ms]".into(),
                y_label: "p [MPa]".into(),
                series: p_series,
            },
            Panel {
                title: format!("{}: deflection, DAA1 − exact", config.short_title),
                x_label: "t [ms]".into(),
                y_label: "Δw [µm]".into(),
                series: w_difference,
            },
            Panel {
                title: format!("{}: pressure, DAA1 − exact", config.short_title),
                x_label: "t [ms]".into(),
                y_label: "Δp [MPa]".into(),
                series: p_difference,
            },
        ],
        2,
    )
}

/// The kernels' early-time limit (ρw·cw·I) and late-time limit (the grid's modal added-mass
/// matrix) as checks.
fn kernel_limit_checks(
    checks: &mut CheckList,
    fluid: &Fluid,
    kernels: &ModalKernels,
    grid: &crate::model::fluid::rayleigh::ModalAddedMass,
    plate: &str,
) {
    let rho_c = fluid.impedance_pa_s_per_m();
    let n = kernels.modes().len();
    let h0 = kernels.kernel_pa_s_per_m(fluid, 0.0);
    // The entry farthest from ρw·cw·δ_ij: (i, j, 𝓗_ij(0), ρw·cw·δ_ij).
    let early = (0..n * n)
        .map(|k| {
            let identity = if k / n == k % n { rho_c } else { 0.0 };
            (k / n, k % n, h0[k], identity)
        })
        .max_by(|a, b| (a.2 - a.3).abs().total_cmp(&(b.2 - b.3).abs()))
        .unwrap_or((0, 0, f64::NAN, rho_c));
    checks.add(Kind::Verification, format!("kernels/{}/early", slug(plate)), Check {
        name: format!("{plate}: early time, the modal kernels start at ρw·cw·I"),
        source: format!("exact solution: 𝓗_ij(0) of the modal retarded kernels ({n} modes, src/model/fluid/retarded_plate.rs) against ρw·cw·δ_ij (orthogonal modes, plane-wave radiation), at the entry farthest from it, (i, j) = ({}, {}); Eq. (5) at high frequency", early.0 + 1, early.1 + 1),
        computed: early.2,
        reference: early.3,
        unit: "Pa·s/m".into(),
        tolerance: Tolerance::absolute(1e-12 * rho_c, "closed-form correlations on an angular Gauss rule: rounding, 1e-12 of ρw·cw"),
        ..Check::default()
    });
    let by_distance = modal_added_mass_by_distance(fluid, kernels, 1.0);
    let grid_matrix = &grid.areal_kg_per_m2;
    // The entry farthest from the grid's matrix: (i, j).
    let (i, j) = (0..n * n)
        .map(|k| (k / n, k % n))
        .max_by(|a, b| {
            let gap = |(i, j): (usize, usize)| (by_distance[(i, j)] - grid_matrix[(i, j)]).abs();
            gap(*a).total_cmp(&gap(*b))
        })
        .unwrap_or((0, 0));
    checks.add(Kind::Verification, format!("kernels/{}/late", slug(plate)), Check {
        name: format!("{plate}: late time, the modal kernels integrate to the modal added-mass matrix"),
        source: format!("exact solution: ∫𝓗_ij dτ by Gauss–Legendre in (r, θ) against 𝓜_ij of the Rayleigh integral on its grid (src/model/fluid/rayleigh.rs; grid estimate {}), at the entry of the largest difference, (i, j) = ({}, {}); Eq. (5) at low frequency", sig(grid.estimated_rel_error, 2), i + 1, j + 1),
        computed: by_distance[(i, j)],
        reference: grid_matrix[(i, j)],
        unit: "kg/m²".into(),
        tolerance: Tolerance::absolute(ADDED_MASS_AGREEMENT * grid.diagonal(0), "the accuracy asserted for the grid's matrix (tests/model/added_mass.rs), relative to 𝓜_11"),
        ..Check::default()
    });
}

fn table_convergence_row(table: &mut Table, m: u32, w: f64, previous: Option<f64>) {
    table.row(vec![
        format!("{m} × {m}"),
        sig(w * 1e3, 5),
        previous.map_or("—".into(), |p| percent((w - p) / p)),
    ]);
}
