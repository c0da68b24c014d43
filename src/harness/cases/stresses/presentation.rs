//! The tables, readings and figure of the `stresses` case.

use super::*;

/// The convergence table of the static solution.
pub(super) fn convergence_table(s: &Setup) -> Table {
    let at = |m: u32| crate::model::stress::field::static_centre_and_corner(&s.plate, m, s.q);
    let converged = at(CONVERGED_MODES);
    let mut convergence = Table::new(&[
        "M (modes per direction)",
        "centre deflection",
        "centre stress σx",
        "corner twisting stress τxy",
    ]);
    for m in [1, 2, 3, 4, 6, 8, 12] {
        let v = at(m);
        convergence.row(vec![
            m.to_string(),
            percent(v[0] / converged[0] - 1.0),
            percent(v[1] / converged[1] - 1.0),
            percent(v[2] / converged[2] - 1.0),
        ]);
    }
    convergence
}

/// The case's numbers: static, first peak, first cycle, run and plate-wide peak.
pub(super) fn numbers_table(s: &Setup, air: &AirRun) -> Table {
    let peak = air.peaks.judged.expect("the run has outputs");
    let mut numbers = Table::new(&["quantity", "value"]);
    for (what, value) in [
        (
            "static centre stress σx·h²/(q a²), Navier".to_string(),
            sig(s.static_stress[0] / s.scale, 5),
        ),
        (
            "Timoshenko's 6 × 0.0479 (Roark's β)".into(),
            s.beta.as_printed(),
        ),
        (
            "first peak of w in air [ms]".into(),
            sig(air.t_first * 1e3, 4),
        ),
        (
            "σx at the first peak of w / twice the static σx".into(),
            sig(
                air.history[air.first_peak].2[0] / (2.0 * s.static_stress[0]),
                5,
            ),
        ),
        (
            "largest σx of the first cycle / twice the static σx".into(),
            sig(air.first_stress / (2.0 * s.static_stress[0]), 5),
        ),
        (
            format!(
                "largest σx over the {} ms / twice the static σx",
                sig(AIR_DURATION_S * 1e3, 2)
            ),
            sig(air.overall_stress / (2.0 * s.static_stress[0]), 4),
        ),
        (
            "largest von Mises stress over the plate / twice the static centre von Mises".into(),
            sig(peak.value / (2.0 * s.static_stress[0]), 4),
        ),
    ] {
        numbers.row(vec![what, value]);
    }
    numbers
}

/// The reading of the water-damped and structurally damped runs.
pub(super) fn late_reading(s: &Setup, water: &WaterLate, damped_stress: f64) -> String {
    format!(
        "In water the deflection reaches its static value (the check above), but the centre stress is still {} off it at {} s: the higher modes, which weigh more in the stress than in the deflection, radiate poorly below coincidence and ring for tens of seconds in DAA1 (mode (5, 5) is {} off its static amplitude at {} s), so the water's radiation damping alone does not make the late-time stress a static check at any practical duration. With a structural damping ratio of {} % (`structure.damping_ratio`, an assumed value) every mode settles in air: at {} s the centre stress is {} (relative) off the static Navier stress and {} off Timoshenko's 6 × 0.0479 q a²/h² (the two checks above).",
        percent(water.stress_off),
        sig(WATER_DURATION_S, 2),
        percent(water.mode_55_off),
        sig(WATER_DURATION_S, 2),
        sig(DAMPING_RATIO * 100.0, 2),
        sig(DAMPED_DURATION_S, 2),
        sig(damped_stress / s.static_stress[0] - 1.0, 2),
        percent(damped_stress / (s.beta.value * s.scale) - 1.0)
    )
}

