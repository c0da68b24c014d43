//! Rayleigh–Ritz in-air frequencies of the simply-supported FSDT plate on its **full** bending
//! stiffness, D16 and D26 included: what the Navier solution of Sec. 2.2 (Appendix A) drops.
//!
//! ```text
//! w  = Σ W_mn sin(αm x) sin(βn y)      ψx = Σ X_mn cos(αm x) sin(βn y)      ψy = Σ Y_mn sin(αm x) cos(βn y)
//! U  = ½ ∫∫ κᵀ D κ + A55 γxz² + A44 γyz² dA,   κ = (ψx,x, ψy,y, ψx,y + ψy,x),   γ = (w,x + ψx, w,y + ψy)
//! T  = ½ ∫∫ I0 ẇ² dA                                  (no rotatory inertia, as in Appendix A)
//! ```
//! with m, n = 1 … N of **both** parities: D16 and D26 couple sin·sin with cos·cos terms, whose
//! integral ∫ sin(mπx/a) cos(pπx/a) dx is non-zero only for m + p odd, so they couple modes of
//! different parity. The functions satisfy the geometric conditions of the simple support
//! (w = 0, and the rotation along each edge zero); the rotations are condensed out statically
//! (they carry no inertia), K = K_ww − K_wr K_rr⁻¹ K_rw, and ω² are the eigenvalues of
//! K/(I0 ab/4). With D16 = D26 = 0 every term decouples and the Ritz frequencies are the Navier
//! ones exactly (Eq. (A1) with the Reddy reading of (A6), which is what the energy gives).

use crate::model::plate::basis::Mode;
use crate::model::plate::laminate::SectionStiffness;
use nalgebra::DMatrix;
use std::f64::consts::PI;

/// The two 1-D factors of the series.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Factor {
    Sin,
    Cos,
}

/// ∫₀ᴸ f_m(x) g_p(x) dx of sin/cos factors f_m = sin(mπx/L) (m ≥ 1) or cos(mπx/L) (m ≥ 0).
fn integral(f: Factor, m: u32, g: Factor, p: u32, length: f64) -> f64 {
    use Factor::*;
    match (f, g) {
        (Cos, Cos) if m == 0 && p == 0 => length,
        (Sin, Sin) | (Cos, Cos) => {
            if m == p {
                length / 2.0
            } else {
                0.0
            }
        }
        (Sin, Cos) | (Cos, Sin) => {
            // ∫ sin(mπx/L) cos(pπx/L) dx = L m (1 − (−1)^{m+p}) / (π (m² − p²)), 0 for m = p.
            let (s, c) = if f == Sin { (m, p) } else { (p, m) };
            if (s + c) % 2 == 0 {
                0.0
            } else {
                let (s, c) = (s as f64, c as f64);
                2.0 * length * s / (PI * (s * s - c * c))
            }
        }
    }
}

/// One term of a strain component: coefficient × f_m(x) g_n(y) acting on one degree of freedom
/// (the W coefficients first, then those of ψx, then those of ψy).
#[derive(Debug, Clone, Copy)]
struct Term {
    dof: usize,
    coefficient: f64,
    fx: Factor,
    m: u32,
    fy: Factor,
    n: u32,
}

/// The terms of one strain component (all of the same factors fx, fy) grouped by where their
/// integrals with another term can be non-zero: ∫ f_m g_p is zero unless m = p for like factors
/// (sin·sin, cos·cos) and unless m + p is odd for unlike ones ([`integral`]).
struct TermIndex {
    fx: Factor,
    fy: Factor,
    /// Term positions by m, by n, and by the parities of (m, n), each in order.
    by_m: Vec<Vec<usize>>,
    by_n: Vec<Vec<usize>>,
    by_parity: [Vec<usize>; 4],
}

