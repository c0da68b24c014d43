//! The figures of the `cfrp_exponential` case: Figs. 5, 6 and 11 and the LS-DYNA/USA slots of
//! their curves.

use super::*;

/// Figs. 5, 6 and 11, and the LS-DYNA/USA slots of their curves.
pub(super) fn figures(r: &Runs, p0: f64) -> (Vec<Figure>, Vec<(FigureSlot, Curve)>) {
    let (original, improved, taylor1d, taylor2d) =
        (&r.original, &r.improved, &r.taylor1d, &r.taylor2d);
    let fig5 = vec![
        Panel {
            title: "Fig. 5(a) central deflection".into(),
            x_label: "t [ms]".into(),
            y_label: "w [mm]".into(),
            series: vec![
                history_series("DAA1 (NSFD), Greenspon, 144 modes", original, |s| {
                    s.w_m * 1e3
                }),
                history_series("Taylor 1D rigid", taylor1d, |s| s.w_m * 1e3),
                history_series("Taylor 2D", taylor2d, |s| s.w_m * 1e3),
            ],
        },
        Panel {
            title: "Fig. 5(b) normalized total pressure".into(),
            x_label: "t [ms]".into(),
            y_label: "P_tot/P0 [-]".into(),
            series: vec![
                history_series("DAA1 (NSFD), Greenspon, 144 modes", original, |s| {
                    s.p_total_pa / p0
                }),
                history_series("Taylor 1D rigid", taylor1d, |s| s.p_total_pa / p0),
                history_series("Taylor 2D", taylor2d, |s| s.p_total_pa / p0),
            ],
        },
    ];
    let fig6 = vec![
        Panel {
            title: "Fig. 6(a) central deflection".into(),
            x_label: "t [ms]".into(),
            y_label: "w [mm]".into(),
            series: vec![
                history_series("original added mass, Eq. (26)", original, |s| s.w_m * 1e3),
                history_series("improved added mass, Eq. (28)", improved, |s| s.w_m * 1e3),
            ],
        },
        Panel {
            title: "Fig. 6(b) normalized total pressure".into(),
            x_label: "t [ms]".into(),
            y_label: "P_tot/P0 [-]".into(),
            series: vec![
                history_series("original added mass, Eq. (26)", original, |s| {
                    s.p_total_pa / p0
                }),
                history_series("improved added mass, Eq. (28)", improved, |s| {
                    s.p_total_pa / p0
                }),
            ],
        },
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
