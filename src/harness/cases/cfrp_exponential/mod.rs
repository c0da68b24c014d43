//! Sec. 3.3, Fig. 5; Sec. 4.1, Fig. 6; Sec. 6, Fig. 11: the thick CFRP plate (a = b = 100 mm,
//! 20 plies, Table 2) under an exponential wave P0 = 1.5 MPa, τ = 1.3 ms; 144 modes, Δt = 0.1 µs,
//! no cavitation; Greenspon (Fig. 5) and improved (Fig. 6) added mass; Taylor 1D and 2D;
//! in-plane ply stresses at the centre (Fig. 11).

use crate::harness::HarnessError;
use crate::harness::added_mass_study::{TABLE_NOTE, added_mass_study};
use crate::harness::claims::{Claim, Untestable};
use crate::harness::compare::{Check, CheckList, Expected, Kind, Relation, Tolerance};
use crate::harness::curves::{Curve, CurveMetrics, high_frequency_rms, history_curve, metrics};
use crate::harness::figure::{Figure, Panel, Series, history_series};
use crate::harness::parting::{parting_check, parting_times};
use crate::harness::prose::Prose;
use crate::harness::slots::{FigureSlot, figure_slot_checks, paired, read_digitized_first};
use crate::harness::{Block, CaseOutput, Section};
use crate::model::daa1::ModalSystem;
use crate::model::fluid::Fluid;
use crate::model::fluid::added_mass::AddedMassModel;
use crate::model::plate::Mode;
use crate::model::readings::CfrpStacking;
use crate::model::stress::ply_stress_weights;
use crate::numfmt::{percent, sig};
use crate::paper::{self, Paper};
use crate::reference::ReferenceStore;
use crate::schemes::Scheme;
use crate::simulate::{History, simulate, solver};

mod figures;
mod presentation;

use figures::figures;
use presentation::output;

pub const NAME: &str = "cfrp_exponential";
pub const TITLE: &str =
    "Secs. 3.3, 4.1 and 6, Figs. 5, 6 and 11: CFRP plate under an exponential wave";

/// Sec. 3.3: "a time step of 0.1 μs".
const TIME_STEP_S: f64 = paper::TIME_STEP_S;
const DURATION_S: f64 = 2e-3;
/// Window of the moving average that separates the small pressure oscillations from the trend:
/// 30 µs, a tenth of the rise time to the first peak (≈ 0.3 ms) and longer than the periods of
/// the higher modes that carry the oscillations of Fig. 5(b).
const SMOOTHING_WINDOW_S: f64 = 30e-6;
/// The oscillations are measured after the arrival transient (the drop from 2P0 within the first
/// tens of µs, common to both added-mass models).
const OSCILLATION_START_S: f64 = 0.1e-3;
/// Sec. 3.3: "The results are more or less the same as those that use (M, N) = (6, 6)".
const COARSE_MODES: u32 = 6;

/// The digitized LS-DYNA/USA curves this case compares with, in the order of its curves.
const SLOTS: [FigureSlot; 7] = [
    FigureSlot::new(
        "Fig. 5(a)",
        "LS-DYNA/USA (DAA1) without cavitation",
        "fig5a_lsdyna_no_cavitation",
    ),
    FigureSlot::new(
        "Fig. 5(a)",
        "LS-DYNA/USA (DAA1) with cavitation",
        "fig5a_lsdyna_cavitation",
    ),
    FigureSlot::new(
        "Fig. 5(b)",
        "LS-DYNA/USA (DAA1) without cavitation",
        "fig5b_lsdyna_no_cavitation",
    ),
    FigureSlot::new("Fig. 6(a)", "LS-DYNA/USA (DAA1)", "fig6a_lsdyna"),
    FigureSlot::new("Fig. 6(b)", "LS-DYNA/USA (DAA1)", "fig6b_lsdyna"),
    FigureSlot::new("Fig. 11(b)", "LS-DYNA/USA (DAA1) σ11", "fig11b_lsdyna"),
    FigureSlot::new("Fig. 11(c)", "LS-DYNA/USA (DAA1) σ22", "fig11c_lsdyna"),
];

