//! Lamina failure criteria for the plane stress of a ply in its own axes (σ1 along the fibres,
//! σ2 across them, τ12), beyond the paper (Sec. 7: "the effect of failure is not considered
//! yet"). Every criterion is returned as a **failure index** that scales linearly with the
//! stress: the reciprocal of the strength ratio R, the factor by which the stress state would
//! have to be multiplied to reach the criterion's surface. A ply fails where the index is 1 or
//! more; for a quadratic criterion the index is 1/R, not the value of the polynomial.
//!
//! - **Maximum stress**: the largest of σ1/Xt (σ1 ≥ 0) or −σ1/Xc, σ2/Yt or −σ2/Yc, |τ12|/S12,
//!   and the mode of that largest ratio.
//! - **Tsai–Wu** (Tsai & Wu 1971): F1 σ1 + F2 σ2 + F11 σ1² + F22 σ2² + F66 τ12² + 2 F12 σ1 σ2 = 1,
//!   F1 = 1/Xt − 1/Xc, F11 = 1/(Xt Xc), F2 = 1/Yt − 1/Yc, F22 = 1/(Yt Yc), F66 = 1/S12², and the
//!   interaction F12 = −½ √(F11 F22) (Tsai & Hahn 1980); interactive, so it names no mode.
//! - **Tsai–Hill** (Azzi & Tsai 1965, after Hill's anisotropic yield function):
//!   (σ1/X)² − σ1 σ2/X² + (σ2/Y)² + (τ12/S12)² = 1 with X = Xt or Xc and Y = Yt or Yc by the
//!   signs of σ1 and σ2 (the form of industrial stress manuals, e.g. the Aérospatiale example
//!   the `stresses` case checks); interactive, so it names no mode.
//! - **Hashin** (Hashin 1980), plane stress: fibre tension (σ1/Xt)² + (τ12/S12)², fibre
//!   compression (σ1/Xc)², matrix tension (σ2/Yt)² + (τ12/S12)², matrix compression
//!   (σ2/(2 S23))² + [(Yc/(2 S23))² − 1] σ2/Yc + (τ12/S12)², each equal to 1 at failure; the
//!   index is the largest mode's, and the mode is named.
//!
//! - **Delamination** (beside any of the three, when the interlaminar shear strength S_il is
//!   given): √(τ13² + τ23²)/S_il of the transverse shear between the plies
//!   ([`interlaminar_index`]), the quadratic delamination criterion of Brewer & Lagace (1988)
//!   with one strength for both shear components and without the peel stress σz, which the
//!   plate theory does not give.
//!
//! Strengths are positive magnitudes \[Pa\] (Xc, Yc of compression too).

/// The strengths of a lamina \[Pa\], all positive.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LaminaStrengths {
    /// Tension and compression along the fibres.
    pub xt_pa: f64,
    pub xc_pa: f64,
    /// Tension and compression across the fibres.
    pub yt_pa: f64,
    pub yc_pa: f64,
    /// In-plane shear.
    pub s12_pa: f64,
    /// Transverse shear, needed by Hashin's matrix-compression mode only.
    pub s23_pa: Option<f64>,
    /// The interlaminar shear strength (e.g. short-beam shear), for the delamination index of
    /// the transverse shear ([`interlaminar_index`]); `None`: no delamination verdict.
    pub interlaminar_shear_pa: Option<f64>,
}

/// The delamination index of the transverse shear (τ13, τ23) \[Pa\] between two plies against
/// the interlaminar shear strength \[Pa\]: √(τ13² + τ23²)/S_il (module doc), ≥ 1 delaminates.
pub fn interlaminar_index(tau_pa: [f64; 2], interlaminar_shear_pa: f64) -> f64 {
    tau_pa[0].hypot(tau_pa[1]) / interlaminar_shear_pa
}

/// The plane stress of a ply in its axes \[Pa\].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PlyStress {
    pub sigma_1_pa: f64,
    pub sigma_2_pa: f64,
    pub tau_12_pa: f64,
}

/// Which criterion ([`failure_index`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum FailureCriterion {
    MaxStress,
    TsaiWu,
    TsaiHill,
    Hashin,
}

impl FailureCriterion {
    /// The criterion's name in messages and legends.
    pub fn name(self) -> &'static str {
        match self {
            FailureCriterion::MaxStress => "maximum stress",
            FailureCriterion::TsaiWu => "Tsai–Wu",
            FailureCriterion::TsaiHill => "Tsai–Hill",
            FailureCriterion::Hashin => "Hashin",
        }
    }
}

