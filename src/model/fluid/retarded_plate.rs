//! Exact linear acoustics of the simply-supported plate set in an infinite rigid baffle: the
//! modal retarded kernels. The radiated pressure is the retarded Rayleigh integral
//! p_r(x, t) = −(ρw/2π) ∫∫ ẅ(x′, t − R/cw)/R dA′; with ẅ = Σ_j ψ_j q̈_j, the modal pressure of
//! mode i (its projection, as the DAA1 pressure of Eq. (23)) is a memory integral
//!
//! ```text
//! p_i(t) = ∫∫ ψ_i p_r dA / ∫∫ ψ_i² dA = −Σ_j ∫₀^{d/cw} 𝓗_ij(τ) q̈_j(t − τ) dτ,   d = √(a² + b²)
//! 𝓗_ij(τ) = ρw cw/(2π ∫∫ψ_i²) · Θ_ij(cw τ)
//! Θ_ij(r) = ∮ C_ij(r cos θ, r sin θ) dθ,   C_ij(s) = ∫∫ ψ_i(x) ψ_j(x − s) dA
//! ```
//! (the distance-weighted integral of the rigid plate, [`crate::model::fluid::retarded`], with the mode
//! shapes as weights). The shapes are separable, so C_ij(u, v) = Cx(u)·Cy(v) with 1D
//! correlations of sines in closed form, and the four quadrants fold into
//! Θ_ij(r) = ∫ Ex(r cos θ) Ey(r sin θ) dθ over θ ∈ [0, π/2] where r cos θ ≤ a and r sin θ ≤ b,
//! E(u) = C(u) + C(−u); this smooth angular integral is taken by composite Gauss–Legendre.
//!
//! Limits (tested): at τ = 0, 𝓗_ij = ρw cw δ_ij (orthogonal modes, plane-wave radiation: DAA1's
//! early-time limit); ∫𝓗_ij dτ = 𝓜_ij, the modal added-mass matrix of
//! [`crate::model::fluid::rayleigh`] (DAA1's late-time limit), computed here independently as a 2D
//! integral over (r, θ) ([`modal_added_mass_by_distance`]).

use crate::model::fluid::Fluid;
use crate::model::fluid::retarded::{DiscreteKernel, RetardedSystem};
use crate::model::plate::basis::{Basis, Mode};
use crate::model::quadrature::{Reference, composite};
use crate::model::recent::Recent;
use nalgebra::DMatrix;
use std::f64::consts::PI;

/// Most odd modes per direction with exact acoustics: 36 modes, whose 666 kernel pairs cost
/// 1296 multiply–adds per kernel point and step (the deflection converges by M = 3, Sec. 4.3).
pub const MAX_MODES_PER_DIRECTION: u32 = 6;

/// sin(kπu/L) and cos(kπu/L) for k = 0 … `sines.len()` − 1, by powers of e^{iπu/L} (two
/// transcendental calls for all k; the error grows as k·ε).
fn harmonics(length_m: f64, u: f64, sines: &mut [f64], cosines: &mut [f64]) {
    let (s1, c1) = (PI * u / length_m).sin_cos();
    let (mut s, mut c) = (0.0, 1.0);
    for (sk, ck) in sines.iter_mut().zip(cosines.iter_mut()) {
        (*sk, *ck) = (s, c);
        (s, c) = (s * c1 + c * s1, c * c1 - s * s1);
    }
}

