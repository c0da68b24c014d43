use super::*;
use crate::model::stress::{
    combine, ply_axes_weights, static_uniform_pressure_amplitudes_m, stress_weights_in_ply,
};

fn steel(a: f64, b: f64, h: f64) -> Plate {
    Plate {
        laminate: crate::model::fixtures::steel_laminate(h),
        ..crate::model::fixtures::steel_plate(a, b)
    }
}

/// At every grid point and face the field equals the point stresses of
/// [`crate::model::stress`] (the same Navier weights, summed another way), in the plate
/// axes for an isotropic plate and in the ply axes for a laminate.
#[test]
fn grid_stresses_equal_the_point_stresses() {
    let paper = crate::paper::Paper::bundled().unwrap();
    let cfrp = paper.cfrp_plate(0.1, crate::model::readings::CfrpStacking::default());
    let m = 4;
    let w: Vec<f64> = (0..(m * m) as usize)
        .map(|k| 1e-4 / (1.0 + k as f64) * if k % 3 == 0 { -1.0 } else { 1.0 })
        .collect();
    for (plate, verdict) in [
        (
            steel(1.0, 0.8, 5e-3),
            Verdict::VonMises {
                yield_stress_pa: None,
            },
        ),
        (
            cfrp,
            Verdict::Lamina {
                strengths: None,
                criterion: FailureCriterion::TsaiWu,
            },
        ),
    ] {
        let field = StressField::new(&plate, m, verdict, None).unwrap();
        let s = field.stresses(&w);
        let faces = field.faces().len();
        for point in [0, 7, field.centre_point(), 50, field.points() - 1] {
            let (x, y) = field.point_m(point);
            for (f, face) in field.faces().iter().enumerate() {
                let weights = stress_weights_in_ply(&plate, m, x, y, face.z_m, face.ply);
                let expected = match verdict {
                    Verdict::VonMises { .. } => [
                        combine(&weights.sigma_x, &w),
                        combine(&weights.sigma_y, &w),
                        combine(&weights.tau_xy, &w),
                    ],
                    Verdict::Lamina { .. } => {
                        let p = ply_axes_weights(&plate, &weights, face.ply);
                        [
                            combine(&p.sigma_1, &w),
                            combine(&p.sigma_2, &w),
                            combine(&p.tau_12, &w),
                        ]
                    }
                };
                let got = s.in_plane_pa[point * faces + f];
                let scale = expected.iter().fold(1.0f64, |a, v| a.max(v.abs()));
                for i in 0..3 {
                    crate::assert_abs!(got[i], expected[i], 1e-12 * scale);
                }
            }
        }
    }
}