/// How a ply fails.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum FailureMode {
    FibreTension,
    FibreCompression,
    MatrixTension,
    MatrixCompression,
    /// In-plane shear (the maximum-stress criterion's own mode).
    Shear,
    /// Delamination by the transverse shear between the plies ([`interlaminar_index`]).
    Delamination,
}

impl FailureMode {
    pub fn label(self) -> &'static str {
        match self {
            FailureMode::FibreTension => "fibre tension",
            FailureMode::FibreCompression => "fibre compression",
            FailureMode::MatrixTension => "matrix tension",
            FailureMode::MatrixCompression => "matrix compression",
            FailureMode::Shear => "in-plane shear",
            FailureMode::Delamination => "delamination (interlaminar shear)",
        }
    }
}

/// A failure index (1/strength ratio: ≥ 1 fails) and the mode, where the criterion names one.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FailureIndex {
    pub index: f64,
    pub mode: Option<FailureMode>,
}

/// Why a criterion cannot be evaluated.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum FailureError {
    #[error("Hashin's matrix-compression mode needs the transverse shear strength s23")]
    MissingS23,
}

/// The index of `criterion` for `stress` in a lamina of `strengths`.
pub fn failure_index(
    criterion: FailureCriterion,
    strengths: &LaminaStrengths,
    stress: &PlyStress,
) -> Result<FailureIndex, FailureError> {
    Ok(PreparedCriterion::new(criterion, strengths)?.index(stress))
}

/// A criterion with its strengths' reciprocals and Tsai–Wu's coefficients computed once, for
/// the many evaluations of a whole-plate stress field ([`crate::model::stress::field`]);
/// [`failure_index`] is one evaluation of it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PreparedCriterion {
    criterion: FailureCriterion,
    /// 1/Xt, 1/Xc, 1/Yt, 1/Yc, 1/S12.
    inv_xt: f64,
    inv_xc: f64,
    inv_yt: f64,
    inv_yc: f64,
    inv_s12: f64,
    /// Tsai–Wu: F1, F2, F11, F22, F66, F12.
    f1: f64,
    f2: f64,
    f11: f64,
    f22: f64,
    f66: f64,
    f12: f64,
    /// Hashin's matrix compression: 1/(2 S23) and [(Yc/(2 S23))² − 1]/Yc (NaN without S23,
    /// refused by [`PreparedCriterion::new`] for Hashin).
    inv_2s23: f64,
    matrix_compression_linear: f64,
}

impl PreparedCriterion {
    pub fn new(
        criterion: FailureCriterion,
        s: &LaminaStrengths,
    ) -> Result<PreparedCriterion, FailureError> {
        if criterion == FailureCriterion::Hashin && s.s23_pa.is_none() {
            return Err(FailureError::MissingS23);
        }
        let s23 = s.s23_pa.unwrap_or(f64::NAN);
        let f11 = 1.0 / (s.xt_pa * s.xc_pa);
        let f22 = 1.0 / (s.yt_pa * s.yc_pa);
        Ok(PreparedCriterion {
            criterion,
            inv_xt: 1.0 / s.xt_pa,
            inv_xc: 1.0 / s.xc_pa,
            inv_yt: 1.0 / s.yt_pa,
            inv_yc: 1.0 / s.yc_pa,
            inv_s12: 1.0 / s.s12_pa,
            f1: 1.0 / s.xt_pa - 1.0 / s.xc_pa,
            f2: 1.0 / s.yt_pa - 1.0 / s.yc_pa,
            f11,
            f22,
            f66: 1.0 / (s.s12_pa * s.s12_pa),
            f12: -0.5 * (f11 * f22).sqrt(),
            inv_2s23: 1.0 / (2.0 * s23),
            matrix_compression_linear: ((s.yc_pa / (2.0 * s23)).powi(2) - 1.0) / s.yc_pa,
        })
    }

    /// The index of the criterion for `stress`.
    pub fn index(&self, stress: &PlyStress) -> FailureIndex {
        match self.criterion {
            FailureCriterion::MaxStress => self.max_stress(stress),
            FailureCriterion::TsaiWu => FailureIndex {
                index: self.tsai_wu(stress),
                mode: None,
            },
            FailureCriterion::TsaiHill => FailureIndex {
                index: self.tsai_hill_sq(stress).sqrt(),
                mode: None,
            },
            FailureCriterion::Hashin => self.hashin(stress),
        }
    }

