//! `sweep`: a plate's threat map: every charge–standoff point of the scenario's `[sweep]` (TNT
//! loads, Eq. (2)), written as `sweep.csv` and `sweep.svg` into the output folder.

use super::Console;
use super::InContext;
use crate::files::owned_folder;
use crate::model::plate::{MIN_DECAY_OVER_T0, SMALL_DEFLECTION_LIMIT};
use crate::numfmt::sig;
use crate::scenario::{Scenario, SetupFor};
use crate::sweep::InvalidReason;
use std::path::{Path, PathBuf};

/// Run the map of `scenario` and write it into `dir` (new, empty, or written by `sweep`); say
/// how many points lie outside the model's validity, and why.
pub fn sweep(scenario: &Path, dir: &Path, console: &dyn Console) -> super::CommandResult<()> {
    let s = Scenario::load(scenario)?;
    let (inputs, grid) = s.sweep_inputs()?;
    s.check_setup_work(SetupFor::Run)?;
    super::say_warnings(console, &s.warnings());
    owned_folder::check_folder(dir, owned_folder::SWEEP_MARKER)?;
    let (charges, standoffs) = (grid.charge_mass_kg.values(), grid.standoff_m.values());
    let total = charges.len() * standoffs.len();
    let threads = std::thread::available_parallelism().map_or(1, |n| n.get());
    let started = std::time::Instant::now();
    let bar = console.progress(total as u64, "sweep");
    let points = crate::sweep::run(&inputs, &grid, threads, &|done| bar.set(done as u64))
        .with_context(|| scenario.display().to_string())?;
    bar.finish();
    let title = format!(
        "w_max/h{} of {} over TNT charge and standoff",
        if inputs.stresses.is_some() {
            " and failure"
        } else {
            ""
        },
        scenario
            .file_stem()
            .map_or_else(|| "the plate".into(), |n| n.to_string_lossy().into_owned())
    );
    let files = vec![
        (
            PathBuf::from("sweep.csv"),
            crate::sweep::to_csv(&points, inputs.stresses).into_bytes(),
        ),
        (
            PathBuf::from("sweep.svg"),
            crate::report::sweep_map::sweep_svg(
                &points,
                &charges,
                &standoffs,
                &title,
                inputs.stresses.map(failure_label).as_deref(),
            )
            .into_bytes(),
        ),
    ];
    let w = owned_folder::write_folder(dir, owned_folder::SWEEP_MARKER, "sweep", &files)?;
    let count = |f: &dyn Fn(InvalidReason) -> bool| {
        points
            .iter()
            .filter(|p| p.invalid_reason.is_some_and(f))
            .count()
    };
    let invalid = count(&|_| true);
    let large = count(&|r| r.large_deflection());
    let cavitation = count(&|r| r.outside_region());
    let far_field = count(&|r| r.far_field());
    let negative = points.iter().filter(|p| p.min_p_total_pa < 0.0).count();
    let deflection_bound = match s.large_deflection {
        Some(edges) => format!(
            "|∇w| > {} rad, the moderate-rotation bound of the von Kármán model with {} edges",
            crate::model::membrane::MODERATE_ROTATION_LIMIT_RAD,
            edges.name()
        ),
        None => format!("w_max/h > {SMALL_DEFLECTION_LIMIT}"),
    };
    let tau_bound = match inputs.approach {
        crate::model::two_step::Approach::Daa1 => format!("τ/T0 < {MIN_DECAY_OVER_T0}"),
        _ => format!(
            "τ/T0 outside the answering model's region (DAA1 τ/T0 ≥ {MIN_DECAY_OVER_T0}, the two-step τ/T0 < {}, Sec. 5.2.2)",
            crate::model::two_step::TWO_STEP_MAX_DECAY_OVER_T0
        ),
    };
    console.say(&format!(
        "{}: {total} points ({} charges × {} standoffs) on {threads} threads in {} s; {invalid} outside the model's validity ({large} with {deflection_bound}, {cavitation} with {tau_bound}, T0 = 1/(4 f0), {far_field} outside the far field, src/model/load/far_field.rs); {negative} with a total pressure below zero at the plate centre (min_p_total_pa; Sec. 5.2.2's nonphysical suction); written to {}",
        scenario.display(),
        charges.len(),
        standoffs.len(),
        sig(started.elapsed().as_secs_f64(), 3),
        w.folder.display()
    ));
    if inputs.approach != crate::model::two_step::Approach::Daa1 {
        console.say(&approach_line(&inputs, &points));
    }
    match inputs.stresses {
        Some(verdict) => {
            let fails = points
                .iter()
                .filter(|p| p.stress.is_some_and(|st| st.fails))
                .count();
            // An isotropic plate is one layer: its two faces.
            let faces = match verdict {
                crate::model::stress::field::Verdict::VonMises { .. } => "both faces",
                crate::model::stress::field::Verdict::Lamina { .. } => "every ply face",
            };
            console.say(&format!(
                "{fails} of {total} points fail ({}) somewhere on the plate ({n} × {n} points, {faces}, sampled {} times per in-air fundamental period); the map draws the failure boundary",
                failure_label(verdict),
                crate::sweep::INTERVALS_PER_PERIOD,
                n = crate::model::stress::field::GRID_INTERVALS + 1
            ));
        }
        None => console.say(
            "no strengths in structure.material (yield_stress, or xt, xc, yt, yc, s12): the map has no stress verdict",
        ),
    }
    Ok(())
}

/// How many points each model answered (`solver.approach`), how many of them validly, and the
/// band's largest spread.
fn approach_line(
    inputs: &crate::sweep::SweepInputs,
    points: &[crate::sweep::SweepPoint],
) -> String {
    use crate::model::two_step::Region;
    let of = |region: Region| {
        let answered: Vec<_> = points
            .iter()
            .filter(|p| p.answered_by == Some(region))
            .collect();
        let valid = answered.iter().filter(|p| p.valid()).count();
        (answered.len(), valid)
    };
    let ((d, dv), (t, tv), (b, bv)) = (of(Region::Daa1), of(Region::TwoStep), of(Region::Band));
    let spread = points
        .iter()
        .filter_map(|p| p.model_spread)
        .fold(None, |m: Option<f64>, x| Some(m.map_or(x, |m| m.max(x))));
    format!(
        "approach = \"{}\": {d} points answered by DAA1 ({dv} valid), {t} by the two-step approach ({tv} valid), {b} in the band between the regions ({bv} valid; both models run, the larger peak answers{}); {} of {} answered validly",
        inputs.approach.name(),
        spread.map_or(String::new(), |s| format!(
            ", largest model spread {}",
            crate::numfmt::percent(s)
        )),
        dv + tv + bv,
        points.len()
    )
}

/// What failing means for `verdict`, for the console and the map's legend.
fn failure_label(verdict: crate::model::stress::field::Verdict) -> String {
    use crate::model::stress::field::Verdict;
    match verdict {
        Verdict::VonMises { .. } => "von Mises ≥ yield".into(),
        Verdict::Lamina {
            criterion,
            strengths,
        } => match strengths.and_then(|s| s.interlaminar_shear_pa) {
            Some(_) => format!("{} or delamination index ≥ 1", criterion.name()),
            None => format!("{} index ≥ 1", criterion.name()),
        },
    }
}