fn run_nsfd(system: &ModalSystem, probes: &[Vec<f64>]) -> Result<History, HarnessError> {
    Ok(simulate(
        system,
        &solver(Scheme::Nsfd, TIME_STEP_S, DURATION_S),
        probes,
    )?)
}

/// The runs of the case: DAA1 with the original (and the ply-stress probes) and improved added
/// mass, with fewer modes, and Taylor 1D and 2D.
struct Runs {
    original_sys: ModalSystem,
    original: History,
    improved: History,
    coarse: History,
    taylor1d: History,
    taylor2d: History,
}

fn runs(paper: &Paper) -> Result<Runs, HarnessError> {
    let plate = paper.cfrp_plate(paper::THICK_SIDE_M, CfrpStacking::default());
    let (water, wave) = (Fluid::SEA_WATER, paper::cfrp_exponential_wave());
    let modes = paper::CFRP_MODES_PER_DIRECTION;
    let h = plate.thickness_m();
    let (s11, s22) = ply_stress_weights(&plate, modes, 0.05, 0.05, -h / 2.0).ok_or_else(|| {
        HarnessError::Input(crate::error::InputError::Malformed {
            file: "paper/table2_cfrp_lamina.csv".into(),
            message: "the wet-face ply is outside the plate".into(),
        })
    })?;
    let plate_sys = |per_direction, added_mass| {
        ModalSystem::plate(water, wave, &plate, per_direction, added_mass)
    };
    let original_sys = plate_sys(modes, AddedMassModel::Greenspon);
    let k11 = plate.modal_stiffness_n_per_m3(Mode { m: 1, n: 1 });
    Ok(Runs {
        original: run_nsfd(&original_sys, &[s11, s22])?,
        improved: run_nsfd(&plate_sys(modes, AddedMassModel::PAPER_IMPROVED), &[])?,
        coarse: run_nsfd(&plate_sys(COARSE_MODES, AddedMassModel::Greenspon), &[])?,
        taylor1d: run_nsfd(
            &ModalSystem::taylor_rigid(water, wave, plate.areal_mass_kg_per_m2(), k11),
            &[],
        )?,
        taylor2d: run_nsfd(&ModalSystem::taylor_plate(water, wave, &plate, modes), &[])?,
        original_sys,
    })
}

/// The digitized curves (see [`crate::harness::Case::inputs`]).
pub fn read_inputs(store: &ReferenceStore) -> Result<(), HarnessError> {
    read_digitized_first(store, &SLOTS)
}

/// The numbers the case's checks, summary and notes share.
struct Measures {
    p0: f64,
    tau: f64,
    f0: f64,
    t0: f64,
    /// Peak central deflection \[m\] and its time \[s\]: Greenspon, improved; (6, 6) modes.
    w_orig: f64,
    t_orig: f64,
    w_impr: f64,
    t_impr: f64,
    w_coarse: f64,
    /// The minimum total pressure at the centre \[Pa\].
    min_p: f64,
    /// The high-frequency RMS of P_tot/P0, Greenspon and improved.
    hf_orig: f64,
    hf_impr: f64,
    /// When the centre pressure parts from Taylor 2D, at each threshold of
    /// [`crate::harness::parting::PARTING_FRACTIONS`] of 2P0.
    pressure_parting: Vec<Option<f64>>,
    /// `simulate`'s warning of the negative total pressure.
    suction: Option<String>,
    /// Sprague–Geers metrics of the improved against the original deflection history.
    improved_against_original: CurveMetrics,
    /// The fundamental's areal added mass \[kg/m²\]: Greenspon's Eq. (26) and the exact one.
    greenspon_11_kg_per_m2: f64,
    exact_11_kg_per_m2: f64,
}