    /// The index of the criterion for `stress` when it is at least `floor` (≥ 0), else `None`:
    /// the same value as [`PreparedCriterion::index`], with the square root of a quadratic
    /// criterion taken only past the floor (1/R ≥ m ⟺ a + b·m ≥ m² for a R² + b R = 1,
    /// a ≥ 0).
    /// Whether the index is sublinear in the stress, index(σ + τ) ≤ index(σ) + index(τ) and
    /// index(sσ) = s·index(σ) for s ≥ 0: the strength ratio 1/R of a convex safe set holding
    /// the origin (its gauge). Maximum stress (a box) and Tsai–Wu (an ellipsoid: F11, F22 and
    /// F66 positive and F12 = −½√(F11F22) make the quadratic form positive definite) are;
    /// Tsai–Hill, whose strengths follow the stresses' signs, and Hashin, whose modes switch
    /// with them, are not taken as such.
    pub fn is_sublinear(&self) -> bool {
        matches!(
            self.criterion,
            FailureCriterion::MaxStress | FailureCriterion::TsaiWu
        )
    }

    pub fn index_above(&self, stress: &PlyStress, floor: f64) -> Option<FailureIndex> {
        let above = |a: f64, b: f64| floor <= 0.0 || a + b * floor >= floor * floor;
        let (s1, s2, t) = (stress.sigma_1_pa, stress.sigma_2_pa, stress.tau_12_pa);
        let may_exceed = match self.criterion {
            FailureCriterion::MaxStress => true,
            FailureCriterion::TsaiWu => above(
                self.f11 * s1 * s1
                    + self.f22 * s2 * s2
                    + self.f66 * t * t
                    + 2.0 * self.f12 * s1 * s2,
                self.f1 * s1 + self.f2 * s2,
            ),
            FailureCriterion::TsaiHill => above(self.tsai_hill_sq(stress), 0.0),
            FailureCriterion::Hashin => {
                let shear = (t * self.inv_s12).powi(2);
                let fibre = if s1 >= 0.0 {
                    (s1 * self.inv_xt).powi(2) + shear
                } else {
                    (s1 * self.inv_xc).powi(2)
                };
                let matrix = if s2 >= 0.0 {
                    above((s2 * self.inv_yt).powi(2) + shear, 0.0)
                } else {
                    above(
                        (s2 * self.inv_2s23).powi(2) + shear,
                        self.matrix_compression_linear * s2,
                    )
                };
                above(fibre, 0.0) || matrix
            }
        };
        if !may_exceed {
            return None;
        }
        let index = self.index(stress);
        (index.index >= floor).then_some(index)
    }

    fn max_stress(&self, p: &PlyStress) -> FailureIndex {
        let (fibre, fibre_mode) = if p.sigma_1_pa >= 0.0 {
            (p.sigma_1_pa * self.inv_xt, FailureMode::FibreTension)
        } else {
            (-p.sigma_1_pa * self.inv_xc, FailureMode::FibreCompression)
        };
        let (matrix, matrix_mode) = if p.sigma_2_pa >= 0.0 {
            (p.sigma_2_pa * self.inv_yt, FailureMode::MatrixTension)
        } else {
            (-p.sigma_2_pa * self.inv_yc, FailureMode::MatrixCompression)
        };
        let shear = p.tau_12_pa.abs() * self.inv_s12;
        let (index, mode) = [
            (fibre, fibre_mode),
            (matrix, matrix_mode),
            (shear, FailureMode::Shear),
        ]
        .into_iter()
        .fold((0.0, FailureMode::FibreTension), |best, candidate| {
            if candidate.0 > best.0 {
                candidate
            } else {
                best
            }
        });
        FailureIndex {
            index,
            mode: Some(mode),
        }
    }

    fn tsai_wu(&self, p: &PlyStress) -> f64 {
        let (s1, s2, t) = (p.sigma_1_pa, p.sigma_2_pa, p.tau_12_pa);
        let a =
            self.f11 * s1 * s1 + self.f22 * s2 * s2 + self.f66 * t * t + 2.0 * self.f12 * s1 * s2;
        let b = self.f1 * s1 + self.f2 * s2;
        index_of_quadratic(a, b)
    }

