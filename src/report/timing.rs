//! `TIMING.md` and its work-precision figure from the measurements of [`crate::bench`], and the
//! CSV of `bench --csv`. Machine-dependent: never part of the validation report.

use crate::bench::{BenchResults, RK4_UNSTABLE_STEPS, TimingRow};
use crate::numfmt::sig;
use crate::report::svg::{Panel, Series};
use crate::schemes::{Scheme, Stepper};

pub const CSV_HEADER: &str = "workload,scheme,stepping,threads,time_step_s,steps,modes,wall_s,ns_per_mode_step,max_rel_err,wall_fastest_s,ns_per_mode_step_fastest";

pub fn to_csv(rows: &[TimingRow]) -> String {
    crate::export::to_string(
        CSV_HEADER,
        rows.iter().map(|r| {
            vec![
                r.workload.to_string(),
                r.scheme.name().to_string(),
                r.stepping.to_string(),
                r.threads.to_string(),
                sig(r.time_step_s, 4),
                r.steps.to_string(),
                r.modes.to_string(),
                sig(r.wall_s, 4),
                sig(r.ns_per_mode_step, 4),
                sig(r.max_rel_err, 3),
                sig(r.wall_fastest_s, 4),
                sig(r.ns_per_mode_step_fastest(), 4),
            ]
        }),
    )
}

/// An error column: the value, or "unstable (ρ = …)" where the scheme is unstable at this step.
fn error_cell(r: &TimingRow, err: f64) -> String {
    match r.unstable_spectral_radius {
        Some(rho) => format!("unstable (ρ = {} per step)", sig(rho, 3)),
        None => sig(err, 3),
    }
}

fn rows_md(rows: &[TimingRow]) -> String {
    let mut md = String::from(
        "| workload | scheme | stepping | threads | Δt [s] | duration [ms] | steps | modes | wall median [ms] | IQR [ms] | repeats | ns per mode-step | fastest [ms] | ns per mode-step, fastest | max rel. error (history) | peak rel. error |\n|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n",
    );
    for r in rows {
        md.push_str(&format!(
            "| {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} |\n",
            r.workload,
            r.scheme.name(),
            r.stepping,
            r.threads,
            sig(r.time_step_s, 3),
            sig(r.duration_s * 1e3, 3),
            r.steps,
            r.modes,
            sig(r.wall_s * 1e3, 4),
            sig(r.wall_iqr_s * 1e3, 2),
            r.repeats,
            sig(r.ns_per_mode_step, 3),
            sig(r.wall_fastest_s * 1e3, 4),
            sig(r.ns_per_mode_step_fastest(), 3),
            error_cell(r, r.max_rel_err),
            error_cell(r, r.peak_rel_err)
        ));
    }
    md
}

/// Cheapest run (wall time) of a scheme reaching `target` peak error, if any.
pub fn cheapest_reaching(rows: &[TimingRow], scheme: Scheme, target: f64) -> Option<&TimingRow> {
    rows.iter()
        .filter(|r| r.scheme == scheme && r.peak_rel_err <= target)
        .min_by(|a, b| a.wall_s.total_cmp(&b.wall_s))
}

/// The thread counts of the rows, e.g. "1" or "1 and 2".
fn thread_counts(b: &BenchResults) -> String {
    let mut counts: Vec<usize> = b
        .table5
        .iter()
        .chain(&b.work_precision)
        .map(|r| r.threads)
        .collect();
    counts.sort_unstable();
    counts.dedup();
    let text: Vec<String> = counts.iter().map(|c| c.to_string()).collect();
    match text.split_last() {
        Some((last, rest)) if !rest.is_empty() => format!("{} and {last}", rest.join(", ")),
        Some((last, _)) => last.clone(),
        None => "1".into(),
    }
}

/// The one-thread kernels on the thin-CFRP workload (issue 12's target: ≤ 0.6 ns per mode-step),
/// median and fastest repeat, and in cycles at the measured clock.
fn kernel_summary(b: &BenchResults) -> String {
    let lines: Vec<String> = b
        .table5
        .iter()
        .filter(|r| {
            r.workload == "thin_cfrp"
                && r.threads == 1
                && r.stepping == "every step"
                // The closed-form kernels (NSFD, exact): no right-hand side to evaluate.
                && Stepper::rhs_evaluations_per_mode_step(r.scheme) == 0
        })
        .map(|r| {
            let cycles = b.clock_hz.map_or(String::new(), |hz| {
                format!(
                    " ({} cycles at the measured clock)",
                    sig(r.ns_per_mode_step_fastest() * hz / 1e9, 3)
                )
            });
            format!(
                "{} {} ns per mode-step (median), {} fastest{cycles}",
                r.scheme.name(),
                sig(r.ns_per_mode_step, 3),
                sig(r.ns_per_mode_step_fastest(), 3)
            )
        })
        .collect();
    if lines.is_empty() {
        return String::new();
    }
    format!(
        "\n**Kernels, one thread, thin CFRP, every step:** {}. The median includes the time other work on a shared machine takes from the run; the fastest repeat is the least disturbed.\n",
        lines.join("; ")
    )
}

