//! Stresses (beyond the paper; Sec. 6: "the current formulations can be readily extended to
//! analyze stresses and strains"): the whole-plate stress field of
//! [`crate::model::stress::field`] on a thin square steel plate (a/h = 100) under a step load,
//! from the static Navier solution to the dynamic peak.
//!
//! - Static: the centre stress of the Navier solution against Timoshenko & Woinowsky-Krieger's
//!   moment coefficient (Mx = 0.0479 q a², ν = 0.3; via Roark's Table 11.4, second-hand, the
//!   file the `literature` case reads), and its convergence in the number of modes.
//! - Late time of a damped run: the plate in water, in an infinite baffle, under a step: the
//!   fluid damps the fundamental and the late-time centre deflection is that of the static
//!   solution of the blocked pressure 2·P0 (the higher modes, which weigh more in the stresses,
//!   ring on for tens of seconds: said in the report, not checked).
//! - Late time of a structurally damped run: the same plate in air with a modal damping ratio
//!   ζ = 2 % (`structure.damping_ratio`, beyond the paper), where every mode settles within
//!   seconds, so the late-time centre stress is checked against the static solution and
//!   Timoshenko's moment.
//! - Lightly damped: the same plate in air, where the radiation damping is light. Every
//!   odd-odd mode's classical frequency ratio ω_mn/ω_11 = (m² + n²)/2 is an odd integer, so at
//!   t = π/ω_11 every mode of an undamped classical plate is at its own peak and the first peak
//!   is exactly twice the static stress at every point; the factor 2 is that of one degree of
//!   freedom.

mod aerospatiale;
mod presentation;
mod runs;

use presentation::{
    REPRODUCES, air_figure, air_reading, convergence_table, late_reading, numbers_table,
    setting_text, untestable,
};
use runs::{air_checks, air_run, damped_run, static_check, symmetry_check, water_run};

use crate::harness::HarnessError;
use crate::harness::claims::Untestable;
use crate::harness::compare::{Check, CheckList, Kind, Tolerance};
use crate::harness::figure::{Figure, Panel, Series};
use crate::harness::{Block, CaseOutput, Section, Table};
use crate::model::daa1::ModalSystem;
use crate::model::fluid::Fluid;
use crate::model::fluid::added_mass::AddedMassModel;
use crate::model::load::incident::IncidentWave;
use crate::model::plate::laminate::Laminate;
use crate::model::plate::{Plate, odd_modes};
use crate::model::stress::field::{StressField, StressPeaks, Verdict};
use crate::model::stress::static_uniform_pressure_amplitudes_m;
use crate::numfmt::{percent, sig};
use crate::paper::Paper;
use crate::reference::{PrintedValue, ReferenceStore};
use crate::schemes::Scheme;
use crate::simulate::{RunControl, solver};

pub const NAME: &str = "stresses";
pub const TITLE: &str = "Stresses (beyond the paper): a thin steel plate under a step load, from the static solution to the dynamic peak";

/// Odd modes per direction: the static centre stress is within 0.1 % of M = 60 from M = 6
/// (the convergence table of this case), the corner's twisting stress within 0.4 %.
const MODES: u32 = 6;
/// The reference of the convergence table.
const CONVERGED_MODES: u32 = 60;
const SIDE_M: f64 = 1.0;
/// a/h = 100, the thin plate of the check.
const THICKNESS_M: f64 = 0.01;
/// The step's incident pressure \[Pa\]: small, so the plate stays linear (w/h ≈ 0.09).
const P0_PA: f64 = 1.0e3;
/// Air at about 20 °C, an assumed light medium (not from the paper): its radiation damping of
/// the plate is light.
const AIR: Fluid = Fluid {
    density_kg_per_m3: 1.21,
    sound_speed_m_per_s: 343.0,
};
const TIME_STEP_S: f64 = 2e-5;
/// The air run: two and a half fundamental periods (about 20 ms each).
const AIR_DURATION_S: f64 = 0.05;
/// The water run: the water's impedance ρc is about 30 times the plate's critical damping
/// 2·ms·ω11, so the centre deflection settles over seconds (measured: 1.44 times the static
/// deflection at 0.5 s, within 1e-4 of it from 6.5 s), stepped exactly from output to output
/// over [`WATER_OUTPUTS`] outputs.
const WATER_DURATION_S: f64 = 20.0;
/// Outputs of the water run: the exact scheme steps from one to the next in one exponential,
/// and re-steps at Δt only an interval where the deflection may turn above its largest value
/// so far (the fine-grid peak search of `simulate`), the first ones; with a single output it
/// re-stepped the whole 20 s (10⁶ steps, half of the case's time).
const WATER_OUTPUTS: u64 = 200;
const SHEAR_CORRECTION: f64 = 5.0 / 6.0;
/// The structurally damped air run's modal damping ratio: 2 %, a welded steel panel's order
/// (an assumed value, not from the paper or Timoshenko; any ζ gives the same late-time limit).
const DAMPING_RATIO: f64 = 0.02;
/// The damped run: the fundamental's envelope e^{−ζ·ω11·t} is 1.3e-8 at 3 s (ω11 = 303 rad/s
/// in air), the faster modes' lower still (ζ·ω_mn grows with the frequency).
const DAMPED_DURATION_S: f64 = 3.0;
/// Outputs of the damped run (stepped exactly from one to the next).
const DAMPED_OUTPUTS: u64 = 300;

/// One output of the air run: t \[s\], the centre deflection \[m\], the centre stresses
/// (σx, σy, τxy) \[Pa\].
type Row = (f64, f64, [f64; 3]);

