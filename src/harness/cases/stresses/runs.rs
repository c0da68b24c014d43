//! The runs of the `stresses` case and the checks on them.

use super::*;

/// Part 1: Timoshenko's coefficient (via Roark, a/b = 1).
pub(super) fn static_check(s: &Setup, checks: &mut CheckList) {
    checks.add(
        Kind::BeyondThePaper,
        "static/centre_stress",
        Check {
            name: format!(
                "static centre stress σx·h²/(q a²) of the square plate, Navier at M = {MODES}"
            ),
            source: format!(
                "Timoshenko & Woinowsky-Krieger, Table 8 (Mx = 0.0479 q a², ν = 0.3) as 6·β_T in Roark's Table 11.4 case 1a, second-hand (reference/{}, row {})",
                s.roark_file,
                s.roark_row + 1
            ),
            computed: s.static_stress[0] / s.scale,
            reference: s.beta.value,
            unit: "1".into(),
            tolerance: Tolerance::absolute(
                6.0 * 5e-5 + 0.001 * s.beta.value,
                "β = 6·β_T printed to 4 decimals (± 6 × 5e-5), plus the truncation at M = 6 (0.096 % below M = 60, the convergence table)",
            ),
            ..Check::default()
        },
    );
}

/// Part 2: The late time of the water-damped run is the static solution.
pub(super) fn water_run(s: &Setup, checks: &mut CheckList) -> Result<WaterLate, HarnessError> {
    let water = step_system(Fluid::SEA_WATER, &s.plate);
    let steps = crate::simulate::step_count(TIME_STEP_S, WATER_DURATION_S);
    let mut late = Vec::new();
    let mut water_solver = solver(Scheme::Exact, TIME_STEP_S, WATER_DURATION_S);
    water_solver.output_every = steps / WATER_OUTPUTS;
    crate::simulate::run(&water, &water_solver, &[], STATES, |_, _, w| {
        late = w.to_vec();
        Ok(())
    })?;
    let (late_deflection, late_stress) = centre(&s.field, &s.plate, &late);
    checks.add(
        Kind::Verification,
        "late_time/centre_deflection",
        Check {
            name: format!(
                "centre deflection at t = {} s of the baffled plate in water under a step: the static limit",
                sig(WATER_DURATION_S, 2)
            ),
            source: format!(
                "exact solution: the static Navier solution of the same {} modes under the blocked pressure 2·P0 (Eqs. (23)–(24), (A1) without inertia)",
                MODES * MODES
            ),
            computed: late_deflection,
            reference: s.static_deflection,
            unit: "m".into(),
            tolerance: Tolerance::relative(
                1e-4,
                "the modes that carry the deflection are at rest well below this by 20 s (4e-5 left at 10 s, the (1, n) modes to 1e-13 at 20 s); the exact integrator's rounding is 1e-12",
            ),
            ..Check::default()
        },
    );
    let late_stress_off = late_stress[0] / s.static_stress[0] - 1.0;
    // How far mode (5, 5) still is from its static amplitude.
    let mode_55 = water
        .plate_modes
        .iter()
        .position(|m| (m.m, m.n) == (5, 5))
        .expect("M = 6 holds mode (5, 5)");
    let mode_55_off = late[mode_55] / s.w_static[mode_55] - 1.0;
    Ok(WaterLate {
        stress_off: late_stress_off,
        mode_55_off,
    })
}

/// Part 3: The structurally damped run in air: its late time is the static solution, the stress
/// included. Returns its late centre σx \[Pa\].
pub(super) fn damped_run(s: &Setup, checks: &mut CheckList) -> Result<f64, HarnessError> {
    let damped_plate = s.plate.clone().with_structural_damping(DAMPING_RATIO);
    let damped = step_system(AIR, &damped_plate);
    let mut damped_solver = solver(Scheme::Exact, TIME_STEP_S, DAMPED_DURATION_S);
    damped_solver.output_every =
        crate::simulate::step_count(TIME_STEP_S, DAMPED_DURATION_S) / DAMPED_OUTPUTS;
    let mut damped_late = Vec::new();
    crate::simulate::run(&damped, &damped_solver, &[], STATES, |_, _, w| {
        damped_late = w.to_vec();
        Ok(())
    })?;
    let (_, damped_stress) = centre(&s.field, &s.plate, &damped_late);
    let omega_11 = damped.fundamental_omega_rad_per_s();
    let envelope = (-DAMPING_RATIO * omega_11 * DAMPED_DURATION_S).exp();
    checks.add(
        Kind::Verification,
        "damped_late_time/centre_stress",
        Check {
            name: format!(
                "centre stress σx at t = {} s of the baffled plate in air with ζ = {} % under a step: the static limit",
                sig(DAMPED_DURATION_S, 2),
                sig(DAMPING_RATIO * 100.0, 2)
            ),
            source: format!(
                "exact solution: the static Navier stress of the same {} modes under the blocked pressure 2·P0",
                MODES * MODES
            ),
            computed: damped_stress[0],
            reference: s.static_stress[0],
            unit: "Pa".into(),
            tolerance: Tolerance::relative(
                1e-6,
                format!(
                    "the fundamental's envelope e^(−ζ·ω11·t) is {} at {} s and every faster mode's is smaller; the exact integrator's rounding is 1e-12",
                    sig(envelope, 2),
                    sig(DAMPED_DURATION_S, 2)
                ),
            ),
            ..Check::default()
        },
    );
    Ok(damped_stress[0])
}