    /// Tsai–Hill's left-hand side, the square of its index (homogeneous of degree 2).
    fn tsai_hill_sq(&self, p: &PlyStress) -> f64 {
        let (s1, s2, t) = (p.sigma_1_pa, p.sigma_2_pa, p.tau_12_pa);
        let inv_x = if s1 >= 0.0 { self.inv_xt } else { self.inv_xc };
        let inv_y = if s2 >= 0.0 { self.inv_yt } else { self.inv_yc };
        let (a, b, c) = (s1 * inv_x, s2 * inv_y, t * self.inv_s12);
        a * a - s1 * s2 * inv_x * inv_x + b * b + c * c
    }

    fn hashin(&self, p: &PlyStress) -> FailureIndex {
        let (s1, s2, t) = (p.sigma_1_pa, p.sigma_2_pa, p.tau_12_pa);
        let shear = (t * self.inv_s12).powi(2);
        let (fibre, fibre_mode) = if s1 >= 0.0 {
            (
                index_of_quadratic((s1 * self.inv_xt).powi(2) + shear, 0.0),
                FailureMode::FibreTension,
            )
        } else {
            (
                index_of_quadratic((s1 * self.inv_xc).powi(2), 0.0),
                FailureMode::FibreCompression,
            )
        };
        let (matrix, matrix_mode) = if s2 >= 0.0 {
            (
                index_of_quadratic((s2 * self.inv_yt).powi(2) + shear, 0.0),
                FailureMode::MatrixTension,
            )
        } else {
            let a = (s2 * self.inv_2s23).powi(2) + shear;
            let b = self.matrix_compression_linear * s2;
            (index_of_quadratic(a, b), FailureMode::MatrixCompression)
        };
        if fibre >= matrix {
            FailureIndex {
                index: fibre,
                mode: Some(fibre_mode),
            }
        } else {
            FailureIndex {
                index: matrix,
                mode: Some(matrix_mode),
            }
        }
    }
}