impl TermIndex {
    fn new(terms: &[Term]) -> TermIndex {
        let top_m = terms.iter().map(|t| t.m).max().unwrap_or(0) as usize;
        let top_n = terms.iter().map(|t| t.n).max().unwrap_or(0) as usize;
        let mut index = TermIndex {
            fx: terms.first().map_or(Factor::Sin, |t| t.fx),
            fy: terms.first().map_or(Factor::Sin, |t| t.fy),
            by_m: vec![Vec::new(); top_m + 1],
            by_n: vec![Vec::new(); top_n + 1],
            by_parity: Default::default(),
        };
        for (at, t) in terms.iter().enumerate() {
            assert!(
                t.fx == index.fx && t.fy == index.fy,
                "a strain component's terms share their factors"
            );
            index.by_m[t.m as usize].push(at);
            index.by_n[t.n as usize].push(at);
            index.by_parity[(t.m % 2 * 2 + t.n % 2) as usize].push(at);
        }
        index
    }

    /// The terms whose integrals with `t` may be non-zero (a superset: like factors in x narrow
    /// to one m, else like factors in y to one n, else unlike factors in both to one parity
    /// class).
    fn partners(&self, t: &Term) -> &[usize] {
        if t.fx == self.fx {
            self.by_m.get(t.m as usize).map_or(&[], |v| v.as_slice())
        } else if t.fy == self.fy {
            self.by_n.get(t.n as usize).map_or(&[], |v| v.as_slice())
        } else {
            &self.by_parity[((1 - t.m % 2) * 2 + (1 - t.n % 2)) as usize]
        }
    }
}

/// The Ritz model: the basis and the assembled stiffness.
pub struct RitzPlate {
    /// (m, n) of each w term, in order.
    pub modes: Vec<Mode>,
    /// The in-air modes, sorted by frequency (decomposed once, at construction).
    in_air: Vec<RitzMode>,
    /// The independent problems solved: 2 when the half-turn classes decouple, else 1.
    classes: usize,
}

/// One Ritz wet-free (in-air) mode.
#[derive(Debug, Clone, PartialEq)]
pub struct RitzMode {
    pub frequency_hz: f64,
    /// The w term with the largest share of the eigenvector.
    pub dominant: Mode,
    pub participation: f64,
}

impl RitzPlate {
    /// The plate a × b with section `s` and areal mass ms, on the series m, n = 1 … `terms`.
    pub fn new(
        s: &SectionStiffness,
        length_x_m: f64,
        length_y_m: f64,
        areal_mass_kg_per_m2: f64,
        terms: u32,
    ) -> RitzPlate {
        Self::build(s, length_x_m, length_y_m, areal_mass_kg_per_m2, terms, true)
    }