/// C_{mm′}(u) = ∫ X_m(x) X_m′(x − u) dx over the overlap, X_m(x) = sin(mπx/L), for 0 ≤ u ≤ L \[m\],
/// from `sines`/`cosines` = [`harmonics`] at u.
fn correlation_from(m: u32, m2: u32, length_m: f64, u: f64, sines: &[f64], cosines: &[f64]) -> f64 {
    let (alpha, beta) = (m as f64 * PI / length_m, m2 as f64 * PI / length_m);
    let (sin_alpha_u, sin_beta_u) = (sines[m as usize], sines[m2 as usize]);
    // ∫_u^L sin(αx) sin(β(x − u)) dx = ½∫ cos((α − β)x + βu) dx − ½∫ cos((α + β)x − βu) dx,
    // with (α ± β)L = (m ± m′)π.
    let sign_minus = if (m + m2).is_multiple_of(2) {
        1.0
    } else {
        -1.0
    };
    let first = if m == m2 {
        0.5 * (length_m - u) * cosines[m2 as usize]
    } else {
        0.5 * (sign_minus * sin_beta_u - sin_alpha_u) / (alpha - beta)
    };
    let second = 0.5 * (-sign_minus * sin_beta_u - sin_alpha_u) / (alpha + beta);
    first - second
}

/// E_{mm′}(u) = C_{mm′}(u) + C_{mm′}(−u) = C_{mm′}(u) + C_{m′m}(u) for 0 ≤ u ≤ L, 0 beyond \[m\].
fn even_correlation_from(
    m: u32,
    m2: u32,
    length_m: f64,
    u: f64,
    sines: &[f64],
    cosines: &[f64],
) -> f64 {
    if u >= length_m {
        return 0.0;
    }
    correlation_from(m, m2, length_m, u, sines, cosines)
        + correlation_from(m2, m, length_m, u, sines, cosines)
}

/// The distinct unordered index pairs of one direction among the mode pairs (i ≤ j), and where
/// each mode pair finds its own.
struct DirectionPairs {
    pairs: Vec<(u32, u32)>,
    /// `of[i·N + j]`: the index into `pairs` of (mode i, mode j).
    of: Vec<usize>,
    /// Harmonics needed: 0 … the largest index.
    harmonics: usize,
}

impl DirectionPairs {
    fn new(n: usize, index: impl Fn(usize) -> u32) -> DirectionPairs {
        let mut pairs: Vec<(u32, u32)> = Vec::new();
        let mut of = vec![0; n * n];
        for i in 0..n {
            for j in i..n {
                let (p, q) = (index(i), index(j));
                let key = (p.min(q), p.max(q));
                let at = pairs.iter().position(|&k| k == key).unwrap_or_else(|| {
                    pairs.push(key);
                    pairs.len() - 1
                });
                of[i * n + j] = at;
                of[j * n + i] = at;
            }
        }
        let harmonics = (0..n).map(&index).max().unwrap_or(0) as usize + 1;
        DirectionPairs {
            pairs,
            of,
            harmonics,
        }
    }

    /// E of every pair at u = `coordinate`(node) for each node, `[pair·nodes + node]`.
    fn even_correlations(
        &self,
        length_m: f64,
        coordinates: impl Iterator<Item = f64>,
        nodes: usize,
    ) -> Vec<f64> {
        let mut e = vec![0.0; self.pairs.len() * nodes];
        let (mut sines, mut cosines) = (vec![0.0; self.harmonics], vec![0.0; self.harmonics]);
        for (k, u) in coordinates.enumerate() {
            if u >= length_m {
                continue;
            }
            harmonics(length_m, u, &mut sines, &mut cosines);
            for (p, &(m, m2)) in self.pairs.iter().enumerate() {
                e[p * nodes + k] = even_correlation_from(m, m2, length_m, u, &sines, &cosines);
            }
        }
        e
    }
}

/// The modal retarded kernels of a set of plate modes.
#[derive(Debug, Clone)]
pub struct ModalKernels {
    basis: Basis,
    modes: Vec<Mode>,
    reference: Reference,
    /// The largest wavenumbers (x, y) of the mode set \[1/m\]: they set the panel counts.
    max_wavenumbers: (f64, f64),
}