/// `report/TIMING.md`.
pub fn timing_markdown(b: &BenchResults) -> String {
    let mut md = String::from(
        "# undex-daa timing report\n\nMachine-dependent: regenerated by `undex-daa bench --out report` (release build; one thread unless the threads column says more; output sampled every 1 µs, or every step when Δt is longer). \
        Errors are against the independent eigen-decomposition solution (`src/schemes/eigen.rs`).\n\n## Table 5 workloads (144 modes, Δt = 0.1 µs)\n\n",
    );
    md.insert_str(
        md.find("## Table 5").unwrap_or(0),
        &format!(
            "CPU: {}; threads used: {}{}.\n\n",
            b.cpu,
            thread_counts(b),
            b.clock_hz.map_or(String::new(), |hz| format!(
                "; clock measured after the timings: {} GHz (a chain of dependent register adds, one per cycle)",
                sig(hz / 1e9, 3)
            ))
        ),
    );
    md.push_str(&rows_md(&b.table5));
    md.push_str(&kernel_summary(b));
    md.push_str(&format!(
        "\nRK4 is explicit and the stiffest modes (Greenspon added mass of mode (23,23): Df ≈ 1e10 1/s) make it unstable at 0.1 µs: \
         it is timed over its first {RK4_UNSTABLE_STEPS} steps only, and its error is infinite. NSFD and exact use precomputed \
         closed-form coefficients: no right-hand-side evaluation per step (RK4: 4).\n\n| workload | paper MATLAB [s] | paper LS-DYNA/USA [s] | ours, nsfd [s] | ratio paper MATLAB / ours |\n|---|---|---|---|---|\n"
    ));
    for w in &b.workloads {
        if let Some(r) = b
            .table5
            .iter()
            .find(|r| r.workload == w.name && r.scheme == Scheme::PAPERS)
        {
            md.push_str(&format!(
                "| {} | {} | {} | {} | {} |\n",
                w.name,
                w.paper_analytical_s,
                w.paper_lsdyna_s,
                sig(r.wall_s, 3),
                sig(w.paper_analytical_s / r.wall_s, 3)
            ));
        }
    }
    md.push_str("\n(The paper's times are for MATLAB on a Core i7-8550U; ours on this machine: context, not a like-for-like comparison.)\n\n## Work-precision (thick CFRP, 0.5 ms; output at every step, peaks refined by a parabola)\n\n");
    md.push_str(&rows_md(&b.work_precision));
    let target = 1e-9;
    let ex = cheapest_reaching(&b.work_precision, Scheme::Exact, target);
    let rk = cheapest_reaching(&b.work_precision, Scheme::Rk4, target);
    let ns = cheapest_reaching(&b.work_precision, Scheme::Nsfd, target);
    md.push_str(&format!(
        "\n**Which scheme is fastest for a given accuracy.** NSFD is first order: halving Δt halves its error, and it reaches 1e-9 \
         only at steps far below those measured ({}). The exact integrator is exact at any step, so its error is rounding and its \
         cost is set by the output resolution alone. RK4 is fourth order but must take Δt ≲ 0.2 ns to be stable here.\n\n",
        ns.map_or("none of the NSFD runs reaches it".into(), |r| format!("reached at Δt = {} s", sig(r.time_step_s, 2)))
    ));
    match (ex, rk) {
        (Some(e), Some(r)) => md.push_str(&format!(
            "Peak deflection to 1e-9: exact in {} ms (Δt = {} s), RK4 in {} ms (Δt = {} s): exact is {}× faster.\n",
            sig(e.wall_s * 1e3, 3),
            sig(e.time_step_s, 2),
            sig(r.wall_s * 1e3, 3),
            sig(r.time_step_s, 2),
            sig(r.wall_s / e.wall_s, 3)
        )),
        _ => md.push_str("Peak deflection to 1e-9: not reached by both exact and RK4 in the runs measured.\n"),
    }
    md.push_str("\n![work-precision](timing_work_precision.svg)\n");
    md.push_str(
        "\n## Exact added mass (thick CFRP, 144 modes)\n\n| step | wall [ms] |\n|---|---|\n",
    );
    for a in &b.added_mass {
        md.push_str(&format!("| {} | {} |\n", a.what, sig(a.wall_s * 1e3, 3)));
    }
    md.push_str(
        "\n## Large deflection (thin CFRP, 144 modes, immovable edges)\n\n| part | wall [ms] |\n|---|---|\n",
    );
    for a in &b.large_deflection {
        md.push_str(&format!("| {} | {} |\n", a.what, sig(a.wall_s * 1e3, 3)));
    }
    md
}

/// The work-precision figure (log10 axes).
pub fn work_precision_svg(b: &BenchResults) -> String {
    let series = |scheme: Scheme, f: fn(&TimingRow) -> f64| {
        let rows: Vec<&TimingRow> = b
            .work_precision
            .iter()
            .filter(|r| r.scheme == scheme && f(r).is_finite() && f(r) > 0.0)
            .collect();
        Series {
            label: scheme.name().into(),
            points: rows
                .iter()
                .map(|r| ((r.wall_s * 1e3).log10(), f(r).log10()))
                .collect(),
            markers: true,
            // Each point is labelled with its time step.
            point_labels: rows
                .iter()
                .map(|r| format!("  Δt = {} s", sig(r.time_step_s, 2)))
                .collect(),
        }
    };
    let panels = [
        Panel {
            title: "Work-precision: whole centre history".into(),
            x_label: "log10 wall time [ms]".into(),
            y_label: "log10 max rel. error [-]".into(),
            series: Scheme::ALL
                .map(|scheme| series(scheme, |r| r.max_rel_err))
                .into(),
        },
        Panel {
            title: "Work-precision: peak deflection".into(),
            x_label: "log10 wall time [ms]".into(),
            y_label: "log10 peak rel. error [-]".into(),
            series: Scheme::ALL
                .map(|scheme| series(scheme, |r| r.peak_rel_err))
                .into(),
        },
    ];
    crate::report::svg::render_svg(&panels, 2)
}