/// 1/R for a criterion a R² + b R = 1 along the ray R·σ (a ≥ 0): the positive root's reciprocal.
fn index_of_quadratic(a: f64, b: f64) -> f64 {
    if a <= 0.0 {
        // Linear along the ray: b R = 1.
        return b.max(0.0);
    }
    // R = (−b + √(b² + 4a)) / (2a), so 1/R = (b + √(b² + 4a)) / 2.
    (b + (b * b + 4.0 * a).sqrt()) / 2.0
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A carbon/epoxy-like set of strengths (round numbers for hand calculations).
    const S: LaminaStrengths = LaminaStrengths {
        xt_pa: 1500e6,
        xc_pa: 1000e6,
        yt_pa: 50e6,
        yc_pa: 200e6,
        s12_pa: 100e6,
        s23_pa: Some(60e6),
        interlaminar_shear_pa: None,
    };

    fn stress(s1: f64, s2: f64, t: f64) -> PlyStress {
        PlyStress {
            sigma_1_pa: s1,
            sigma_2_pa: s2,
            tau_12_pa: t,
        }
    }

    const ALL: [FailureCriterion; 4] = [
        FailureCriterion::MaxStress,
        FailureCriterion::TsaiWu,
        FailureCriterion::TsaiHill,
        FailureCriterion::Hashin,
    ];

    /// On every uniaxial strength and on pure shear, every criterion is exactly at failure,
    /// and half the stress gives half the index (the index is 1/strength ratio).
    #[test]
    fn each_criterion_fails_at_each_strength_by_hand() {
        let states = [
            (stress(S.xt_pa, 0.0, 0.0), FailureMode::FibreTension),
            (stress(-S.xc_pa, 0.0, 0.0), FailureMode::FibreCompression),
            (stress(0.0, S.yt_pa, 0.0), FailureMode::MatrixTension),
            (stress(0.0, 0.0, S.s12_pa), FailureMode::Shear),
        ];
        for criterion in ALL {
            for (state, mode) in states {
                let at = failure_index(criterion, &S, &state).unwrap();
                assert!(
                    (at.index - 1.0).abs() < 1e-12,
                    "{criterion:?} {state:?}: {at:?}"
                );
                let half = stress(
                    state.sigma_1_pa / 2.0,
                    state.sigma_2_pa / 2.0,
                    state.tau_12_pa / 2.0,
                );
                let half = failure_index(criterion, &S, &half).unwrap();
                assert!(
                    (half.index - 0.5).abs() < 1e-12,
                    "{criterion:?} {state:?}: {half:?}"
                );
                match criterion {
                    FailureCriterion::MaxStress => assert_eq!(at.mode, Some(mode)),
                    FailureCriterion::TsaiWu | FailureCriterion::TsaiHill => {
                        assert_eq!(at.mode, None)
                    }
                    // Hashin's shear enters the fibre- and matrix-tension modes alike.
                    FailureCriterion::Hashin if mode != FailureMode::Shear => {
                        assert_eq!(at.mode, Some(mode))
                    }
                    FailureCriterion::Hashin => {}
                }
            }
        }
        // Matrix compression at −Yc: Hashin's mode with s23 is exactly at failure too
        // ((Yc/2S23)² − [(Yc/2S23)² − 1] = 1), and the other two criteria as well.
        for criterion in ALL {
            let at = failure_index(criterion, &S, &stress(0.0, -S.yc_pa, 0.0)).unwrap();
            assert!((at.index - 1.0).abs() < 1e-12, "{criterion:?}: {at:?}");
        }
    }

    /// Hand calculations off the axes. Maximum stress: the larger ratio, 0.6 of Yt against
    /// 0.3 of S12. Tsai–Wu at σ2 = 30 MPa, τ12 = 30 MPa: a = 30²/(50·200) + 30²/100² = 0.18,
    /// b = (1/50 − 1/200)·30 = 0.45, so 1/R = (0.45 + √(0.45² + 0.72))/2 = 0.70523.
    /// Hashin matrix tension there: √((30/50)² + (30/100)²) = √0.45 = 0.67082.
    #[test]
    fn combined_stress_by_hand() {
        let st = stress(0.0, 30e6, 30e6);
        let max = failure_index(FailureCriterion::MaxStress, &S, &st).unwrap();
        assert!((max.index - 0.6).abs() < 1e-12 && max.mode == Some(FailureMode::MatrixTension));
        let tw = failure_index(FailureCriterion::TsaiWu, &S, &st).unwrap();
        let by_hand = (0.45 + (0.45f64 * 0.45 + 4.0 * 0.18).sqrt()) / 2.0;
        assert!(
            (tw.index - by_hand).abs() < 1e-12,
            "{} vs {by_hand}",
            tw.index
        );
        assert!((by_hand - 0.70523).abs() < 1e-5);
        let h = failure_index(FailureCriterion::Hashin, &S, &st).unwrap();
        assert!((h.index - 0.45f64.sqrt()).abs() < 1e-12, "{h:?}");
        // Tsai–Hill there: √((30/50)² + (30/100)²), no σ1; with σ1 = 300 MPa beside σ2 =
        // −20 MPa: √(0.2² + 300·20/1500² + (20/200)² + 0) = √0.052667 = 0.229492 (X = Xt,
        // Y = Yc by the signs).
        let th = failure_index(FailureCriterion::TsaiHill, &S, &st).unwrap();
        assert!((th.index - 0.45f64.sqrt()).abs() < 1e-12, "{th:?}");
        let mixed = failure_index(FailureCriterion::TsaiHill, &S, &stress(300e6, -20e6, 0.0))
            .unwrap()
            .index;
        let by_hand = (0.04f64 + 6000.0 / 2.25e6 + 0.01).sqrt();
        assert!((mixed - by_hand).abs() < 1e-12, "{mixed} vs {by_hand}");
        assert!((by_hand - 0.229492).abs() < 1e-6);
        assert_eq!(h.mode, Some(FailureMode::MatrixTension));
        // Without s23, Hashin cannot judge matrix compression, and says so.
        let no_s23 = LaminaStrengths { s23_pa: None, ..S };
        assert_eq!(
            failure_index(FailureCriterion::Hashin, &no_s23, &stress(0.0, -1e6, 0.0)),
            Err(FailureError::MissingS23)
        );
    }

    /// The index scales with the stress for every criterion (what makes it a ratio), on a
    /// mixed state.
    #[test]
    fn the_index_is_linear_in_the_stress() {
        let st = stress(-300e6, 20e6, -40e6);
        for criterion in ALL {
            let one = failure_index(criterion, &S, &st).unwrap().index;
            let scaled = stress(3.0 * st.sigma_1_pa, 3.0 * st.sigma_2_pa, 3.0 * st.tau_12_pa);
            let three = failure_index(criterion, &S, &scaled).unwrap().index;
            assert!(
                (three - 3.0 * one).abs() < 1e-12 * three,
                "{criterion:?}: {one} {three}"
            );
        }
    }
}