/// Part 4: The lightly damped run in air: the first peak is twice the static value.
pub(super) fn air_run(s: &Setup) -> Result<AirRun, HarnessError> {
    let mut air_solver = solver(Scheme::Exact, TIME_STEP_S, AIR_DURATION_S);
    air_solver.output_every = 1;
    let mut history: Vec<Row> = Vec::new();
    let mut peaks = StressPeaks::default();
    crate::simulate::run(&s.air, &air_solver, &[], STATES, |sample, _, w| {
        let (deflection, stress) = centre(&s.field, &s.plate, w);
        peaks.observe(&s.field, sample.t_s, &s.field.stresses(w));
        history.push((sample.t_s, deflection, stress));
        Ok(())
    })?;
    // The first peak of the deflection: the first sample above both neighbours.
    let first_peak = (1..history.len() - 1)
        .find(|&k| history[k].1 > history[k - 1].1 && history[k].1 >= history[k + 1].1)
        // No turn within the run: the last sample, which the check then judges.
        .unwrap_or(history.len() - 1);
    let t_first = history[first_peak].0;
    // The stress's first peak: the largest σx before the deflection comes back (1.5 × the
    // time of its first peak).
    let first_stress = history
        .iter()
        .take_while(|(t, _, _)| *t <= 1.5 * t_first)
        .map(|(_, _, s)| s[0])
        .fold(f64::NEG_INFINITY, f64::max);
    let overall_stress = history
        .iter()
        .map(|(_, _, s)| s[0])
        .fold(f64::NEG_INFINITY, f64::max);
    let asymmetry = history
        .iter()
        .map(|(_, _, s)| (s[0] - s[1]).abs())
        .fold(0.0, f64::max)
        / overall_stress;
    Ok(AirRun {
        history,
        peaks,
        first_peak,
        t_first,
        first_stress,
        overall_stress,
        asymmetry,
    })
}

/// The reason of the light-damping checks' 1 %.
const TWO_PERCENT_REASON: &str = "every odd-odd mode's classical frequency ratio (m² + n²)/2 is an odd integer, so at π/ω11 every mode of the undamped classical plate peaks at once and the first peak is exactly twice the static value; FSDT's shear, the air's mode-dependent added mass (0.6 % of ms) and its radiation damping shift this by less than 1 %";

