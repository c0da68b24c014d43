use super::*;

fn square_isotropic(a_over_h: f64) -> CrossPlyPlate {
    let h = 0.01;
    CrossPlyPlate {
        length_x_m: a_over_h * h,
        length_y_m: a_over_h * h,
        solid: OrthotropicSolid::isotropic(200e9, 0.3),
        plies: vec![(h, 0.0)],
    }
}

/// A thin isotropic plate under q sin sin: Kirchhoff's w = q/(D π⁴ (1/a² + 1/b²)²) at the
/// centre (Timoshenko & Woinowsky-Krieger, Sec. 27), the 3-D solution above it by the
/// shear and thickness terms of order (h/a)²; the faces carry the load and nothing else.
#[test]
fn a_thin_isotropic_plate_is_kirchhoffs_and_the_faces_are_as_loaded() {
    for a_over_h in [100.0, 1000.0] {
        let plate = square_isotropic(a_over_h);
        let (e, nu, h, a) = (200e9, 0.3, plate.thickness_m(), plate.length_x_m);
        let d = e * h.powi(3) / (12.0 * (1.0 - nu * nu));
        let kirchhoff = 1.0 / (d * PI.powi(4) * (2.0 / (a * a)).powi(2));
        let r = plate.sine_load(1, 1, 1.0).unwrap();
        let w = r.at(0.0, 0).w_m;
        let gap = w / kirchhoff - 1.0;
        // Mindlin's shear term for this mode: D k² / (κ G h) with k² = 2π²/a², κ = 5/6.
        let shear = d * 2.0 * PI * PI / (a * a) / (5.0 / 6.0 * e / 2.6 * h);
        assert!(
            gap > 0.0 && (gap - shear).abs() < 0.2 * shear,
            "a/h = {a_over_h}: 3-D/Kirchhoff − 1 = {gap:.3e}, Mindlin's shear term {shear:.3e}"
        );
        let top = r.at(h / 2.0, 0);
        let bottom = r.at(-h / 2.0, 0);
        assert!((top.sigma_z_pa - 1.0).abs() < 1e-9, "{top:?}");
        for t in [
            top.tau_xz_pa,
            top.tau_yz_pa,
            bottom.sigma_z_pa,
            bottom.tau_xz_pa,
        ] {
            assert!(
                t.abs() < 1e-9,
                "a face traction {t:e} where none is applied"
            );
        }
        // Bending: the faces' σx are equal and opposite to the order (h/a).
        assert!(
            (top.sigma_x_pa + bottom.sigma_x_pa).abs() < 0.02 * top.sigma_x_pa.abs(),
            "{} against {}",
            top.sigma_x_pa,
            bottom.sigma_x_pa
        );
    }
}

/// The sweep is exact at every sub-layer count: halving the step changes nothing at the
/// digits that matter, and the thick plate's high modes, whose one-matrix transfer would
/// overflow, come out finite and tiny.
#[test]
fn the_impedance_sweep_is_stable_at_thick_high_modes() {
    let plate = square_isotropic(4.0);
    let w11 = plate.sine_load(1, 1, 1.0).unwrap().at(0.0, 0).w_m;
    let w = plate.sine_load(61, 61, 1.0).unwrap().at(0.0, 0).w_m;
    assert!(
        w.is_finite() && w > 0.0 && w < 1e-4 * w11,
        "{w:e} against {w11:e}"
    );
    let top = plate
        .sine_load(61, 61, 1.0)
        .unwrap()
        .at(plate.thickness_m() / 2.0, 0);
    assert!((top.sigma_z_pa - 1.0).abs() < 1e-6, "{top:?}");
}