    /// [`RitzPlate::new`], split into the two half-turn classes when `split` and the stiffness
    /// allows it.
    fn build(
        s: &SectionStiffness,
        length_x_m: f64,
        length_y_m: f64,
        areal_mass_kg_per_m2: f64,
        terms: u32,
        split: bool,
    ) -> RitzPlate {
        let modes: Vec<Mode> = (1..=terms)
            .flat_map(|m| (1..=terms).map(move |n| Mode { m, n }))
            .collect();
        // The rotations' series also take the constant cosine (index 0): ψx = f(y) and
        // ψy = g(x) are admissible (only the rotation along an edge is held), and D16, D26
        // couple them in.
        let x_terms: Vec<Mode> = (0..=terms)
            .flat_map(|m| (1..=terms).map(move |n| Mode { m, n }))
            .collect();
        let y_terms: Vec<Mode> = (1..=terms)
            .flat_map(|m| (0..=terms).map(move |n| Mode { m, n }))
            .collect();
        let count = modes.len();
        let rotations = x_terms.len() + y_terms.len();
        let (a, b) = (length_x_m, length_y_m);
        // The five strain components as sums of terms.
        use Factor::*;
        let mut kx = Vec::new();
        let mut ky = Vec::new();
        let mut kxy = Vec::new();
        let mut gxz = Vec::new();
        let mut gyz = Vec::new();
        let term = |dof, coefficient, fx, m, fy, n| Term {
            dof,
            coefficient,
            fx,
            m,
            fy,
            n,
        };
        for (k, md) in modes.iter().enumerate() {
            let (m, n) = (md.m, md.n);
            gxz.push(term(k, m as f64 * PI / a, Cos, m, Sin, n));
            gyz.push(term(k, n as f64 * PI / b, Sin, m, Cos, n));
        }
        for (k, md) in x_terms.iter().enumerate() {
            let (m, n) = (md.m, md.n);
            let dof = count + k;
            if m > 0 {
                kx.push(term(dof, -(m as f64) * PI / a, Sin, m, Sin, n));
            }
            kxy.push(term(dof, n as f64 * PI / b, Cos, m, Cos, n));
            gxz.push(term(dof, 1.0, Cos, m, Sin, n));
        }
        for (k, md) in y_terms.iter().enumerate() {
            let (m, n) = (md.m, md.n);
            let dof = count + x_terms.len() + k;
            if n > 0 {
                ky.push(term(dof, -(n as f64) * PI / b, Sin, m, Sin, n));
            }
            kxy.push(term(dof, m as f64 * PI / a, Cos, m, Cos, n));
            gyz.push(term(dof, 1.0, Sin, m, Cos, n));
        }
        let components = [&kx, &ky, &kxy, &gxz, &gyz];
        // The constitutive matrix over (κx, κy, κxy, γxz, γyz).
        let c = [
            [s.d11_n_m, s.d12_n_m, s.d16_n_m, 0.0, 0.0],
            [s.d12_n_m, s.d22_n_m, s.d26_n_m, 0.0, 0.0],
            [s.d16_n_m, s.d26_n_m, s.d66_n_m, 0.0, 0.0],
            [0.0, 0.0, 0.0, s.a55_n_per_m, 0.0],
            [0.0, 0.0, 0.0, 0.0, s.a44_n_per_m],
        ];
        let indexes: Vec<TermIndex> = components.iter().map(|c| TermIndex::new(c)).collect();
        let mut k = DMatrix::<f64>::zeros(count + rotations, count + rotations);
        for (i, ci) in components.iter().enumerate() {
            for (j, cj) in components.iter().enumerate() {
                if c[i][j] == 0.0 {
                    continue;
                }
                for ti in ci.iter() {
                    // Only the terms of cj whose two integrals with ti can be non-zero, in
                    // their order (the same sum, term for term).
                    for &at in indexes[j].partners(ti) {
                        let tj = &cj[at];
                        let ix = integral(ti.fx, ti.m, tj.fx, tj.m, a);
                        if ix == 0.0 {
                            continue;
                        }
                        let iy = integral(ti.fy, ti.n, tj.fy, tj.n, b);
                        if iy == 0.0 {
                            continue;
                        }
                        k[(ti.dof, tj.dof)] += c[i][j] * ti.coefficient * tj.coefficient * ix * iy;
                    }
                }
            }
        }
        // Under the half-turn (x, y) → (a − x, b − y) every term of w, ψx and ψy is even or odd
        // with (−1)^(m+n) (ψ, a rotation, flips sign with the turn, and its cosine factor with
        // it), and the bending–twisting couplings are invariant: the stiffness does not couple
        // the two classes, so each is condensed and solved on its own (a quarter of the work of
        // the whole). Checked on the assembled matrix: any coupling entry that is not exactly
        // zero and the problem is solved whole.
        let parity: Vec<u32> = modes
            .iter()
            .chain(&x_terms)
            .chain(&y_terms)
            .map(|md| (md.m + md.n) % 2)
            .collect();
        let decoupled = split
            && (0..parity.len())
                .all(|i| (0..parity.len()).all(|j| parity[i] == parity[j] || k[(i, j)] == 0.0));
        let classes: Vec<Vec<usize>> = if decoupled {
            (0..2)
                .map(|c| (0..parity.len()).filter(|&i| parity[i] == c).collect())
                .collect()
        } else {
            vec![(0..parity.len()).collect()]
        };
        let mass = areal_mass_kg_per_m2 * length_x_m * length_y_m / 4.0;
        let mut in_air: Vec<RitzMode> = Vec::with_capacity(count);
        for class in &classes {
            let w: Vec<usize> = class.iter().copied().filter(|&i| i < count).collect();
            let r: Vec<usize> = class.iter().copied().filter(|&i| i >= count).collect();
            let block = |rows: &[usize], cols: &[usize]| {
                DMatrix::from_fn(rows.len(), cols.len(), |i, j| k[(rows[i], cols[j])])
            };
            let (kww, kwr, krr) = (block(&w, &w), block(&w, &r), block(&r, &r));
            // K_wr K_rr⁻¹ K_rw = YᵀY with L Y = K_rw (K_rr = L Lᵀ): one triangular solve and a
            // product.
            let condensed = match krr.cholesky() {
                Some(ch) => {
                    let y = ch
                        .l()
                        .solve_lower_triangular(&kwr.transpose())
                        .expect("a Cholesky factor has a non-zero diagonal");
                    &kww - y.transpose() * &y
                }
                None => DMatrix::from_element(w.len(), w.len(), f64::NAN),
            };
            let condensed = (&condensed + condensed.transpose()) * 0.5;
            let eig = condensed.symmetric_eigen();
            in_air.extend((0..w.len()).map(|j| {
                let v = eig.eigenvectors.column(j);
                let total: f64 = v.iter().map(|x| x * x).sum();
                let (best, share) = v.iter().enumerate().fold((0, 0.0), |acc, (k, x)| {
                    if x * x > acc.1 { (k, x * x) } else { acc }
                });
                RitzMode {
                    frequency_hz: (eig.eigenvalues[j] / mass).max(0.0).sqrt() / (2.0 * PI),
                    dominant: modes[w[best]],
                    participation: share / total,
                }
            }));
        }
        in_air.sort_by(|a, b| a.frequency_hz.total_cmp(&b.frequency_hz));
        RitzPlate {
            modes,
            in_air,
            classes: classes.len(),
        }
    }

