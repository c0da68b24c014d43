use super::*;
use crate::model::plate::basis::Support;

fn square(a: f64) -> Basis {
    Basis {
        support: Support::SimplySupported,
        length_x_m: a,
        length_y_m: a,
    }
}

/// The uniform square piston, M/(ρw a³).
fn piston(cells: usize) -> f64 {
    let one = vec![vec![1.0; cells]];
    let m = separable_matrix_kg(&Fluid::SEA_WATER, 1.0, 1.0, &one, &one, &[(0, 0)]);
    m[(0, 0)] / Fluid::SEA_WATER.density_kg_per_m3
}

#[test]
fn uniform_square_piston_matches_its_closed_form() {
    // (4/3)[(1 − √2) + 3 ln(1 + √2)]/(2π) = 0.473201…
    let exact = 4.0 / 3.0 * ((1.0 - 2f64.sqrt()) + 3.0 * (1.0 + 2f64.sqrt()).ln()) / (2.0 * PI);
    crate::assert_rel!(exact, 0.473_201_004_409, 1e-11);
    let (coarse, fine) = (piston(128), piston(256));
    let extrapolated = (4.0 * fine - coarse) / 3.0;
    crate::assert_rel!(extrapolated, exact, 1e-5);
    assert!(
        (fine - exact).abs() < (coarse - exact).abs() / 3.0,
        "converges: {coarse} → {fine} toward {exact}"
    );
}

/// Gauss–Legendre nodes and weights on [−1, 1] (Newton on P_n): the quadrature oracle.
fn gauss_legendre(n: usize) -> Vec<(f64, f64)> {
    (0..n)
        .map(|i| {
            let mut t = (PI * (i as f64 + 0.75) / (n as f64 + 0.5)).cos();
            loop {
                let (mut p0, mut p1) = (1.0, t);
                for k in 2..=n {
                    let p2 = ((2 * k - 1) as f64 * t * p1 - (k - 1) as f64 * p0) / k as f64;
                    (p0, p1) = (p1, p2);
                }
                let dp = n as f64 * (t * p1 - p0) / (t * t - 1.0);
                let step = p1 / dp;
                t -= step;
                if step.abs() < 1e-16 {
                    return (t, 2.0 / ((1.0 - t * t) * dp * dp));
                }
            }
        })
        .collect()
}

/// The quadrant is the exact corner formula to the bit in the near field, and the far-field
/// series agrees with a 10 × 10-point Gauss–Legendre quadrature of 1/r over the cell (an
/// independent oracle: the integrand is smooth there) to 3e-15; the corner formula itself
/// loses digits to cancellation far out (measured and printed). On square cells the series
/// is symmetric to the bit; oblong cells (the unit quadrant's aspect) are covered too.
#[test]
fn the_kernel_quadrant_is_the_corner_formula_near_and_the_quadrature_far() {
    let nodes = gauss_legendre(10);
    for (nx, ny, hx, hy) in [
        (150, 150, 1.0, 1.0),
        (300, 120, 0.4, 1.0),
        (40, 90, 1.0, 0.3),
    ] {
        let f = |i: usize, j: usize| antiderivative((i as f64 - 0.5) * hx, (j as f64 - 0.5) * hy);
        let k = kernel_quadrant(nx, ny, hx, hy);
        let near = NEAR_FIELD_CELLS * f64::max(hx, hy);
        let (mut worst_series, mut worst_corner, mut far) = (0.0f64, 0.0f64, 0);
        for d in 0..nx {
            for e in 0..ny {
                let (x, y) = (d as f64 * hx, e as f64 * hy);
                let corners = f(d + 1, e + 1) - f(d, e + 1) - f(d + 1, e) + f(d, e);
                if x.hypot(y) < near - 1e-9 {
                    assert_eq!(
                        k[d * ny + e].to_bits(),
                        corners.to_bits(),
                        "near ({d}, {e})"
                    );
                    continue;
                }
                if (d + e) % 5 != 0 {
                    continue;
                }
                far += 1;
                // Compensated (Neumaier) sum of the 100 node values.
                let (mut sum, mut carry) = (0.0f64, 0.0f64);
                for &(s, ws) in &nodes {
                    for &(t, wt) in &nodes {
                        let (px, py) = (x + 0.5 * hx * s, y + 0.5 * hy * t);
                        let term = ws * wt / px.hypot(py);
                        let next = sum + term;
                        carry += if sum.abs() >= term.abs() {
                            (sum - next) + term
                        } else {
                            (term - next) + sum
                        };
                        sum = next;
                    }
                }
                let quadrature = 0.25 * hx * hy * (sum + carry);
                worst_series = worst_series.max((k[d * ny + e] / quadrature - 1.0).abs());
                worst_corner = worst_corner.max((corners / quadrature - 1.0).abs());
            }
        }
        println!(
            "{nx} x {ny} cells {hx} x {hy}: {far} far cells, series within {worst_series:.1e} of the quadrature, corner formula within {worst_corner:.1e}"
        );
        assert!(far > 200, "{far} far cells checked");
        // The series' truncation (below 4e-16 at the near-field edge) plus the rounding of
        // its dozen operations and of the quadrature (measured worst 1.3e-15); the corner
        // formula is 1e-11 to 1e-10 off here.
        assert!(
            worst_series < 3e-15,
            "series vs quadrature: {worst_series:e}"
        );
        if nx == ny && hx == hy {
            for d in 0..nx {
                for e in 0..d {
                    if (d as f64).hypot(e as f64) < near {
                        continue;
                    }
                    assert_eq!(
                        k[d * ny + e].to_bits(),
                        k[e * ny + d].to_bits(),
                        "({d}, {e})"
                    );
                }
            }
        }
    }
}

