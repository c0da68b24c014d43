//! The static large-deflection response: Newton's method on K W + g(W) = f with the
//! membrane's exact tangent (the large-deflection case's converged solve of Levy's loads).

use super::VonKarman;
use nalgebra::DVector;

/// A static solution of K_k W_k + g_k(W) = f_k.
#[derive(Debug, Clone, PartialEq)]
pub struct StaticSolution {
    pub w_m: Vec<f64>,
    /// Newton iterations over all load increments.
    pub iterations: usize,
    /// max_k |K_k W_k + g_k − f_k| / max_k |f_k| at the end.
    pub residual: f64,
}

/// The static solve did not converge.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error(
    "the large-deflection static solve did not converge: relative residual {residual:e} after {iterations} Newton iterations"
)]
pub struct NotConverged {
    pub residual: f64,
    pub iterations: usize,
}

/// The static large-deflection response to the modal loads `load_pa` (c_k·q for a uniform
/// pressure q) of the plate with modal stiffnesses `stiffness_n_per_m3` (K_k, Eq. (A1)):
/// Newton's method on K W + g(W) = f with the exact tangent, the load applied in increments
/// (each increment starts from the last solution), to a relative residual of 1e-12.
pub fn static_response(
    membrane: &VonKarman,
    stiffness_n_per_m3: &[f64],
    load_pa: &[f64],
) -> Result<StaticSolution, NotConverged> {
    let count = load_pa.len();
    let zero = vec![0.0; count];
    static_response_from(membrane, stiffness_n_per_m3, load_pa, (&zero, &zero), 8)
}

/// [`static_response`] continued from a known solution: `start` = (W, f) with W the solution
/// under the modal loads f, the load taken from f to `load_pa` in `increments` equal steps (a
/// load path, e.g. a table of loads in ascending order, each from the last).
pub fn static_response_from(
    membrane: &VonKarman,
    stiffness_n_per_m3: &[f64],
    load_pa: &[f64],
    start: (&[f64], &[f64]),
    increments: usize,
) -> Result<StaticSolution, NotConverged> {
    let count = load_pa.len();
    let scale = load_pa.iter().fold(0.0f64, |s, f| s.max(f.abs()));
    let (start_w, start_load) = start;
    let mut w = start_w.to_vec();
    if scale == 0.0 {
        return Ok(StaticSolution {
            w_m: vec![0.0; count],
            iterations: 0,
            residual: 0.0,
        });
    }
    let increments = increments.max(1);
    const TOLERANCE: f64 = 1e-12;
    const MAX_ITERATIONS: usize = 40;
    let (mut iterations, mut residual) = (0, f64::INFINITY);
    let residual_of = |w: &[f64], fraction: f64| -> Vec<f64> {
        let g = membrane.restoring_pressure_pa(w);
        (0..count)
            .map(|k| {
                let f = start_load[k] + fraction * (load_pa[k] - start_load[k]);
                stiffness_n_per_m3[k] * w[k] + g[k] - f
            })
            .collect()
    };
    let norm = |r: &[f64]| r.iter().fold(0.0f64, |s, x| s.max(x.abs())) / scale;
    for step in 1..=increments {
        let fraction = step as f64 / increments as f64;
        let mut r = residual_of(&w, fraction);
        residual = norm(&r);
        let mut local = 0;
        while residual > TOLERANCE {
            if local == MAX_ITERATIONS {
                return Err(NotConverged {
                    residual,
                    iterations,
                });
            }
            let mut j = membrane.tangent_pa_per_m(&w);
            for k in 0..count {
                j[(k, k)] += stiffness_n_per_m3[k];
            }
            let Some(lu) = j.lu().solve(&DVector::from_vec(r.clone())) else {
                return Err(NotConverged {
                    residual,
                    iterations,
                });
            };
            // Backtracking on the residual: the cubic stiffening makes a full step overshoot
            // far from the solution.
            let mut length = 1.0;
            loop {
                let trial: Vec<f64> = (0..count).map(|k| w[k] - length * lu[k]).collect();
                let rt = residual_of(&trial, fraction);
                let nt = norm(&rt);
                if nt < residual || length < 1e-3 {
                    w = trial;
                    r = rt;
                    residual = nt;
                    break;
                }
                length *= 0.5;
            }
            local += 1;
            iterations += 1;
        }
    }
    Ok(StaticSolution {
        w_m: w,
        iterations,
        residual,
    })
}