/// The static Navier solution of a square steel plate under uniform pressure. The largest
/// von Mises stress on the grid is not at the centre but at a corner, where the twisting
/// moment Mxy puts the faces in pure shear: √3·6·Mxy/h² against the centre's equal-biaxial
/// 6·Mx/h². Timoshenko & Woinowsky-Krieger (§30, Table 8, a/b = 1, as printed in its
/// second-hand copies; not a report reference) give Mx = 0.0479 q a² at the centre and the
/// corner force R = 2·Mxy = 0.065 q a²: so 0.338 q a²/h² at the corner against 0.287 at the
/// centre. At the centre σx = σy. The largest transverse shear is at the mid-edges on the
/// mid-plane, with the resultant Q = (2/3)·τ·h there within 1 % of Timoshenko's (Qx)max =
/// 0.338 q a.
#[test]
fn static_square_plate_peaks_at_the_corners_and_shears_at_the_edges() {
    let (a, h, q) = (1.0, 0.01, 1e4);
    let plate = steel(a, a, h);
    let m = 40;
    let w = static_uniform_pressure_amplitudes_m(&plate, m, q);
    let field = StressField::new(
        &plate,
        m,
        Verdict::VonMises {
            yield_stress_pa: Some(1.0),
        },
        None,
    )
    .unwrap();
    let stresses = field.stresses(&w);
    let mut peaks = StressPeaks::default();
    peaks.observe(&field, 0.5, &stresses);
    let peak = peaks.judged.unwrap();
    let corners = [(0.0, 0.0), (0.0, a), (a, 0.0), (a, a)];
    assert!(corners.contains(&(peak.x_m, peak.y_m)), "{peak:?}");
    assert!(peak.face.z_m.abs() == h / 2.0);
    let scale = q * a * a / (h * h);
    crate::assert_rel!(peak.value / scale, 3f64.sqrt() * 6.0 * 0.065 / 2.0, 0.01);
    let faces = field.faces().len();
    let centre = stresses.in_plane_pa[field.centre_point() * faces + faces - 1];
    crate::assert_rel!(centre[0], centre[1], 1e-12);
    crate::assert_rel!(centre[0] / scale, 6.0 * 0.0479, 0.002);
    let first = peaks.first_failure.unwrap();
    assert_eq!(first.t_s, 0.5);
    assert_eq!(
        first, peak,
        "the first failure is the largest of its instant"
    );
    let shear = peaks.transverse_shear.unwrap();
    let mid_edge = [(0.0, a / 2.0), (a, a / 2.0), (a / 2.0, 0.0), (a / 2.0, a)];
    assert!(
        mid_edge.contains(&(shear.x_m, shear.y_m)),
        "the transverse shear peaks at a mid-edge: {shear:?}"
    );
    // The parabola's peak at the mid-plane is 1.5·Q/h.
    assert_eq!(shear.face.z_m, 0.0, "{shear:?}");
    let resultant = shear.value * h / 1.5;
    crate::assert_rel!(resultant / (q * a), 0.338, 0.01);
}

/// The transverse shear by equilibrium: zero on both faces, and on a homogeneous plate the
/// parabola 1.5·Q/h at the mid-plane, with Q = k·G·h·γ the section's shear force (the
/// static Navier solution is in moment equilibrium, Q = Mx,x + Mxy,y): 1.25·G·γxz for
/// k = 5/6, at every grid point.
#[test]
fn recovered_shear_vanishes_on_the_faces_and_is_the_parabola_of_the_shear_force() {
    let (a, b, h, q) = (1.0, 0.7, 0.02, 1e4);
    let plate = steel(a, b, h);
    let m = 6;
    let w = static_uniform_pressure_amplitudes_m(&plate, m, q);
    let field = StressField::new(
        &plate,
        m,
        Verdict::VonMises {
            yield_stress_pa: None,
        },
        None,
    )
    .unwrap();
    let stresses = field.stresses(&w);
    let heights = field.shear_faces();
    assert_eq!(
        heights.iter().map(|f| f.z_m).collect::<Vec<_>>(),
        vec![-h / 2.0, 0.0, h / 2.0]
    );
    let section = plate.section();
    let g = plate.laminate.lamina.g13_pa;
    let mut largest = 0.0f64;
    for point in 0..field.points() {
        let (x, y) = field.point_m(point);
        let gamma_xz: f64 = crate::model::plate::odd_modes(m)
            .into_iter()
            .zip(&w)
            .map(|(mode, wi)| {
                let (alpha, beta) = plate.basis().wavenumbers(mode);
                let rx = plate.rotations_per_deflection(&section, mode).x_per_m;
                (rx + alpha) * (alpha * x).cos() * (beta * y).sin() * wi
            })
            .sum();
        largest = largest.max(gamma_xz.abs());
        let tau = |k: usize| stresses.transverse_pa[point * heights.len() + k];
        for face in [0, 2] {
            assert!(
                tau(face)[0].abs() < 1e-6 * g * largest.max(1e-12),
                "{:?}",
                tau(face)
            );
        }
        let expected = 1.5 * plate.shear_correction * g * gamma_xz;
        assert!(
            (tau(1)[0] - expected).abs() <= 1e-9 * g * largest.max(1e-12),
            "at ({x}, {y}): {} against {expected}",
            tau(1)[0]
        );
    }
    assert!(largest > 0.0);
}