    /// How many independent eigenproblems the plate was solved as: 2 when the half-turn
    /// classes decouple (every case of this project), 1 otherwise.
    pub fn independent_problems(&self) -> usize {
        self.classes
    }

    /// The in-air modes, sorted by frequency.
    pub fn modes_in_air(&self) -> &[RitzMode] {
        &self.in_air
    }

    /// The lowest mode dominated by `mode`, if any.
    pub fn mode_dominated_by(&self, mode: Mode) -> Option<RitzMode> {
        self.in_air.iter().find(|r| r.dominant == mode).cloned()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::plate::laminate::Laminate;
    use crate::model::plate::navier::modal_stiffness_n_per_m3;
    use crate::model::readings::TwistCoupling;

    #[test]
    fn the_sine_cosine_integral_matches_quadrature() {
        let l = 0.37;
        for (m, p) in [(1, 2), (2, 1), (3, 4), (1, 3), (5, 2)] {
            let n = 20000;
            let h = l / n as f64;
            let q: f64 = (0..n)
                .map(|i| {
                    let x = (i as f64 + 0.5) * h;
                    (m as f64 * PI * x / l).sin() * (p as f64 * PI * x / l).cos() * h
                })
                .sum();
            crate::assert_abs!(integral(Factor::Sin, m, Factor::Cos, p, l), q, 1e-8);
            crate::assert_abs!(integral(Factor::Cos, p, Factor::Sin, m, l), q, 1e-8);
        }
    }

    /// Without D16, D26 (specially orthotropic) every term decouples and Ritz is Navier.
    #[test]
    fn a_specially_orthotropic_plate_gives_the_navier_frequencies() {
        let mut s = Laminate::isotropic(70e9, 0.33, 0.01).section_stiffness(5.0 / 6.0);
        s.d11_n_m *= 3.0; // orthotropic, still uncoupled
        let (a, b, ms) = (0.3, 0.2, 27.0);
        let ritz = RitzPlate::new(&s, a, b, ms, 6);
        for mode in [
            Mode { m: 1, n: 1 },
            Mode { m: 2, n: 1 },
            Mode { m: 1, n: 3 },
            Mode { m: 4, n: 5 },
        ] {
            let r = ritz.mode_dominated_by(mode).expect("present");
            let navier = (modal_stiffness_n_per_m3(
                &s,
                crate::model::plate::navier::Wavenumbers::of(a, b, mode.m, mode.n),
                TwistCoupling::Reddy,
            ) / ms)
                .sqrt()
                / (2.0 * PI);
            crate::assert_rel!(r.frequency_hz, navier, 1e-10);
            crate::assert_abs!(r.participation, 1.0, 1e-12);
        }
    }

    /// The half-turn classes decouple on a laminate with bending–twisting coupling (the
    /// paper's CFRP stacking), and solving them apart gives the frequencies of the whole
    /// problem.
    #[test]
    fn the_half_turn_classes_decouple_and_give_the_whole_problems_frequencies() {
        let paper = crate::paper::Paper::bundled().unwrap();
        let plate = paper.cfrp_plate(
            crate::paper::THICK_SIDE_M,
            crate::model::readings::CfrpStacking::default(),
        );
        let s = plate.section();
        assert!(s.d16_n_m.abs() > 1e-3 * s.d11_n_m, "a coupled laminate");
        let args = (
            plate.length_x_m,
            plate.length_y_m,
            plate.areal_mass_kg_per_m2(),
        );
        let split = RitzPlate::build(&s, args.0, args.1, args.2, 8, true);
        let whole = RitzPlate::build(&s, args.0, args.1, args.2, 8, false);
        assert_eq!(
            (split.independent_problems(), whole.independent_problems()),
            (2, 1)
        );
        assert_eq!(split.in_air.len(), whole.in_air.len());
        for (a, b) in split.in_air.iter().zip(&whole.in_air).take(20) {
            crate::assert_rel!(a.frequency_hz, b.frequency_hz, 1e-9);
        }
    }

    /// With D16, D26 the coupling lowers the fundamental (a constrained Navier mode is a Ritz
    /// trial function), and the series converges as terms are added.
    #[test]
    fn bending_twisting_coupling_lowers_and_converges() {
        let mut s = Laminate::isotropic(70e9, 0.33, 0.01).section_stiffness(5.0 / 6.0);
        s.d16_n_m = 0.2 * s.d11_n_m;
        s.d26_n_m = 0.2 * s.d22_n_m;
        let (a, b, ms) = (0.3, 0.3, 27.0);
        let fundamental =
            |terms| RitzPlate::new(&s, a, b, ms, terms).modes_in_air()[0].frequency_hz;
        let navier = (modal_stiffness_n_per_m3(
            &s,
            crate::model::plate::navier::Wavenumbers::of(a, b, 1, 1),
            TwistCoupling::Reddy,
        ) / ms)
            .sqrt()
            / (2.0 * PI);
        let (f6, f12, f18) = (fundamental(6), fundamental(12), fundamental(18));
        assert!(f6 < navier, "{f6} vs Navier {navier}");
        assert!(
            f12 <= f6 * (1.0 + 1e-12) && f18 <= f12 * (1.0 + 1e-12),
            "{f6} {f12} {f18}"
        );
        assert!(
            (f12 - f18).abs() < 0.5 * (f6 - f12).abs() + 1e-9 * f18,
            "{f6} {f12} {f18}"
        );
    }
}
