//! `[structure]`: the spring-supported rigid plate and the FSDT plate of either material.

use super::*;

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub(in crate::scenario) struct RigidSection {
    #[allow(dead_code)]
    kind: String,
    areal_mass: f64,
    areal_stiffness: f64,
    added_mass: f64,
    baffle: Option<bool>,
    length_x: Option<f64>,
    length_y: Option<f64>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct PlateSection<M> {
    #[allow(dead_code)]
    kind: String,
    length_x: f64,
    length_y: f64,
    density: f64,
    modes: i64,
    /// Optional: `modes` lists every added-mass model and the exact acoustics has its own; the
    /// DAA1 runs refuse its absence ([`super::Scenario::simulation`]).
    added_mass: Option<String>,
    shear_correction: Option<f64>,
    rotary_inertia: Option<bool>,
    /// Optional: the modal viscous damping ratio ζ of the structure (default 0, the paper's
    /// undamped plate).
    damping_ratio: Option<f64>,
    baffle: Option<bool>,
    /// Optional: the von Kármán membrane (default false, the paper's linear model).
    large_deflection: Option<bool>,
    /// "immovable" or "movable": required with `large_deflection = true`, refused without it.
    inplane_edges: Option<String>,
    material: M,
}

impl StructureSection for RigidSection {
    fn baffle(&self) -> bool {
        self.baffle.unwrap_or(false)
    }
    fn rigid_size(&self, v: &Validator) -> Result<Option<(f64, f64)>, InputError> {
        match (self.length_x, self.length_y) {
            (None, None) => Ok(None),
            (Some(x), Some(y)) => Ok(Some((
                v.within("structure.length_x", x, LENGTH_M)?,
                v.within("structure.length_y", y, LENGTH_M)?,
            ))),
            (x, _) => Err(v.err(
                if x.is_some() {
                    "structure.length_y"
                } else {
                    "structure.length_x"
                },
                "(missing)",
                "both structure.length_x and structure.length_y, or neither",
            )),
        }
    }
    fn build(self, v: &Validator) -> Result<Structure, InputError> {
        Ok(Structure::Rigid(RigidPlate {
            areal_mass_kg_per_m2: v.within(
                "structure.areal_mass",
                self.areal_mass,
                AREAL_MASS_KG_PER_M2,
            )?,
            areal_stiffness_n_per_m3: v.within(
                "structure.areal_stiffness",
                self.areal_stiffness,
                AREAL_STIFFNESS_N_PER_M3,
            )?,
            added_mass_kg_per_m2: v.within(
                "structure.added_mass",
                self.added_mass,
                ADDED_MASS_KG_PER_M2,
            )?,
        }))
    }
}

impl<M: MaterialSection> StructureSection for PlateSection<M> {
    fn baffle(&self) -> bool {
        self.baffle.unwrap_or(false)
    }
    fn states_added_mass(&self) -> bool {
        self.added_mass.is_some()
    }
    fn strength(&self, v: &Validator) -> Result<Option<Strength>, InputError> {
        self.material.strength(v).map(Some)
    }
    fn large_deflection(&self, v: &Validator) -> Result<Option<InplaneEdges>, InputError> {
        const EDGES: &str = "\"immovable\" (the normal in-plane displacement zero on every edge) or \"movable\" (straight edges, zero mean edge force)";
        match (self.large_deflection.unwrap_or(false), self.inplane_edges.as_deref()) {
            (false, None) => Ok(None),
            (false, Some(edges)) => Err(v.err(
                "structure.inplane_edges",
                edges,
                "no value without structure.large_deflection = true (the linear model has no in-plane displacements)",
            )),
            (true, None) => Err(v.err(
                "structure.inplane_edges",
                "(missing)",
                &format!("{EDGES}: required with structure.large_deflection = true"),
            )),
            (true, Some("immovable")) => Ok(Some(InplaneEdges::Immovable)),
            (true, Some("movable")) => Ok(Some(InplaneEdges::Movable)),
            (true, Some(other)) => Err(v.err("structure.inplane_edges", other, EDGES)),
        }
    }
    fn build(self, v: &Validator) -> Result<Structure, InputError> {
        let length_x_m = v.within("structure.length_x", self.length_x, LENGTH_M)?;
        let length_y_m = v.within("structure.length_y", self.length_y, LENGTH_M)?;
        let density_kg_per_m3 =
            v.within("structure.density", self.density, SOLID_DENSITY_KG_PER_M3)?;
        let ratio = length_x_m.min(length_y_m) / length_x_m.max(length_y_m);
        if ratio < MIN_ASPECT_RATIO {
            return Err(v.err(
                "structure.length_y",
                length_y_m,
                &format!(
                    "an aspect ratio within 1:{} of length_x = {length_x_m} (short/long = {ratio:.4} is outside the range of Greenspon's aspect correction f(a/b), Eq. (26))",
                    1.0 / MIN_ASPECT_RATIO
                ),
            ));
        }
        let modes = self.modes;
        if !(1..=MAX_MODES_PER_DIRECTION).contains(&modes) {
            return Err(v.err(
                "structure.modes",
                modes,
                &format!(
                    "an integer from 1 to {MAX_MODES_PER_DIRECTION} (odd modes per direction)"
                ),
            ));
        }
        // Absent, the model is never used: the runs that need it refuse the scenario
        // ([`super::Scenario::simulation`]); `modes` lists every model.
        let added_mass = match self.added_mass.as_deref().unwrap_or("greenspon") {
            "greenspon" => AddedMassModel::Greenspon,
            "improved" => AddedMassModel::PAPER_IMPROVED,
            "rayleigh" => AddedMassModel::Rayleigh,
            "rayleigh_coupled" => AddedMassModel::RayleighCoupled,
            other => {
                return Err(v.err(
                    "structure.added_mass",
                    other,
                    "\"greenspon\", \"improved\", \"rayleigh\" or \"rayleigh_coupled\"",
                ));
            }
        };
        let shear_correction = v.positive(
            "structure.shear_correction",
            self.shear_correction.unwrap_or(5.0 / 6.0),
        )?;
        if shear_correction > 1.0 {
            return Err(v.err(
                "structure.shear_correction",
                shear_correction,
                "a factor in (0, 1]",
            ));
        }
        let laminate = self.material.build(v)?;
        let h = laminate.thickness_m();
        if h > length_x_m.min(length_y_m) {
            return Err(v.err(
                "structure.material",
                format!("thickness {h} m"),
                &format!(
                    "a plate no thicker than its short side ({} m): a/h ≥ 1",
                    length_x_m.min(length_y_m)
                ),
            ));
        }
        Ok(Structure::Plate {
            plate: Plate::new(
                length_x_m,
                length_y_m,
                density_kg_per_m3,
                laminate,
                shear_correction,
            )
            .with_rotary_inertia(self.rotary_inertia.unwrap_or(false))
            .with_structural_damping(
                self.damping_ratio
                    .map(|z| v.within("structure.damping_ratio", z, DAMPING_RATIO))
                    .transpose()?
                    .unwrap_or(0.0),
            ),
            modes_per_direction: modes as u32,
            added_mass,
        })
    }
}