fn plate(paper: &Paper) -> Plate {
    let s = &paper.steel;
    Plate::new(
        SIDE_M,
        SIDE_M,
        s.density_kg_per_m3,
        Laminate::isotropic(s.youngs_modulus_pa, s.poisson_ratio, THICKNESS_M),
        SHEAR_CORRECTION,
    )
}

/// The centre deflection and the centre stresses (σx, σy) on the air-backed face of the
/// modal deflections `w_m`.
fn centre(field: &StressField, plate: &Plate, w_m: &[f64]) -> (f64, [f64; 3]) {
    let basis = plate.basis();
    let (a, b) = (plate.length_x_m / 2.0, plate.length_y_m / 2.0);
    let deflection = odd_modes(MODES)
        .into_iter()
        .zip(w_m)
        .map(|(mode, w)| basis.shape(mode, a, b) * w)
        .sum();
    let faces = field.faces().len();
    let stresses = field.stresses(w_m);
    (
        deflection,
        stresses.in_plane_pa[field.centre_point() * faces + faces - 1],
    )
}

/// The step-load system of the baffled plate in `fluid`.
fn step_system(fluid: Fluid, plate: &Plate) -> ModalSystem {
    ModalSystem::plate(
        fluid,
        IncidentWave::Step {
            peak_pressure_pa: P0_PA,
        },
        plate,
        MODES,
        AddedMassModel::Greenspon,
    )
    .baffled()
}

/// What every part of the case shares: the plate, its stress field, the static Navier solution
/// under the blocked pressure of the baffled plate, and Timoshenko's coefficient via Roark.
struct Setup {
    plate: Plate,
    field: StressField,
    /// The step-load system of the baffled plate in air.
    air: ModalSystem,
    /// The blocked pressure 2·P0 \[Pa\].
    q: f64,
    /// q a²/h² \[Pa\]: the stress scale of Timoshenko's coefficients.
    scale: f64,
    w_static: Vec<f64>,
    static_deflection: f64,
    static_stress: [f64; 3],
    /// Roark's β = 6·β_T of the square plate: its file, row (0-based) and printed value.
    roark_file: &'static str,
    roark_row: usize,
    beta: PrintedValue,
}

impl Setup {
    fn new(store: &ReferenceStore) -> Result<Setup, HarnessError> {
        let paper = Paper::load(store)?;
        let plate = plate(&paper);
        let h = plate.thickness_m();
        let verdict = Verdict::VonMises {
            yield_stress_pa: Some(paper.steel.yield_strength_pa),
        };
        let field = StressField::new(&plate, MODES, verdict, None)
            .expect("an isotropic plate without rotary inertia");
        // The static Navier solution under the blocked pressure of the baffled plate.
        let air = step_system(AIR, &plate);
        let q = air.blocked_pressure_factor() * P0_PA;
        let scale = q * SIDE_M * SIDE_M / (h * h);
        let w_static = static_uniform_pressure_amplitudes_m(&plate, MODES, q);
        let (static_deflection, static_stress) = centre(&field, &plate, &w_static);
        let roark_file = "literature/roark_uniform_load_ss.csv";
        let roark = store.table(roark_file)?;
        let roark_row = roark.find("a_over_b", "1.0")?;
        let beta = roark.printed(roark_row, "beta")?;
        Ok(Setup {
            plate,
            field,
            air,
            q,
            scale,
            w_static,
            static_deflection,
            static_stress,
            roark_file,
            roark_row,
            beta,
        })
    }
}

/// The late time of the water-damped run: how far its centre stress and mode (5, 5) still are
/// from their static values.
struct WaterLate {
    stress_off: f64,
    mode_55_off: f64,
}

/// The lightly damped run in air.
struct AirRun {
    history: Vec<Row>,
    peaks: StressPeaks,
    /// The sample of the deflection's first peak, and its time \[s\].
    first_peak: usize,
    t_first: f64,
    /// The largest centre σx over the first cycle and over the run \[Pa\].
    first_stress: f64,
    overall_stress: f64,
    /// The largest |σx − σy| at the centre over the run, relative to the peak σx.
    asymmetry: f64,
}

/// The output control of the runs that keep only their states.
const STATES: RunControl<'static> = RunControl {
    progress: None,
    threads: 0,
    cancel: None,
    states: true,
};

pub fn run(store: &ReferenceStore) -> Result<CaseOutput, HarnessError> {
    let s = Setup::new(store)?;
    let mut checks = CheckList::new(NAME);
    let failure_example = aerospatiale::aerospatiale_c6(store, &mut checks)?;
    static_check(&s, &mut checks);
    let water = water_run(&s, &mut checks)?;
    let damped_stress = damped_run(&s, &mut checks)?;
    let air = air_run(&s)?;
    air_checks(&s, &air, damped_stress, &mut checks);
    symmetry_check(&air, &mut checks);
    let sections = vec![
        Section::new(
            "Static, damped and lightly damped",
            vec![
                Block::Text(setting_text(&s)),
                Block::Table(numbers_table(&s, &air)),
                Block::Text(format!(
                    "\n{}\n\n{}\n",
                    late_reading(&s, &water, damped_stress),
                    air_reading(&s, &air)
                )),
            ],
        ),
        Section::new(
            "Convergence in the number of modes",
            vec![
                Block::Text(format!(
                    "The static solution at M × M odd modes against M = {CONVERGED_MODES}: the stresses converge more slowly than the deflection, the corner's twisting stress slowest.\n\n"
                )),
                Block::Table(convergence_table(&s)),
            ],
        ),
        failure_example,
    ];
    Ok(CaseOutput {
        name: NAME.into(),
        title: TITLE.into(),
        reproduces: REPRODUCES.into(),
        checks: checks.records,
        sections,
        figures: vec![air_figure(&s, &air)],
        untestable: untestable(),
        ..CaseOutput::default()
    })
}