/// The streamed kernel pass (row blocks, never the whole quadrant) is the product with the
/// whole quadrant, to rounding, with a partial last block.
#[test]
fn the_streamed_kernel_pass_is_the_whole_product() {
    let (nx, ny, aspect) = (3 * STREAMED_ROWS + 17, 150, 0.7);
    let pairs = 5;
    let s: Vec<f64> = (0..nx * pairs)
        .map(|i| ((i * 7919) % 1000) as f64 / 1000.0 - 0.5)
        .collect();
    let s_t = nalgebra::DMatrixView::from_slice(&s, nx, pairs);
    let kernel = kernel_quadrant(nx, ny, aspect, 1.0);
    let whole = nalgebra::DMatrixView::from_slice(&kernel, ny, nx) * s_t;
    let streamed = streamed_kernel_pass(nx, ny, aspect, s_t);
    let scale = whole.amax();
    let worst = (&whole - &streamed).amax() / scale;
    assert!(
        worst < 1e-14,
        "streamed vs whole: {worst:e} of the largest entry"
    );
}

#[test]
fn fft_correlations_equal_the_direct_sums() {
    let shapes: Vec<Vec<f64>> = [1, 3, 7, 23]
        .iter()
        .map(|&m| square(1.0).axis_factor_at_cell_centres(Direction::X, m, 253))
        .chain(std::iter::once(
            (0..253).map(|k| (k as f64).sqrt()).collect(),
        ))
        .collect();
    let c = Correlator::new(&shapes);
    for a in 0..shapes.len() {
        for b in 0..shapes.len() {
            let direct = folded_correlation(&shapes[a], &shapes[b]);
            let fast = c.folded(a, b);
            let scale = direct.iter().fold(0.0f64, |s, x| s.max(x.abs()));
            for (x, y) in fast.iter().zip(&direct) {
                crate::assert_abs!(*x, *y, 1e-12 * scale);
            }
        }
    }
}