impl ModalKernels {
    pub fn new(basis: &Basis, modes: &[Mode]) -> ModalKernels {
        assert!(
            basis.is_sine_series(),
            "the retarded kernels are sine series (the scenario refuses fluid.model = \"retarded\" on any other basis)"
        );
        let max_wavenumbers = modes.iter().fold((0.0f64, 0.0f64), |(kx, ky), &mode| {
            let (a, b) = basis.wavenumbers(mode);
            (kx.max(a), ky.max(b))
        });
        ModalKernels {
            basis: *basis,
            modes: modes.to_vec(),
            reference: Reference::default(),
            max_wavenumbers,
        }
    }

    pub fn modes(&self) -> &[Mode] {
        &self.modes
    }

    /// Gauss panels for an integral whose integrand's phase changes by `phase_span` \[rad\]:
    /// one panel of 8 points per 2 rad, and at least two (`panel_scale` > 1 refines, for tests).
    fn panels(phase_span: f64, panel_scale: f64) -> usize {
        ((2.0 + (phase_span / 2.0).ceil()) * panel_scale).ceil() as usize
    }

    /// Θ_ij(r) \[m²\] for every pair (row-major N × N), with the angular rule refined by
    /// `panel_scale` (1 in use).
    fn theta_matrix(&self, r_m: f64, panel_scale: f64) -> Vec<f64> {
        let (a, b) = (self.basis.length_x_m, self.basis.length_y_m);
        let n = self.modes.len();
        let mut theta = vec![0.0; n * n];
        let (lo, hi) = if r_m <= 0.0 {
            (0.0, PI / 2.0)
        } else {
            ((a / r_m).min(1.0).acos(), (b / r_m).min(1.0).asin())
        };
        if hi <= lo {
            return theta;
        }
        let (kx, ky) = self.max_wavenumbers;
        // d/dθ (αu + βv) = r(−α sin θ + β cos θ): at most r·√(α² + β²), for both factors.
        let span = 2.0 * r_m * kx.hypot(ky) * (hi - lo);
        let rule = composite(&self.reference, lo, hi, Self::panels(span, panel_scale));
        let nodes = rule.nodes.len();
        let x = DirectionPairs::new(n, |i| self.modes[i].m);
        let y = DirectionPairs::new(n, |i| self.modes[i].n);
        let ex = x.even_correlations(a, rule.nodes.iter().map(|t| r_m * t.cos()), nodes);
        let ey = y.even_correlations(b, rule.nodes.iter().map(|t| r_m * t.sin()), nodes);
        for i in 0..n {
            for j in i..n {
                let (px, py) = (x.of[i * n + j], y.of[i * n + j]);
                let value: f64 = rule
                    .weights
                    .iter()
                    .zip(&ex[px * nodes..(px + 1) * nodes])
                    .zip(&ey[py * nodes..(py + 1) * nodes])
                    .map(|((w, x), y)| w * x * y)
                    .sum();
                theta[i * n + j] = value;
                theta[j * n + i] = value;
            }
        }
        theta
    }

    /// 𝓗_ij(τ) \[Pa·s/m\], row-major N × N: the modal pressure on mode i per unit modal
    /// acceleration of mode j, τ ago.
    pub fn kernel_pa_s_per_m(&self, fluid: &Fluid, tau_s: f64) -> Vec<f64> {
        self.kernel_refined(fluid, tau_s, 1.0)
    }

    fn kernel_refined(&self, fluid: &Fluid, tau_s: f64, panel_scale: f64) -> Vec<f64> {
        let n = self.modes.len();
        let mut h = self.theta_matrix(fluid.sound_speed_m_per_s * tau_s, panel_scale);
        let area = self.basis.length_x_m * self.basis.length_y_m;
        for i in 0..n {
            let scale = fluid.impedance_pa_s_per_m()
                / (2.0 * PI * self.basis.norm_fraction(self.modes[i]) * area);
            for v in &mut h[i * n..(i + 1) * n] {
                *v *= scale;
            }
        }
        h
    }

