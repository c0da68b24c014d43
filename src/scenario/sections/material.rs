//! `[structure.material]`: the isotropic material and the laminate, with their strengths.

use super::*;

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub(in crate::scenario) struct IsotropicMaterial {
    #[allow(dead_code)]
    kind: String,
    youngs_modulus: f64,
    poisson_ratio: f64,
    thickness: f64,
    /// Optional: the yield stress \[Pa\] against which `simulate --stresses` reports the first
    /// yield (von Mises).
    yield_stress: Option<f64>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub(in crate::scenario) struct LaminateMaterial {
    #[allow(dead_code)]
    kind: String,
    e1: f64,
    e2: f64,
    nu12: f64,
    g12: f64,
    g13: f64,
    g23: f64,
    ply_thickness: f64,
    angles_deg: Vec<f64>,
    /// Optional lamina strengths \[Pa\] (positive magnitudes) for the failure index of
    /// `simulate --stresses`: all of xt, xc, yt, yc, s12, or none; s23 for Hashin's matrix
    /// compression.
    xt: Option<f64>,
    xc: Option<f64>,
    yt: Option<f64>,
    yc: Option<f64>,
    s12: Option<f64>,
    s23: Option<f64>,
    /// Optional, with the five: the interlaminar shear strength \[Pa\] of the delamination index.
    interlaminar_shear: Option<f64>,
    /// "max_stress", "tsai_wu" (default), "tsai_hill" or "hashin".
    failure_criterion: Option<String>,
}

impl MaterialSection for IsotropicMaterial {
    fn strength(&self, v: &Validator) -> Result<Strength, InputError> {
        Ok(Strength::Isotropic {
            yield_stress_pa: self
                .yield_stress
                .map(|y| v.within("structure.material.yield_stress", y, YIELD_STRESS_PA))
                .transpose()?,
        })
    }
    fn build(self, v: &Validator) -> Result<Laminate, InputError> {
        let e = v.within(
            "structure.material.youngs_modulus",
            self.youngs_modulus,
            MODULUS_PA,
        )?;
        let nu = v.finite("structure.material.poisson_ratio", self.poisson_ratio)?;
        if !(-1.0 < nu && nu < 0.5) {
            return Err(v.err(
                "structure.material.poisson_ratio",
                nu,
                "a Poisson ratio in (-1, 0.5)",
            ));
        }
        let h = v.within("structure.material.thickness", self.thickness, THICKNESS_M)?;
        Ok(Laminate::isotropic(e, nu, h))
    }
}

impl MaterialSection for LaminateMaterial {
    fn strength(&self, v: &Validator) -> Result<Strength, InputError> {
        use crate::model::stress::failure::{FailureCriterion, LaminaStrengths};
        let criterion = match self.failure_criterion.as_deref() {
            None | Some("tsai_wu") => FailureCriterion::TsaiWu,
            Some("max_stress") => FailureCriterion::MaxStress,
            Some("tsai_hill") => FailureCriterion::TsaiHill,
            Some("hashin") => FailureCriterion::Hashin,
            Some(other) => {
                return Err(v.err(
                    "structure.material.failure_criterion",
                    other,
                    "\"max_stress\", \"tsai_wu\", \"tsai_hill\" or \"hashin\"",
                ));
            }
        };
        let named = [
            ("xt", self.xt),
            ("xc", self.xc),
            ("yt", self.yt),
            ("yc", self.yc),
            ("s12", self.s12),
        ];
        let given = named.iter().filter(|(_, x)| x.is_some()).count();
        if given == 0 {
            if self.s23.is_some()
                || self.interlaminar_shear.is_some()
                || self.failure_criterion.is_some()
            {
                return Err(v.err(
                    "structure.material.xt",
                    "(missing)",
                    "the lamina strengths xt, xc, yt, yc, s12 [Pa] with s23, interlaminar_shear or failure_criterion",
                ));
            }
            return Ok(Strength::Laminate {
                strengths: None,
                criterion,
            });
        }
        let mut values = [0.0; 5];
        for (k, (name, x)) in named.iter().enumerate() {
            let field = format!("structure.material.{name}");
            let x = x.ok_or_else(|| {
                v.err(
                    &field,
                    "(missing)",
                    "a strength [Pa]: xt, xc, yt, yc and s12 are given together",
                )
            })?;
            values[k] = v.within(&field, x, YIELD_STRESS_PA)?;
        }
        let s23 = self
            .s23
            .map(|x| v.within("structure.material.s23", x, YIELD_STRESS_PA))
            .transpose()?;
        if criterion == FailureCriterion::Hashin && s23.is_none() {
            return Err(v.err(
                "structure.material.s23",
                "(missing)",
                "the transverse shear strength [Pa]: failure_criterion = \"hashin\" needs it for matrix compression",
            ));
        }
        Ok(Strength::Laminate {
            strengths: Some(LaminaStrengths {
                xt_pa: values[0],
                xc_pa: values[1],
                yt_pa: values[2],
                yc_pa: values[3],
                s12_pa: values[4],
                s23_pa: s23,
                interlaminar_shear_pa: self
                    .interlaminar_shear
                    .map(|x| v.within("structure.material.interlaminar_shear", x, YIELD_STRESS_PA))
                    .transpose()?,
            }),
            criterion,
        })
    }
    fn build(self, v: &Validator) -> Result<Laminate, InputError> {
        let lamina = Lamina {
            e1_pa: v.within("structure.material.e1", self.e1, MODULUS_PA)?,
            e2_pa: v.within("structure.material.e2", self.e2, MODULUS_PA)?,
            nu12: v.finite("structure.material.nu12", self.nu12)?,
            g12_pa: v.within("structure.material.g12", self.g12, MODULUS_PA)?,
            g13_pa: v.within("structure.material.g13", self.g13, MODULUS_PA)?,
            g23_pa: v.within("structure.material.g23", self.g23, MODULUS_PA)?,
        };
        // Positive-definite lamina compliance: |ν12| < √(E1/E2).
        if lamina.nu12.abs() >= (lamina.e1_pa / lamina.e2_pa).sqrt() {
            return Err(v.err(
                "structure.material.nu12",
                lamina.nu12,
                "|nu12| < sqrt(e1/e2) for a physical lamina",
            ));
        }
        let ply = v.within(
            "structure.material.ply_thickness",
            self.ply_thickness,
            THICKNESS_M,
        )?;
        if self.angles_deg.is_empty() {
            return Err(v.err(
                "structure.material.angles_deg",
                "[]",
                "at least one ply angle",
            ));
        }
        if self.angles_deg.len() > MAX_PLIES {
            return Err(v.err(
                "structure.material.angles_deg",
                format!("[{} plies]", self.angles_deg.len()),
                &format!("at most {MAX_PLIES} plies"),
            ));
        }
        for (i, a) in self.angles_deg.iter().enumerate() {
            v.finite(&format!("structure.material.angles_deg[{i}]"), *a)?;
        }
        let laminate = Laminate {
            lamina,
            ply_thickness_m: ply,
            angles_deg: self.angles_deg,
        };
        v.within(
            "structure.material.ply_thickness",
            laminate.thickness_m(),
            Range {
                reason: "for the whole stack, ply_thickness × plies",
                ..THICKNESS_M
            },
        )?;
        // Sec. 2.2 has no in-plane displacements: the model needs B = 0 (a stack symmetric about
        // the mid-plane). 1e-9 of A·h is far above the rounding of a symmetric stack (1e-16).
        let coupling = laminate.extension_bending_coupling_ratio();
        if coupling > 1e-9 {
            return Err(v.err(
                "structure.material.angles_deg",
                format!("{:?}", laminate.angles_deg),
                &format!(
                    "a stack symmetric about the mid-plane: this one has extension–bending coupling |B|/(|A|·h) = {coupling:.3e}, which the Navier solution of Sec. 2.2 (no in-plane displacements) does not model"
                ),
            ));
        }
        Ok(laminate)
    }
}