pub fn run(store: &ReferenceStore) -> Result<CaseOutput, HarnessError> {
    read_digitized_first(store, &SLOTS)?;
    let prose = Prose::load(store)?;
    let paper = Paper::load(store)?;
    let plate = paper.cfrp_plate(paper::THICK_SIDE_M, CfrpStacking::default());
    let wave = paper::cfrp_exponential_wave();
    let mut checks = CheckList::new(NAME);
    let r = runs(&paper)?;
    let (w_orig, t_orig) = r.original.peak_deflection();
    let (w_impr, t_impr) = r.improved.peak_deflection();
    let mut m = Measures {
        p0: wave.peak_pressure_pa(),
        tau: wave.decay_time_s(),
        f0: plate.frequency_in_air_hz(Mode { m: 1, n: 1 }),
        t0: plate.reference_period_t0_s(),
        w_orig,
        t_orig,
        w_impr,
        t_impr,
        w_coarse: r.coarse.peak_deflection().0,
        min_p: 0.0,
        hf_orig: 0.0,
        hf_impr: 0.0,
        pressure_parting: Vec::new(),
        suction: None,
        improved_against_original: metrics(
            &history_curve(&r.original, |s| s.w_m),
            &history_curve(&r.improved, |s| s.w_m),
        ),
        greenspon_11_kg_per_m2: fundamental_added_mass(&plate, AddedMassModel::Greenspon),
        exact_11_kg_per_m2: fundamental_added_mass(&plate, AddedMassModel::Rayleigh),
    };
    prose_checks(&prose, &m, &mut checks)?;
    m.pressure_parting = taylor_parting(&prose, &r, m.p0, &mut checks)?;
    claim_checks(&r, &mut m, &mut checks);
    // Beyond the paper: the four added-mass models in the time domain.
    let added_mass = added_mass_study(
        Fluid::SEA_WATER,
        wave,
        &plate,
        paper::CFRP_MODES_PER_DIRECTION,
        DURATION_S,
    )?;
    added_mass.checks(&mut checks, NAME);
    let (mut figures, slots) = figures(&r, m.p0);
    figures.push(Figure::new(
        "exact_added_mass_cfrp.svg",
        "CFRP plate, exponential wave, 144 modes: the four added-mass models (exact integrator, Δt = 1 µs)",
        added_mass.panels("CFRP", m.p0),
        2,
    ));
    let slot_table = figure_slot_checks(store, &slots, &mut checks)?;
    Ok(output(&r, &m, &added_mass, checks, figures, slot_table))
}

/// The areal added mass of mode (1, 1) in sea water \[kg/m²\] by `model`.
fn fundamental_added_mass(plate: &crate::model::plate::Plate, model: AddedMassModel) -> f64 {
    plate.added_mass_kg_per_m2(&Fluid::SEA_WATER, Mode { m: 1, n: 1 }, model)
}

/// The stated T0, τ/T0 and the time of the peak deflection.
fn prose_checks(prose: &Prose, m: &Measures, checks: &mut CheckList) -> Result<(), HarnessError> {
    let peak_time = prose.get("cfrp_peak_deflection_time")?;
    let t0_stated = prose.get("cfrp_t0")?;
    let ratio_stated = prose.get("cfrp_tau_over_t0")?;
    let (t0, tau, t_orig) = (m.t0, m.tau, m.t_orig);
    checks.add(
        Kind::Reproduction,
        "prose/cfrp_t0",
        t0_stated.check("T0 = 1/(4 f0)", t0, "s", 1e-6),
    );
    checks.add(
        Kind::Reproduction,
        "prose/cfrp_tau_over_t0",
        ratio_stated.check("tau/T0", tau / t0, "1", 1.0),
    );
    checks.add(Kind::Reproduction, "prose/cfrp_peak_deflection_time", Check {
        expected: Expected::KnownDiscrepancy {
            cause: format!(
                "our peak is at {} ms, {:.0} % later than \"about 0.32 ms\": every evaluated reading of the plate (stacking, K23, f(a/b)) leaves the fundamental within 0.1 % of Table 3, so the stated time is most likely read coarsely off Fig. 5(a); it rounds to {} ms",
                sig(t_orig * 1e3, 3),
                100.0 * (t_orig - peak_time.si(1e-3)) / peak_time.si(1e-3),
                sig(t_orig * 1e3, 2)
            ),
            band: crate::harness::compare::Band::absolute(
                -5e-5,
                5e-5,
                "a peak time read by eye off Fig. 5(a) is good to about a twentieth of a millisecond: ±0.05 ms",
            ),
        },
        claim: Some(Claim::new(
            "Sec. 3.3",
            "the peak deflection of the proposed analytical DAA-based approach is found to be about 0.32 ms",
        )),
        ..peak_time.check("time of peak central deflection (Greenspon)", t_orig, "s", 1e-3)
    });
    Ok(())
}