    /// The kernels on the uniform grid τ_k = kΔt with trapezoidal weights, as the rigid plate's
    /// [`DiscreteKernel`]; the τ = 0 matrix is ρw cw·I exactly (the modes are orthogonal).
    pub fn discrete(&self, fluid: &Fluid, dt_s: f64) -> DiscreteKernel {
        let (a, b) = (self.basis.length_x_m, self.basis.length_y_m);
        let steps = (a.hypot(b) / fluid.sound_speed_m_per_s / dt_s).ceil() as usize + 1;
        let n = self.modes.len();
        let mut weights = Vec::with_capacity((steps + 1) * n * n);
        for k in 0..=steps {
            let end = if k == 0 || k == steps { 0.5 } else { 1.0 };
            let h = if k == 0 {
                let mut h0 = vec![0.0; n * n];
                for i in 0..n {
                    h0[i * n + i] = fluid.impedance_pa_s_per_m();
                }
                h0
            } else {
                self.kernel_pa_s_per_m(fluid, k as f64 * dt_s)
            };
            weights.extend(h.iter().map(|v| end * v * dt_s));
        }
        DiscreteKernel {
            time_step_s: dt_s,
            modes: n,
            weights,
        }
    }
}

/// How many discrete kernels [`discrete_kernel`] keeps (N²·J values each: 0.6 MB for 9 modes
/// of a 0.1 m plate at 0.1 µs).
pub const KEPT_KERNELS: usize = 8;

/// [`ModalKernels::discrete`] of `modes` on `basis`, kept for the process: the kernels depend on
/// the fluid, the plate's size and the modes only (`daa1_accuracy`'s steel and CFRP plates are
/// the same 0.1 m square).
pub fn discrete_kernel(fluid: &Fluid, basis: &Basis, modes: &[Mode], dt_s: f64) -> DiscreteKernel {
    type Key = (Fluid, Basis, Vec<Mode>, u64);
    static KEPT: Recent<Key, DiscreteKernel> = Recent::new(KEPT_KERNELS);
    KEPT.get_or_compute((*fluid, *basis, modes.to_vec(), dt_s.to_bits()), || {
        ModalKernels::new(basis, modes).discrete(fluid, dt_s)
    })
}

/// The baffled plate under exact acoustics with its modes `modes` (from rest, blocked pressure
/// 2Pi, output at the plate centre), on the kernels' grid of step `dt_s`. The Appendix A plate
/// (rotations condensed out): rotatory inertia is not carried here.
pub fn baffled_plate_system(
    fluid: &Fluid,
    plate: &crate::model::plate::Plate,
    modes: &[Mode],
    dt_s: f64,
) -> RetardedSystem {
    let basis = plate.basis();
    let (xc, yc) = (plate.length_x_m / 2.0, plate.length_y_m / 2.0);
    RetardedSystem {
        areal_mass_kg_per_m2: plate.areal_mass_kg_per_m2(),
        stiffness_n_per_m3: modes
            .iter()
            .map(|&m| plate.modal_stiffness_n_per_m3(m))
            .collect(),
        load_coefficient: modes
            .iter()
            .map(|&m| basis.uniform_load_coefficient(m))
            .collect(),
        probe: modes.iter().map(|&m| basis.shape(m, xc, yc)).collect(),
        kernel: discrete_kernel(fluid, &basis, modes, dt_s),
    }
}

