use super::*;
use crate::model::plate::basis::odd_modes;
use crate::model::plate::laminate::Laminate;

fn basis(a: f64, b: f64) -> Basis {
    Basis::simply_supported(a, b)
}

const E: f64 = 200e9;
const NU: f64 = 0.3;
const H: f64 = 5e-3;

fn steel() -> MembraneStiffness {
    Laminate::isotropic(E, NU, H).membrane_stiffness()
}

fn cfrp() -> MembraneStiffness {
    let paper = crate::paper::Paper::bundled().unwrap();
    let (angles_deg, ply_thickness_m) = crate::model::readings::CfrpStacking::default().plies();
    Laminate {
        lamina: paper.cfrp_lamina,
        ply_thickness_m,
        angles_deg,
    }
    .membrane_stiffness()
}

/// One mode, isotropic, by hand: the compatibility right-hand side of W sin αx sin βy is
/// ½W²α²β²(cos 2αx + cos 2βy), so F = Eh W²/32·(β²/α² cos 2αx + α²/β² cos 2βy), and the
/// projection gives g = Eh(α⁴ + β⁴)/16·W³ (movable); immovable edges add
/// (α² Nx0 + β² Ny0)·W with Nx0 = EhW²(α² + νβ²)/(8(1 − ν²)), Ny0 likewise.
#[test]
fn one_mode_restoring_pressure_is_the_closed_form() {
    for (a, b) in [(0.5, 0.5), (0.6, 0.4)] {
        let (alpha, beta) = (PI / a, PI / b);
        let w = 0.7 * H;
        let eh = E * H;
        let movable = eh * (alpha.powi(4) + beta.powi(4)) / 16.0 * w.powi(3);
        let nx0 = eh * w * w * (alpha * alpha + NU * beta * beta) / (8.0 * (1.0 - NU * NU));
        let ny0 = eh * w * w * (beta * beta + NU * alpha * alpha) / (8.0 * (1.0 - NU * NU));
        let immovable = movable + (alpha * alpha * nx0 + beta * beta * ny0) * w;
        let one = [Mode { m: 1, n: 1 }];
        for (edges, expected) in [
            (InplaneEdges::Movable, movable),
            (InplaneEdges::Immovable, immovable),
        ] {
            let vk = VonKarman::new(&basis(a, b), &steel(), &one, edges).unwrap();
            crate::assert_rel!(vk.restoring_pressure_pa(&[w])[0], expected, 1e-12);
        }
    }
}

fn amplitudes(count: usize, seed: u64) -> Vec<f64> {
    let mut next = crate::test_rng::xorshift64(seed);
    (0..count)
        .map(|k| H * ((next() >> 11) as f64 / (1u64 << 53) as f64 - 0.5) / (1 + k) as f64)
        .collect()
}

/// g = (4/ab)·∇U_m: the projected force is the gradient of the membrane energy (computed
/// by its own quadrature), by the five-point difference, exact for the quartic U_m.
#[test]
fn the_restoring_pressure_is_the_gradient_of_the_membrane_energy() {
    let modes = odd_modes(3);
    for (membrane, edges) in [
        (steel(), InplaneEdges::Movable),
        (steel(), InplaneEdges::Immovable),
        (cfrp(), InplaneEdges::Immovable),
    ] {
        let vk = VonKarman::new(&basis(0.5, 0.35), &membrane, &modes, edges).unwrap();
        let w = amplitudes(modes.len(), 7);
        let g = vk.restoring_pressure_pa(&w);
        let scale = g.iter().fold(0.0f64, |s, x| s.max(x.abs()));
        let step = 0.1 * H;
        for k in 0..modes.len() {
            let energy = |offset: f64| {
                let mut moved = w.clone();
                moved[k] += offset * step;
                vk.membrane_energy_j(&moved)
            };
            let gradient = (energy(-2.0) - 8.0 * energy(-1.0) + 8.0 * energy(1.0) - energy(2.0))
                / (12.0 * step)
                * 4.0
                / (0.5 * 0.35);
            crate::assert_abs!(gradient, g[k], 1e-10 * scale);
        }
    }
}

#[test]
fn the_tangent_is_the_derivative_of_the_restoring_pressure() {
    let modes = odd_modes(3);
    let vk = VonKarman::new(&basis(0.5, 0.35), &cfrp(), &modes, InplaneEdges::Immovable).unwrap();
    let w = amplitudes(modes.len(), 11);
    let t = vk.tangent_pa_per_m(&w);
    let scale = t.iter().fold(0.0f64, |s, x| s.max(x.abs()));
    for l in 0..modes.len() {
        // g is cubic: the central difference is exact up to step²·g(e_l).
        let step = 1e-3 * H;
        let mut plus = w.clone();
        let mut minus = w.clone();
        plus[l] += step;
        minus[l] -= step;
        let (gp, gm) = (
            vk.restoring_pressure_pa(&plus),
            vk.restoring_pressure_pa(&minus),
        );
        let mut alone = vec![0.0; modes.len()];
        alone[l] = step;
        let cubic = vk.restoring_pressure_pa(&alone);
        for k in 0..modes.len() {
            let difference = (gp[k] - gm[k]) / (2.0 * step) - cubic[k] / step;
            crate::assert_abs!(difference, t[(k, l)], 1e-10 * scale);
        }
    }
}