/// When Taylor 2D parts from DAA1 (the deflection, gated; the pressure's parting times are
/// returned for the notes).
fn taylor_parting(
    prose: &Prose,
    r: &Runs,
    p0: f64,
    checks: &mut CheckList,
) -> Result<Vec<Option<f64>>, HarnessError> {
    let taylor_time = prose.get("cfrp_taylor_agreement_time")?;
    let p_orig = history_curve(&r.original, |s| s.p_total_pa / p0);
    // The total pressure at the centre parts from Taylor 2D at once: the high modes' scattered
    // pressure decays at Df ~ 1e10 1/s in DAA1 but not in Taylor, so the pressure's parting time
    // is set by the threshold alone. The deflection, which Fig. 5(a) shows, is gated instead.
    let pressure_parting = parting_times(
        &p_orig,
        &history_curve(&r.taylor2d, |s| s.p_total_pa / p0),
        2.0,
    );
    let show = |t: &Option<f64>| t.map_or("never".into(), |t| format!("{} µs", sig(t * 1e6, 3)));
    parting_check(
        checks,
        "prose/taylor2d_parting",
        "Taylor 2D deflection parts from DAA1",
        &history_curve(&r.original, |s| s.w_m),
        &history_curve(&r.taylor2d, |s| s.w_m),
        &taylor_time,
        1e-6,
        |t| Expected::KnownDiscrepancy {
            cause: format!(
                "our Taylor 2D deflection stays within 5 % of DAA1's peak until about {} µs, while its centre pressure departs within {} (5 % of 2P0): the stated 15 µs matches neither measure; the paper's criterion is not stated",
                sig(t * 1e6, 2),
                show(&pressure_parting[1])
            ),
            // The stated time is explained when it lies between the two measures' parting
            // times: our deflection's t and the pressure's (5 % of 2P0).
            band: crate::harness::compare::Band::absolute(
                0.0,
                t - pressure_parting[1].unwrap_or(0.0),
                "an unstated criterion of agreement puts the paper's time between the pressure's parting and the deflection's (ours): the difference computed − stated lies between 0 and their gap",
            ),
        },
        Some(Claim::new(
            "Sec. 3.3",
            "Taylor's solution is only accurate up to 15 μs as can be seen in Fig. 5(b)",
        )),
    );
    Ok(pressure_parting)
}