/// The late-time limit of the kernels, ∫₀^{d/cw} 𝓗_ij dτ = (ρw/2π∫∫ψ_i²) ∫₀^d Θ_ij(r) dr
/// \[kg/m²\]: the modal added-mass matrix, by composite Gauss–Legendre in r (split at a and b)
/// and in θ; `panel_scale` > 1 refines both (to estimate the quadrature error).
pub fn modal_added_mass_by_distance(
    fluid: &Fluid,
    kernels: &ModalKernels,
    panel_scale: f64,
) -> DMatrix<f64> {
    let (a, b) = (kernels.basis.length_x_m, kernels.basis.length_y_m);
    let n = kernels.modes.len();
    let c = fluid.sound_speed_m_per_s;
    let (kx, ky) = kernels.max_wavenumbers;
    let (s, l, d) = (a.min(b), a.max(b), a.hypot(b));
    let mut total = vec![0.0; n * n];
    for (lo, hi) in [(0.0, s), (s, l), (l, d)] {
        if hi <= lo {
            continue;
        }
        let span = 2.0 * (hi - lo) * kx.hypot(ky);
        let rule = composite(
            &kernels.reference,
            lo,
            hi,
            ModalKernels::panels(span, panel_scale),
        );
        for (r, w) in rule.nodes.iter().zip(&rule.weights) {
            let h = kernels.kernel_refined(fluid, r / c, panel_scale);
            for (t, v) in total.iter_mut().zip(&h) {
                // ∫ 𝓗(τ) dτ = ∫ 𝓗(r/c) dr / c.
                *t += w * v / c;
            }
        }
    }
    DMatrix::from_row_slice(n, n, &total)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::plate::basis::odd_modes;
    use crate::model::quadrature::gauss_legendre;

    fn basis(a: f64, b: f64) -> Basis {
        Basis::simply_supported(a, b)
    }

    #[test]
    fn the_closed_form_correlation_matches_quadrature() {
        let (x, w) = gauss_legendre(64);
        let l = 0.3;
        for (m, m2) in [(1, 1), (1, 3), (3, 1), (5, 3), (2, 5), (7, 7)] {
            for u in [0.0, 0.01, 0.1, 0.17, 0.29, 0.3] {
                let sx = |x: f64| (m as f64 * PI * x / l).sin();
                let sy = |x: f64| (m2 as f64 * PI * x / l).sin();
                // ∫_u^L X_m(x) X_m′(x − u) dx.
                let q: f64 = x
                    .iter()
                    .zip(&w)
                    .map(|(t, w)| {
                        let xx = u + (l - u) * (t + 1.0) / 2.0;
                        w * (l - u) / 2.0 * sx(xx) * sy(xx - u)
                    })
                    .sum();
                let (mut sines, mut cosines) = ([0.0; 8], [0.0; 8]);
                harmonics(l, u, &mut sines, &mut cosines);
                let c = correlation_from(m, m2, l, u, &sines, &cosines);
                assert!((c - q).abs() < 1e-14, "({m}, {m2}) u = {u}: {c} vs {q}");
            }
        }
    }

    #[test]
    fn at_tau_zero_the_kernel_is_rho_c_on_the_diagonal() {
        let fluid = Fluid::SEA_WATER;
        let k = ModalKernels::new(&basis(0.15, 0.25), &odd_modes(3));
        let h = k.kernel_pa_s_per_m(&fluid, 0.0);
        let n = k.modes().len();
        for i in 0..n {
            for j in 0..n {
                let expected = if i == j {
                    fluid.impedance_pa_s_per_m()
                } else {
                    0.0
                };
                assert!(
                    (h[i * n + j] - expected).abs() < 1e-12 * fluid.impedance_pa_s_per_m(),
                    "({i}, {j}): {}",
                    h[i * n + j]
                );
            }
        }
    }

    #[test]
    fn the_angular_rule_is_converged() {
        let fluid = Fluid::SEA_WATER;
        let k = ModalKernels::new(&basis(0.1, 0.1), &odd_modes(4));
        let rho_c = fluid.impedance_pa_s_per_m();
        for r in [0.003, 0.05, 0.1, 0.12, 0.14] {
            let tau = r / fluid.sound_speed_m_per_s;
            let h = k.kernel_refined(&fluid, tau, 1.0);
            let fine = k.kernel_refined(&fluid, tau, 3.0);
            for (x, y) in h.iter().zip(&fine) {
                assert!((x - y).abs() < 1e-12 * rho_c, "r = {r}: {x} vs {y}");
            }
        }
    }
}