#[test]
fn the_tangent_times_a_vector_is_the_tangent_matrix_times_it() {
    let modes = odd_modes(3);
    let vk = VonKarman::new(&basis(0.5, 0.35), &cfrp(), &modes, InplaneEdges::Movable).unwrap();
    let (w, v) = (amplitudes(modes.len(), 5), amplitudes(modes.len(), 9));
    let t = vk.tangent_pa_per_m(&w);
    let product = vk.tangent_times(&w, &v);
    let scale = product.iter().fold(0.0f64, |s, x| s.max(x.abs()));
    for k in 0..modes.len() {
        let expected: f64 = (0..modes.len()).map(|l| t[(k, l)] * v[l]).sum();
        crate::assert_abs!(product[k], expected, 1e-12 * scale);
    }
}

/// The (1,1) mode of the 0.5 m steel square with movable edges.
fn one_mode_movable_square() -> VonKarman {
    VonKarman::new(
        &basis(0.5, 0.5),
        &steel(),
        &[Mode { m: 1, n: 1 }],
        InplaneEdges::Movable,
    )
    .unwrap()
}

/// One mode: |∇w| is largest at the edge midpoints, W·π/a (square plate).
#[test]
fn the_largest_slope_of_one_mode_is_w_pi_over_a() {
    let vk = one_mode_movable_square();
    crate::assert_rel!(vk.largest_slope_rad(&[0.01]), (0.01 * PI / 0.5), 1e-12);
}

/// One mode on a square plate, movable edges, at the centre: Nx = F,yy = −4β²B cos(2βy) with
/// B = EhW²α²/(32β²), cos(π) = −1, so Nx = EhW²α²/8; Nxy = 0.
#[test]
fn the_centre_forces_of_one_mode_are_the_closed_form() {
    let vk = one_mode_movable_square();
    let w = 0.01;
    let (nx, ny, nxy) = vk.centre_forces_n_per_m(&[w]);
    let expected = E * H * w * w * (PI / 0.5).powi(2) / 8.0;
    crate::assert_rel!(nx, expected, 1e-12);
    crate::assert_rel!(ny, expected, 1e-12);
    crate::assert_abs!(nxy, 0.0, 1e-9 * expected);
}

/// Doubling the grid changes nothing: the sums are exact for the series (no aliasing).
#[test]
fn the_grid_adds_no_discretization_error() {
    let modes = odd_modes(3);
    let vk = VonKarman::new(&basis(0.5, 0.35), &steel(), &modes, InplaneEdges::Immovable).unwrap();
    let rebuilt = {
        // The same membrane on a grid twice as fine: a mode set whose largest numbers are
        // twice as large builds it; the extra modes carry zero amplitude.
        let mut more = modes.clone();
        more.push(Mode { m: 11, n: 11 });
        VonKarman::new(&basis(0.5, 0.35), &steel(), &more, InplaneEdges::Immovable).unwrap()
    };
    let w = amplitudes(modes.len(), 3);
    let mut w_more = w.clone();
    w_more.push(0.0);
    let coarse = vk.restoring_pressure_pa(&w);
    let refined = rebuilt.restoring_pressure_pa(&w_more);
    assert!(rebuilt.grid_points().0 > vk.grid_points().0 + 5);
    let scale = coarse.iter().fold(0.0f64, |s, x| s.max(x.abs()));
    for k in 0..modes.len() {
        crate::assert_abs!(coarse[k], refined[k], 1e-12 * scale);
    }
}

#[test]
fn a_balanced_stack_is_accepted_and_an_unbalanced_one_refused() {
    assert!(MembraneCompliance::of(&cfrp()).is_ok());
    let paper = crate::paper::Paper::bundled().unwrap();
    let unbalanced = Laminate {
        lamina: paper.cfrp_lamina,
        ply_thickness_m: 0.3e-3,
        angles_deg: vec![30.0, 0.0, 0.0, 30.0],
    }
    .membrane_stiffness();
    let err = MembraneCompliance::of(&unbalanced).unwrap_err();
    assert!(err.to_string().contains("A16 or A26"), "{err}");
}