/// The light-damping checks of the air run, and the damped run's stress against Timoshenko.
pub(super) fn air_checks(s: &Setup, air: &AirRun, damped_stress: f64, checks: &mut CheckList) {
    let (history, first_peak, first_stress) = (&air.history, air.first_peak, air.first_stress);
    let (beta, scale) = (&s.beta, s.scale);
    checks.add(
        Kind::Verification,
        "light_damping/first_peak_deflection",
        Check {
            name: "first peak of the centre deflection in air / twice the static deflection"
                .into(),
            source: format!(
                "exact solution: twice the static Navier deflection of the same {} modes under 2·P0 (a step's dynamic factor)",
                MODES * MODES
            ),
            computed: history[first_peak].1 / (2.0 * s.static_deflection),
            reference: 1.0,
            unit: "1".into(),
            tolerance: Tolerance::relative(0.01, TWO_PERCENT_REASON),
            ..Check::default()
        },
    );
    let timoshenko = |what: &str| {
        format!(
            "Timoshenko & Woinowsky-Krieger, Table 8, via Roark's Table 11.4 (second-hand, reference/{}, row {}), times the step's dynamic factor 2; {what}",
            s.roark_file,
            s.roark_row + 1
        )
    };
    // The modes' positive shares of the static centre stress σx, summed (the band of the first
    // cycle's peak): each mode's dynamic stress under the step is s_k(1 − cos ω_k t), between 0
    // and 2 s_k, so the sum never exceeds 2 Σ max(s_k, 0).
    let positive_share = {
        use crate::model::stress::field::{StressField, Verdict};
        let field = StressField::new(
            &s.plate,
            MODES,
            Verdict::VonMises {
                yield_stress_pa: None,
            },
            None,
        )
        .expect("the static solution condenses the rotations");
        let w = crate::model::stress::static_uniform_pressure_amplitudes_m(&s.plate, MODES, s.q);
        let at = field.centre_point() * field.faces().len() + field.faces().len() - 1;
        let shares: Vec<f64> = (0..w.len())
            .map(|k| {
                let mut alone = vec![0.0; w.len()];
                alone[k] = w[k];
                field.stresses(&alone).in_plane_pa[at][0]
            })
            .collect();
        shares.iter().map(|s| s.max(0.0)).sum::<f64>() / shares.iter().sum::<f64>()
    };
    let stress_tolerance = || {
        Tolerance::relative(
            0.01 + 0.001 + 6.0 * 5e-5 / beta.value,
            format!(
                "{TWO_PERCENT_REASON}; the truncation at M = 6 (0.1 %) and β's printed digits (0.1 %)"
            ),
        )
    };
    checks.add(
        Kind::BeyondThePaper,
        "light_damping/centre_stress_at_first_deflection_peak",
        Check {
            name: "centre stress σx in air at the first peak of the deflection / twice Timoshenko's static centre stress 6 × 0.0479 q a²/h²".into(),
            source: timoshenko("at the instant π/ω11 every mode peaks"),
            computed: history[first_peak].2[0] / (2.0 * beta.value * scale),
            reference: 1.0,
            unit: "1".into(),
            tolerance: stress_tolerance(),
            ..Check::default()
        },
    );
    checks.add(
        Kind::BeyondThePaper,
        "light_damping/first_cycle_peak_centre_stress",
        Check {
            name: "largest centre stress σx in air over the first cycle / twice Timoshenko's static centre stress".into(),
            source: timoshenko("the issue's expectation for the peak"),
            computed: first_stress / (2.0 * beta.value * scale),
            reference: 1.0,
            unit: "1".into(),
            tolerance: stress_tolerance(),
            expected: crate::harness::compare::Expected::KnownDiscrepancy {
                cause: "the factor 2 of one degree of freedom holds at the instant π/ω11, not for the largest value of the cycle: the higher modes' share of the static centre stress is negative (one mode alone overshoots it by 11.5 %), and near the crest of (1,1) the faster modes swing through zero, so the sum passes twice the static stress by about 6 % (measured 1.064 at M = 6 and 1.065 at M = 12, over the first cycle)".into(),
                // Between the instant π/ω11 (exactly twice the static stress) and (1,1) alone at
                // its crest with the other modes' negative share at zero (twice its share).
                band: crate::harness::compare::Band::absolute(
                    0.0,
                    positive_share - 1.0,
                    format!(
                        "each mode's stress under a step swings between 0 and twice its static share s_k, so the cycle's largest centre stress lies between twice the static one (every mode at its crest at π/ω11) and twice the sum of the positive shares ({} of the static stress, computed mode by mode from the static Navier solution at M = 6)",
                        sig(positive_share, 4)
                    ),
                ),
            },
            ..Check::default()
        },
    );
    checks.add(
        Kind::BeyondThePaper,
        "damped_late_time/centre_stress_against_timoshenko",
        Check {
            name: format!(
                "centre stress σx at t = {} s of the structurally damped run in air (ζ = {} %) / Timoshenko's static centre stress 6 × 0.0479 q a²/h²",
                sig(DAMPED_DURATION_S, 2),
                sig(DAMPING_RATIO * 100.0, 2)
            ),
            source: format!(
                "Timoshenko & Woinowsky-Krieger, Table 8, via Roark's Table 11.4 (second-hand, reference/{}, row {}): the static moment, which a damped run's late time must reach",
                s.roark_file,
                s.roark_row + 1
            ),
            computed: damped_stress / (beta.value * scale),
            reference: 1.0,
            unit: "1".into(),
            tolerance: Tolerance::relative(
                0.001 + 6.0 * 5e-5 / beta.value + 1e-6,
                "the truncation at M = 6 (0.096 % below M = 60, the convergence table), β's printed digits (± 6 × 5e-5) and the damped run's 1e-6 from its static limit (the check above)",
            ),
            ..Check::default()
        },
    );
}

/// σx = σy at the centre of the square plate.
pub(super) fn symmetry_check(air: &AirRun, checks: &mut CheckList) {
    checks.add(
        Kind::Verification,
        "centre/sigma_x_equals_sigma_y",
        Check {
            name: "largest |σx − σy| at the centre of the square plate over the air run, relative to the peak σx".into(),
            source: "exact solution: symmetry of the square plate (σx = σy at the centre)".into(),
            computed: air.asymmetry,
            reference: 0.0,
            unit: "1".into(),
            tolerance: Tolerance::absolute(1e-9, "rounding of the modal sums (36 terms of 1e-3 relative size)"),
            ..Check::default()
        },
    );
}
