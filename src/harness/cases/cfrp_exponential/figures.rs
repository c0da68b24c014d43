//! The figures of the `cfrp_exponential` case: Figs. 5, 6 and 11 and the LS-DYNA/USA slots of
//! their curves.

use super::*;

/// Figs. 5, 6 and 11, and the LS-DYNA/USA slots of their curves.
pub(super) fn figures(r: &Runs, p0: f64) -> (Vec<Figure>, Vec<(FigureSlot, Curve)>) {
    let (original, improved, taylor1d, taylor2d) =
        (&r.original, &r.improved, &r.taylor1d, &r.taylor2d);
    // A panel of `histories`, each labelled, at `value` of a sample.
    let panel = |title: &str,
                 y_label: &str,
                 histories: &[(&str, &History)],
                 value: &dyn Fn(&crate::simulate::Sample) -> f64| Panel {
        title: title.into(),
        x_label: "t [ms]".into(),
        y_label: y_label.into(),
        series: histories
            .iter()
            .map(|(label, h)| history_series(label, h, value))
            .collect(),
    };
    let fig5_runs = [
        ("DAA1 (NSFD), Greenspon, 144 modes", original),
        ("Taylor 1D rigid", taylor1d),
        ("Taylor 2D", taylor2d),
    ];
    let fig6_runs = [
        ("original added mass, Eq. (26)", original),
        ("improved added mass, Eq. (28)", improved),
    ];
    let deflection_mm = |s: &crate::simulate::Sample| s.w_m * 1e3;
    let pressure = |s: &crate::simulate::Sample| s.p_total_pa / p0;
    let fig5 = vec![
        panel(
            "Fig. 5(a) central deflection",
            "w [mm]",
            &fig5_runs,
            &deflection_mm,
        ),
        panel(
            "Fig. 5(b) normalized total pressure",
            "P_tot/P0 [-]",
            &fig5_runs,
            &pressure,
        ),
    ];
    let fig6 = vec![
        panel(
            "Fig. 6(a) central deflection",
            "w [mm]",
            &fig6_runs,
            &deflection_mm,
        ),
        panel(
            "Fig. 6(b) normalized total pressure",
            "P_tot/P0 [-]",
            &fig6_runs,
            &pressure,
        ),
    ];
    let stress_series = |k: usize, label: &str| Series {
        label: label.into(),
        points: original
            .samples
            .iter()
            .zip(&original.extra[k])
            .map(|(s, v)| (s.t_s * 1e3, v / 1e6))
            .collect(),
        markers: false,
        point_labels: Vec::new(),
    };
    let fig11 = vec![
        Panel {
            title: "Fig. 11(b) fibre-direction stress, centre, wet face ply".into(),
            x_label: "t [ms]".into(),
            y_label: "σ11 [MPa]".into(),
            series: vec![stress_series(0, "DAA1 (NSFD), Greenspon, 144 modes")],
        },
        Panel {
            title: "Fig. 11(c) transverse stress, centre, wet face ply".into(),
            x_label: "t [ms]".into(),
            y_label: "σ22 [MPa]".into(),
            series: vec![stress_series(1, "DAA1 (NSFD), Greenspon, 144 modes")],
        },
    ];
    let times = || original.samples.iter().map(|s| s.t_s).collect::<Vec<_>>();
    let slots = paired(
        &SLOTS,
        vec![
            history_curve(original, |s| s.w_m),
            history_curve(original, |s| s.w_m),
            history_curve(original, |s| s.p_total_pa / p0),
            history_curve(improved, |s| s.w_m),
            history_curve(improved, |s| s.p_total_pa / p0),
            Curve::new(times(), original.extra[0].clone()),
            Curve::new(times(), original.extra[1].clone()),
        ],
    );
    (
        vec![
            Figure::new(
                "fig5_cfrp.svg",
                "Fig. 5 — CFRP plate, P0 = 1.5 MPa, τ = 1.3 ms: DAA1 (Greenspon) and Taylor 1D / 2D",
                fig5,
                2,
            ),
            Figure::new(
                "fig6_added_mass.svg",
                "Fig. 6 — original (Eq. 26) and improved (Eq. 28) added mass",
                fig6,
                2,
            ),
            Figure::new(
                "fig11_ply_stresses.svg",
                "Fig. 11 — ply stresses at the plate centre, wet-face ply (z = −h/2, 45°); the paper's evaluation points are in its Fig. 11(a), not available",
                fig11,
                2,
            ),
        ],
        slots,
    )
}