/// Stress convergence in the number of modes (static Navier solution of the square steel
/// plate under uniform pressure, against M = 60 odd modes per direction): the centre
/// deflection is within 1 % from M = 2 (4 modes), the centre bending stress from M = 3 (9
/// modes), the corner's twisting stress, whose series converges most slowly, from M = 4
/// (16 modes); one mode fewer misses each (measured: 2.4 %, 2.0 % and 1.5 %).
#[test]
fn stresses_converge_more_slowly_than_the_deflection() {
    let (a, h, q) = (1.0, 0.01, 1e4);
    let plate = steel(a, a, h);
    let at = |m: u32| static_centre_and_corner(&plate, m, q);
    let reference = at(60);
    let error = |m: u32, k: usize| (at(m)[k] / reference[k] - 1.0).abs();
    for (k, enough) in [(0, 2), (1, 3), (2, 4)] {
        assert!(
            error(enough, k) < 0.01,
            "quantity {k} at M = {enough}: {}",
            error(enough, k)
        );
        assert!(
            error(enough - 1, k) > 0.01,
            "quantity {k} at M = {}: {}",
            enough - 1,
            error(enough - 1, k)
        );
    }
}

/// The judged value of a state is at most Σ |W_k|·M_k ([`StressField::mode_bounds`]) for the
/// sublinear verdicts (von Mises; Tsai–Wu and maximum stress with the delamination index), on
/// random states; Tsai–Hill and Hashin have no bounds; a skipped state cannot raise the
/// largest judged value ([`StressPeaks::may_rise`]).
#[test]
fn the_mode_bounds_bound_every_state() {
    let paper = crate::paper::Paper::bundled().unwrap();
    let cfrp = paper.cfrp_plate(0.1, crate::model::readings::CfrpStacking::default());
    let strengths = LaminaStrengths {
        xt_pa: 2.0e9,
        xc_pa: 1.2e9,
        yt_pa: 5.0e7,
        yc_pa: 2.0e8,
        s12_pa: 8.0e7,
        s23_pa: Some(6.0e7),
        interlaminar_shear_pa: Some(9.0e7),
    };
    let m = 4;
    let mut next = crate::test_rng::xorshift64(7);
    let mut random = move || (next() >> 11) as f64 / (1u64 << 53) as f64 - 0.5;
    let lamina = |criterion| Verdict::Lamina {
        strengths: Some(strengths),
        criterion,
    };
    for (plate, verdict, bounded) in [
        (
            steel(1.0, 0.8, 5e-3),
            Verdict::VonMises {
                yield_stress_pa: Some(240e6),
            },
            true,
        ),
        (cfrp.clone(), lamina(FailureCriterion::TsaiWu), true),
        (cfrp.clone(), lamina(FailureCriterion::MaxStress), true),
        (cfrp.clone(), lamina(FailureCriterion::TsaiHill), false),
        (cfrp.clone(), lamina(FailureCriterion::Hashin), false),
    ] {
        let field = StressField::new(&plate, m, verdict, None).unwrap();
        let Some(bounds) = field.mode_bounds() else {
            assert!(!bounded, "{verdict:?}");
            continue;
        };
        assert!(bounded, "{verdict:?}");
        for _ in 0..50 {
            let w: Vec<f64> = (0..(m * m) as usize)
                .map(|k| 1e-3 * random() / (1.0 + k as f64))
                .collect();
            let mut peaks = StressPeaks::default();
            peaks.observe(&field, 0.0, &field.stresses(&w));
            let judged = peaks.judged.unwrap().value;
            let bound: f64 = w.iter().zip(bounds).map(|(w, b)| w.abs() * b).sum();
            assert!(
                judged <= bound * (1.0 + 1e-12),
                "{verdict:?}: {judged} > {bound}"
            );
            // Skipped against a largest above its bound; judged against one below its value.
            let with_largest = |value: f64| StressPeaks {
                judged: Some(FieldPeak {
                    value,
                    ..peaks.judged.unwrap()
                }),
                ..StressPeaks::default()
            };
            assert!(
                !with_largest(1.01 * bound).may_rise(&field, &w),
                "{verdict:?}"
            );
            assert!(
                with_largest(0.99 * judged).may_rise(&field, &w),
                "{verdict:?}"
            );
        }
    }
}