/// The reading of the lightly damped run.
pub(super) fn air_reading(s: &Setup, air: &AirRun) -> String {
    let peak = air.peaks.judged.expect("the run has outputs");
    format!(
        "At the first peak of the deflection the lightly damped run's centre stress is twice the static stress, as the odd-integer frequency ratios promise. The largest stress is not there: the higher modes' share of the static centre stress is negative, and as they swing through zero near the crest of the fundamental the centre stress passes twice the static value, over the first cycle and over the {} ms alike (largest: {} of twice the static value). So a design that takes twice the static stress as a step's dynamic peak is right for the first peak of a lightly damped panel, not for its whole response. Over the whole plate the largest von Mises stress ({} Pa at (x, y) = ({}, {}) m, t = {} s) is at a corner, where the twisting moment puts the faces in pure shear: on a held-down corner Timoshenko's corner force R = 2·Mxy = 0.065 q a² gives √3·6·Mxy/h² = 0.338 q a²/h², above the centre's 0.287.",
        sig(AIR_DURATION_S * 1e3, 2),
        sig(air.overall_stress / (2.0 * s.static_stress[0]), 4),
        sig(peak.value, 4),
        sig(peak.x_m, 3),
        sig(peak.y_m, 3),
        sig(peak.t_s, 4)
    )
}

/// The air run's centre deflection and stress over their static values.
pub(super) fn air_figure(s: &Setup, air: &AirRun) -> Figure {
    let step = |f: &dyn Fn(&Row) -> f64| -> Vec<(f64, f64)> {
        air.history.iter().map(|s| (s.0 * 1e3, f(s))).collect()
    };
    Figure::new(
        "stresses_thin_steel_step_in_air.svg",
        "The thin steel plate (a/h = 100) in air under a step, baffled: centre deflection and centre stress over their static values",
        vec![Panel {
            title: format!("{MODES} × {MODES} modes, exact scheme at Δt = 20 µs"),
            x_label: "t [ms]".into(),
            y_label: "value / static value [-]".into(),
            series: vec![
                Series {
                    label: "centre deflection".into(),
                    points: step(&|r| r.1 / s.static_deflection),
                    markers: false,
                    point_labels: Vec::new(),
                },
                Series {
                    label: "centre stress σx (air-backed face)".into(),
                    points: step(&|r| r.2[0] / s.static_stress[0]),
                    markers: false,
                    point_labels: Vec::new(),
                },
            ],
        }],
        1,
    )
}

/// The setting of the runs.
pub(super) fn setting_text(s: &Setup) -> String {
    format!(
        "Square steel plate (Table 1's steel), a = {} m, h = {} mm (a/h = {}), {MODES} × {MODES} modes, in an infinite rigid baffle under a step of P0 = {} kPa (blocked pressure 2·P0), the exact scheme at Δt = {} µs: in water for {} s (damped), in air with a structural damping ratio ζ = {} % for {} s, and in air (ρ = {} kg/m³, c = {} m/s, lightly damped) for {} ms.\n\n",
        sig(SIDE_M, 3),
        sig(s.plate.thickness_m() * 1e3, 3),
        sig(SIDE_M / s.plate.thickness_m(), 3),
        sig(P0_PA / 1e3, 3),
        sig(TIME_STEP_S * 1e6, 3),
        sig(WATER_DURATION_S, 2),
        sig(DAMPING_RATIO * 100.0, 2),
        sig(DAMPED_DURATION_S, 2),
        AIR.density_kg_per_m3,
        AIR.sound_speed_m_per_s,
        sig(AIR_DURATION_S * 1e3, 2)
    )
}

pub(super) const REPRODUCES: &str = "Beyond the paper (Sec. 6 names stresses as the next step): the whole-plate stresses of a thin steel plate against Timoshenko's static centre stress, the static limit of damped runs (the water's radiation, and a structural damping ratio in air) and the step's dynamic factor 2.";

/// What this case would compare with and could not reach.
pub(super) fn untestable() -> Vec<Untestable> {
    vec![
        Untestable::new(
            "Soden, Hinton & Kaddour 1998 and 2002 (the World-Wide Failure Exercise)",
            "the measured biaxial failure envelopes of unidirectional laminae (σ2–τ12, σ1–τ12, σ1–σ2) with their lamina data, against the criteria of `simulate --stresses` and `sweep`",
            "neither paper, nor a transcription of their envelope points, was reachable here; the criteria are checked by hand calculations (src/model/stress/failure.rs) and Tsai–Hill against Aérospatiale's worked example (the section below)",
        ),
        Untestable::new(
            "a published worked example for maximum stress, Tsai–Wu, Hashin or the delamination index",
            "the strength ratio printed for a stated lamina, stress state and criterion",
            "the one printed worked example found (Aérospatiale's C6, checked here) uses Tsai–Hill; those found for the others were homework questions with approximate answers, none a printed value with its source",
        ),
    ]
}