/// The static one-mode response solves the closed-form cubic K W + κ W³ = c q.
#[test]
fn the_static_one_mode_response_solves_its_cubic() {
    let (a, b) = (0.5, 0.5);
    let one = [Mode { m: 1, n: 1 }];
    let vk = VonKarman::new(&basis(a, b), &steel(), &one, InplaneEdges::Immovable).unwrap();
    let d = E * H.powi(3) / (12.0 * (1.0 - NU * NU));
    let k = d * (2.0 * (PI / a).powi(2)).powi(2);
    let kappa = vk.restoring_pressure_pa(&[1.0])[0];
    for q in [1e3, 1e5, 1e6] {
        let f = 16.0 / (PI * PI) * q;
        let s = static_response(&vk, &[k], &[f]).unwrap();
        let w = s.w_m[0];
        crate::assert_rel!(k * w + kappa * w.powi(3), f, 1e-11);
        assert!(s.residual <= 1e-12, "{s:?}");
    }
}

/// A small load gives the linear response; a large one less than the linear.
#[test]
fn the_small_load_limit_is_linear_and_the_membrane_stiffens() {
    let (a, b) = (0.5, 0.35);
    let modes = odd_modes(3);
    let plate_basis = basis(a, b);
    let section = Laminate::isotropic(E, NU, H).section_stiffness(5.0 / 6.0);
    let stiffness: Vec<f64> = modes
        .iter()
        .map(|k| {
            crate::model::plate::navier::modal_stiffness_n_per_m3(
                &section,
                crate::model::plate::navier::Wavenumbers::of(a, b, k.m, k.n),
                Default::default(),
            )
        })
        .collect();
    for edges in [InplaneEdges::Immovable, InplaneEdges::Movable] {
        let vk = VonKarman::new(&plate_basis, &steel(), &modes, edges).unwrap();
        let load = |q: f64| -> Vec<f64> {
            modes
                .iter()
                .map(|&k| plate_basis.uniform_load_coefficient(k) * q)
                .collect()
        };
        let centre = |w: &[f64]| -> f64 {
            modes
                .iter()
                .zip(w)
                .map(|(&k, w)| w * plate_basis.shape(k, a / 2.0, b / 2.0))
                .sum()
        };
        let linear = |q: f64| -> f64 {
            let f = load(q);
            centre(
                &(0..modes.len())
                    .map(|k| f[k] / stiffness[k])
                    .collect::<Vec<_>>(),
            )
        };
        // w/h ≈ 1e-3: the cubic term is 1e-6 of the linear one.
        let q_small = 1e-3 * H / linear(1.0);
        let small = static_response(&vk, &stiffness, &load(q_small)).unwrap();
        crate::assert_rel!(centre(&small.w_m), linear(q_small), 1e-5);
        let q_large = 2.0 * H / linear(1.0);
        let large = static_response(&vk, &stiffness, &load(q_large)).unwrap();
        let ratio = centre(&large.w_m) / linear(q_large);
        assert!(ratio < 0.8, "{}: w_NL/w_L = {ratio}", edges.name());
    }
}

/// The folded grid ([`Axis`]: odd mode numbers, half the points a direction) gives the sums of
/// the full grid: the same modes with one even mode of zero amplitude added (which keeps the
/// full grid in its direction) have the same restoring pressure, energy and slope to rounding.
#[test]
fn the_folded_grid_is_the_full_grid() {
    let odd = odd_modes(4);
    let w = amplitudes(odd.len(), 11);
    let folded = VonKarman::new(&basis(0.5, 0.35), &cfrp(), &odd, InplaneEdges::Immovable).unwrap();
    assert_eq!(folded.grid_points(), (9, 9));
    for extra in [
        Mode { m: 2, n: 1 },
        Mode { m: 1, n: 2 },
        Mode { m: 2, n: 2 },
    ] {
        let mut modes = odd.clone();
        modes.push(extra);
        let full =
            VonKarman::new(&basis(0.5, 0.35), &cfrp(), &modes, InplaneEdges::Immovable).unwrap();
        assert!(full.grid_points().0 * full.grid_points().1 > 81);
        let mut w_full = w.clone();
        w_full.push(0.0);
        let (g, g_full) = (
            folded.restoring_pressure_pa(&w),
            full.restoring_pressure_pa(&w_full),
        );
        let scale = g.iter().fold(0.0f64, |s, x| s.max(x.abs()));
        for (a, b) in g.iter().zip(&g_full) {
            assert!(
                (a - b).abs() <= 1e-12 * scale,
                "{a} against {b} ({extra:?})"
            );
        }
        crate::assert_rel!(
            folded.membrane_energy_j(&w),
            full.membrane_energy_j(&w_full),
            1e-12
        );
        crate::assert_rel!(
            folded.largest_slope_rad(&w),
            full.largest_slope_rad(&w_full),
            1e-12
        );
    }
}

/// The work estimate before the membrane is built is the built membrane's.
#[test]
fn the_work_of_the_odd_modes_is_known_before_the_build() {
    for per_direction in [1, 3, 6, 12] {
        let vk = VonKarman::new(
            &basis(0.5, 0.35),
            &cfrp(),
            &odd_modes(per_direction),
            InplaneEdges::Immovable,
        )
        .unwrap();
        assert_eq!(
            vk.work_mode_steps(),
            work_mode_steps_of_odd_modes(per_direction)
        );
    }
}