/// The paper's claims on the same runs: negative pressure, the improved added mass's
/// oscillations and peak, 12 against 6 modes, Taylor below DAA1.
fn claim_checks(r: &Runs, m: &mut Measures, checks: &mut CheckList) {
    let p0 = m.p0;
    let (original, improved) = (&r.original, &r.improved);
    let (w_orig, w_impr) = (m.w_orig, m.w_impr);
    let min_p = original
        .samples
        .iter()
        .map(|s| s.p_total_pa)
        .fold(f64::INFINITY, f64::min);
    // The warning `simulate` gives this scenario (issue 41), from the same record of the run.
    let mut pressure = crate::simulate::PressureRecord::default();
    for s in &original.samples {
        pressure.observe(s.t_s, s.p_total_pa);
    }
    m.suction = pressure.negative_warning(
        p0,
        "at the plate centre",
        &format!("the {} output samples", pressure.samples),
    );
    let negative = Claim::new(
        "Sec. 5.2.2",
        "this model allows negative pressures, recall Fig. 5(b)",
    );
    checks.add(
        Kind::Reproduction,
        "claim/negative_pressure",
        Check {
            name: "negative total pressure without cavitation".into(),
            source: negative.cited(),
            computed: min_p / p0,
            reference: 0.0,
            unit: "1".into(),
            relation: Relation::AtMost,
            tolerance: Tolerance::absolute(
                0.0,
                "one-sided: the minimum of P_tot/P0 must be below 0",
            ),
            claim: Some(negative),
            ..Check::default()
        },
    );
    let hf_orig = high_frequency_rms(
        &history_curve(original, |s| s.p_total_pa / p0).window(OSCILLATION_START_S, DURATION_S),
        SMOOTHING_WINDOW_S,
    );
    let hf_impr = high_frequency_rms(
        &history_curve(improved, |s| s.p_total_pa / p0).window(OSCILLATION_START_S, DURATION_S),
        SMOOTHING_WINDOW_S,
    );
    let oscillations = Claim::new(
        "Sec. 4.1",
        "the small oscillations in the normalized total pressure-time plot disappear",
    );
    checks.add(Kind::Reproduction, "claim/improved_removes_oscillations", Check {
        name: "improved added mass removes the pressure oscillations (high-frequency RMS ratio)"
            .into(),
        source: oscillations.cited_with(
            "RMS of P_tot/P0 about its 30 µs moving average for t ≥ 0.1 ms, improved / original",
        ),
        computed: hf_impr / hf_orig,
        reference: 0.5,
        unit: "1".into(),
        relation: Relation::AtMost,
        tolerance: Tolerance::absolute(
            0.0,
            "\"disappear\" read as at least halving the high-frequency RMS",
        ),
        claim: Some(oscillations),
        ..Check::default()
    });
    let slight = Claim::new(
        "Sec. 4.1",
        "the improvement causes only slight changes to the central deflection results",
    );
    checks.add(
        Kind::Reproduction,
        "claim/improved_peak_change",
        Check {
            name: "improved added mass changes the peak deflection only slightly".into(),
            source: slight.cited_with("|w_max,improved − w_max,original|/w_max,original"),
            computed: ((w_impr - w_orig) / w_orig).abs(),
            reference: 0.05,
            unit: "1".into(),
            relation: Relation::AtMost,
            tolerance: Tolerance::absolute(0.0, "\"slight\" read as under 5 %"),
            claim: Some(slight),
            ..Check::default()
        },
    );
    let w_coarse = m.w_coarse;
    let same = Claim::new(
        "Sec. 3.3",
        "The results are more or less the same as those that use (M, N) = (6, 6)",
    );
    checks.add(
        Kind::Reproduction,
        "claim/modes_12_vs_6",
        Check {
            name: "(M, N) = (12, 12) more or less the same as (6, 6)".into(),
            source: same.cited_with("relative difference of the peak central deflection"),
            computed: ((w_coarse - w_orig) / w_orig).abs(),
            reference: 0.05,
            unit: "1".into(),
            relation: Relation::AtMost,
            tolerance: Tolerance::absolute(0.0, "\"more or less the same\" read as under 5 %"),
            claim: Some(same),
            ..Check::default()
        },
    );
    let below = Claim::new(
        "Sec. 3.3",
        "All of the solutions given by Taylor's theory in Fig. 5 are underestimated compared to DAA-based solutions",
    );
    checks.add(
        Kind::Reproduction,
        "claim/taylor_below_daa1",
        Check {
            name: "Taylor solutions lie below DAA1 (peak deflection)".into(),
            source: below.cited_with("larger of the Taylor 1D / 2D peaks"),
            computed: r
                .taylor1d
                .peak_deflection()
                .0
                .max(r.taylor2d.peak_deflection().0),
            reference: w_orig,
            unit: "m".into(),
            relation: Relation::AtMost,
            tolerance: Tolerance::absolute(0.0, "one-sided"),
            claim: Some(below),
            ..Check::default()
        },
    );
    m.min_p = min_p;
    m.hf_orig = hf_orig;
    m.hf_impr = hf_impr;
}