#[test]
fn the_closed_form_rectangular_piston_matches_the_grid() {
    let exact = 4.0 / 3.0 * ((1.0 - 2f64.sqrt()) + 3.0 * (1.0 + 2f64.sqrt()).ln()) / (2.0 * PI);
    let square = piston_added_mass_kg_per_m2(&Fluid::SEA_WATER, 0.2, 0.2);
    crate::assert_rel!(
        square / (Fluid::SEA_WATER.density_kg_per_m3 * 0.2),
        exact,
        1e-14
    );
    // A 1 × 2.5 piston on the grid, Richardson-extrapolated.
    let (a, b) = (0.1, 0.25);
    let grid = |n: usize| {
        let (x, y) = (vec![vec![1.0; n]], vec![vec![1.0; 5 * n / 2]]);
        separable_matrix_kg(&Fluid::SEA_WATER, a, b, &x, &y, &[(0, 0)])[(0, 0)] / (a * b)
    };
    let extrapolated = (4.0 * grid(128) - grid(64)) / 3.0;
    crate::assert_rel!(
        piston_added_mass_kg_per_m2(&Fluid::SEA_WATER, a, b),
        extrapolated,
        1e-5
    );
    // Symmetric in the sides.
    crate::assert_rel!(
        piston_added_mass_kg_per_m2(&Fluid::SEA_WATER, a, b),
        piston_added_mass_kg_per_m2(&Fluid::SEA_WATER, b, a),
        1e-14
    );
}

#[test]
fn discretization_converges_at_second_order() {
    let basis = square(0.1);
    let modes = [
        Mode { m: 1, n: 1 },
        Mode { m: 3, n: 3 },
        Mode { m: 1, n: 5 },
    ];
    let diag = |n: usize| {
        let m = matrix_on_grid(&Fluid::SEA_WATER, &basis, &modes, n, n);
        (0..3).map(|k| m[(k, k)]).collect::<Vec<_>>()
    };
    let (a, b, c) = (diag(128), diag(256), diag(512));
    for k in 0..3 {
        let order = ((a[k] - b[k]) / (b[k] - c[k])).abs().log2();
        assert!(
            (1.8..2.2).contains(&order),
            "mode {:?}: order {order}",
            modes[k]
        );
    }
}

#[test]
fn symmetric_and_invariant_under_the_side_swap() {
    let modes = [
        Mode { m: 1, n: 1 },
        Mode { m: 1, n: 3 },
        Mode { m: 3, n: 1 },
        Mode { m: 3, n: 3 },
    ];
    let a = Basis {
        support: Support::SimplySupported,
        length_x_m: 0.15,
        length_y_m: 0.25,
    };
    let b = Basis {
        support: Support::SimplySupported,
        length_x_m: 0.25,
        length_y_m: 0.15,
    };
    let swapped: Vec<Mode> = modes.iter().map(|m| Mode { m: m.n, n: m.m }).collect();
    let ma = modal_added_mass_on(&Fluid::SEA_WATER, &a, &modes, (128, 128));
    let mb = modal_added_mass_on(&Fluid::SEA_WATER, &b, &swapped, (128, 128));
    for i in 0..4 {
        for j in 0..4 {
            let (x, y) = (ma.areal_kg_per_m2[(i, j)], ma.areal_kg_per_m2[(j, i)]);
            crate::assert_abs!(x, y, 1e-12 * x.abs().max(1.0));
            crate::assert_abs!(x, mb.areal_kg_per_m2[(i, j)], 1e-9 * x.abs().max(1.0));
        }
    }
    let eig = ma.areal_kg_per_m2.clone().symmetric_eigenvalues();
    assert!(eig.iter().all(|l| *l > 0.0), "positive definite: {eig}");
}

#[test]
fn modes_of_different_symmetry_do_not_couple() {
    // (1,1) is symmetric about both centre lines, (2,1) antisymmetric in x, (1,2) in y.
    let modes = [
        Mode { m: 1, n: 1 },
        Mode { m: 2, n: 1 },
        Mode { m: 1, n: 2 },
        Mode { m: 2, n: 2 },
    ];
    let m = modal_added_mass_on(&Fluid::SEA_WATER, &square(0.1), &modes, (128, 128));
    let scale = m.diagonal(0);
    for i in 0..4 {
        for j in 0..4 {
            if i != j {
                crate::assert_abs!(m.areal_kg_per_m2[(i, j)], 0.0, 1e-12 * scale);
            }
        }
    }
    // Modes of the same class do couple.
    let same = modal_added_mass_on(
        &Fluid::SEA_WATER,
        &square(0.1),
        &[Mode { m: 1, n: 1 }, Mode { m: 1, n: 3 }],
        (128, 128),
    );
    assert!(
        same.areal_kg_per_m2[(0, 1)] > 0.05 * same.diagonal(0),
        "{}",
        same.areal_kg_per_m2
    );
}
