//! Table 5 and the RK4-vs-NSFD claim, reduced to conclusions that do not depend on the machine
//! (timings themselves go to `report/TIMING.md`, written by `undex-daa bench`): right-hand-side
//! evaluations per step, accuracy ordering of the schemes at the paper's step, RK4's stability at
//! that step, and whether an NSFD step costs less than an RK4 step (a 3–6× margin, measured
//! here with repeats so the verdict does not flip with noise).

use super::CaseOutput;
use super::support::Claim;
use crate::bench::{WORKLOADS, system};
use crate::compare::{CheckList, Expected, Relation, Tolerance};
use crate::error::HarnessError;
use crate::reference::ReferenceStore;
use crate::scenario::Scheme;
use crate::schemes::{ModalStates, Stepper};
use crate::simulate::{simulate, solver};
use crate::verification::EigenSolution;
use std::time::Instant;

pub const NAME: &str = "timing";
pub const TITLE: &str = "Table 5 and Sec. 2.1: NSFD against RK4 (machine-independent conclusions)";

/// Wall time of `steps` steps of a scheme from the initial state.
fn step_cost(scheme: Scheme, steps: u32) -> f64 {
    let sys = system(&WORKLOADS[1]);
    let mut stepper = Stepper::new(scheme, &sys, 1e-7);
    let mut st = ModalStates::initial(&sys);
    let t0 = Instant::now();
    for n in 0..steps {
        stepper.step(&sys, &mut st, n as f64 * 1e-7);
    }
    std::hint::black_box(&st);
    t0.elapsed().as_secs_f64()
}

/// Medians of `repeats` interleaved timings of NSFD and RK4 (interleaving cancels drifts in
/// machine load between the two).
fn step_costs(steps: u32, repeats: usize) -> (f64, f64) {
    let (mut a, mut b) = (Vec::new(), Vec::new());
    for _ in 0..repeats {
        a.push(step_cost(Scheme::Nsfd, steps));
        b.push(step_cost(Scheme::Rk4, steps));
    }
    let median = |mut v: Vec<f64>| {
        v.sort_by(f64::total_cmp);
        v[v.len() / 2]
    };
    (median(a), median(b))
}

pub fn run_case(_store: &ReferenceStore) -> Result<CaseOutput, HarnessError> {
    let mut checks = CheckList::new(NAME);
    let sys = system(&WORKLOADS[1]);
    let evaluations = |s: Scheme| Stepper::measured_evaluations_per_mode_step(s, &sys, 1e-7);
    let no_extra = "NSFD needs no right-hand-side evaluation per step; RK4 needs 4";
    checks.push(
        no_extra,
        "Sec. 2.1: \"Unlike the well-known Runge-Kutta scheme, the present scheme does not require additional function evaluations\"; evaluations per mode and step counted over one step, NSFD minus RK4",
        evaluations(Scheme::Nsfd) - evaluations(Scheme::Rk4),
        -4.0,
        "1",
        Relation::Near,
        Tolerance::absolute(0.0, "a count"),
        Expected::Pass,
    );
    let eig = EigenSolution::new(&sys).expect("non-degenerate");
    let err = |scheme: Scheme, duration: f64| {
        let h = simulate(&sys, &solver(scheme, 1e-7, duration), &[]).expect("valid run");
        let scale = h
            .samples
            .iter()
            .map(|s| eig.deflection_m(s.t_s).abs())
            .fold(0.0, f64::max);
        let e = h
            .samples
            .iter()
            .map(|s| (s.w_m - eig.deflection_m(s.t_s)).abs())
            .fold(0.0, f64::max)
            / scale;
        if e.is_finite() { e } else { f64::INFINITY }
    };
    let (e_nsfd, e_exact) = (err(Scheme::Nsfd, 0.5e-3), err(Scheme::Exact, 0.5e-3));
    // The exact integrator's error is rounding (~1e-11); it is recorded as its 1e-9 bound so
    // the golden summary does not track rounding noise.
    let e_exact = e_exact.max(1e-9);
    let ordering = "at the paper's step the exact integrator is more accurate than NSFD";
    checks.push(
        ordering,
        "thick CFRP, 144 modes, Δt = 0.1 µs, 0.5 ms; max relative error of the centre deflection against the eigen-decomposition solution (exact solution): exact (rounding, recorded as its bound 1e-9) against NSFD",
        e_exact,
        e_nsfd,
        "1",
        Relation::AtMost,
        Tolerance::absolute(0.0, "one-sided"),
        Expected::Pass,
    );
    let unstable = "RK4 at the paper's step is stable";
    let e_rk4 = err(Scheme::Rk4, 0.2e-3);
    checks.push(
        unstable,
        "Sec. 3.3 step Δt = 0.1 µs with RK4 (the paper compares RK4 with NSFD, Sec. 2.1); max relative error over 0.2 ms against the eigen-decomposition solution (exact solution)",
        // Capped at 1000 (a blown-up run) so the report does not carry overflow digits.
        e_rk4.min(1e3),
        0.0,
        "1",
        Relation::Near,
        Tolerance::absolute(1.0, "a stable run stays within 100 % of the exact deflection"),
        Expected::KnownDiscrepancy {
            cause: "the stiffest modes have Df = ρw·cw/Mf ≈ 1e10 1/s with Greenspon's added mass ∝ 1/(m²n²): explicit RK4 needs Δt ≲ 0.2 ns and blows up at 0.1 µs".into(),
        },
    );
    // Step cost: medians of 5 interleaved repeats of 2000 steps; the verdict is a 0/1 so
    // checks.csv stays machine-independent.
    let (c_nsfd, c_rk4) = step_costs(2000, 5);
    let cheaper = "an NSFD step costs less than an RK4 step (1 = yes)";
    checks.push(
        cheaper,
        "Sec. 2.1: \"the present scheme does not require additional function evaluations, thus saving more computation time\"; medians of 5 interleaved timings of 2000 steps, 144 modes (timings in TIMING.md)",
        if c_nsfd < c_rk4 { 1.0 } else { 0.0 },
        1.0,
        "1",
        Relation::Near,
        Tolerance::absolute(0.0, "a yes/no verdict"),
        Expected::Pass,
    );
    let claims = vec![
        Claim::tested(
            "Sec. 2.1",
            "Unlike the well-known Runge-Kutta scheme, the present scheme does not require additional function evaluations",
            no_extra,
        ),
        Claim::tested(
            "Sec. 2.1",
            "thus saving more computation time, as will be shown later",
            cheaper,
        ),
        Claim::untestable(
            "Sec. 6, Table 5",
            "Analytical (DAA1) 2.40 s (thin CFRP, 8 ms) and 1.96 s (thick CFRP, 5 ms) against 208 s and 96 s for LS-DYNA/USA",
            "machine-dependent: our timings and the ratio to the paper's are in report/TIMING.md (`undex-daa bench`)",
        ),
    ];
    Ok(CaseOutput {
        name: NAME.into(),
        title: TITLE.into(),
        reproduces: "The paper's claim that NSFD saves computation time over RK4, as machine-independent conclusions; the timings of Table 5's workloads are in TIMING.md.".into(),
        checks: checks.records,
        sections: vec![],
        interpretations: vec![],
        figures: vec![],
        notes: vec!["Run `cargo run --release -- bench` for the timings, the work-precision table and figure (report/TIMING.md).".into()],
        claims,
    })
}
