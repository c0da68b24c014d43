//! The warnings of a valid scenario: implausible sizes and the bending–twisting coupling.

use super::*;

impl Scenario {
    /// Warnings about a valid scenario that the user should read: sizes inside the accepted
    /// range but implausible for the model (a length typed in mm), and the plate's
    /// bending–twisting coupling, which the Navier solution neglects.
    pub fn warnings(&self) -> Vec<String> {
        let mut w = self.implausible_sizes();
        if let Some(Structure::Plate { plate, .. }) = &self.structure {
            let s = plate.section();
            for (name, ratio) in [
                ("|D16|/D11", (s.d16_n_m / s.d11_n_m).abs()),
                ("|D26|/D22", (s.d26_n_m / s.d22_n_m).abs()),
            ] {
                if ratio > BENDING_TWISTING_WARNING {
                    w.push(format!(
                        "{}: {name} = {ratio:.3} exceeds {BENDING_TWISTING_WARNING}: the Navier solution (Sec. 2.2) neglects this bending–twisting coupling, so frequencies and deflections carry an error of that order",
                        self.file.display()
                    ));
                }
            }
        }
        for field in &self.unused_by_retarded {
            w.push(format!(
                "{}: {field} is not used with fluid.model = \"retarded\": the exact acoustics {}",
                self.file.display(),
                if *field == "solver.scheme" {
                    "has its own integrator (Newmark's average acceleration with a trapezoidal convolution)"
                } else {
                    "carries the water's inertia itself"
                }
            ));
        }
        if let (FluidModel::Retarded, Some(Structure::Plate { added_mass, .. }), false) =
            (self.fluid_model, &self.structure, self.added_mass_missing)
        {
            w.push(format!(
                "{}: structure.added_mass ({}) is not used with fluid.model = \"retarded\": the exact acoustics carries the water's inertia itself",
                self.file.display(),
                added_mass.label()
            ));
        }
        w
    }

    /// The sizes that pass their ranges but not [`PLAUSIBLE_SIDE_M`], [`PLAUSIBLE_THICKNESS_M`]
    /// or [`PLAUSIBLE_SLENDERNESS`], each warning naming the field, its value in metres and the
    /// unit the file is read in: `length_x = 500.0` meant as mm is a 500 m plate.
    fn implausible_sizes(&self) -> Vec<String> {
        let file = self.file.display();
        let mut w = Vec::new();
        let sides = match &self.structure {
            Some(Structure::Plate { plate, .. }) => Some((plate.length_x_m, plate.length_y_m)),
            _ => self.rigid_size_m,
        };
        if let Some((a, b)) = sides {
            for (field, v) in [("structure.length_x", a), ("structure.length_y", b)] {
                if v > PLAUSIBLE_SIDE_M {
                    w.push(format!(
                        "{file}: {field} = {} m is a side longer than {PLAUSIBLE_SIDE_M} m, beyond any panel this plate model describes; lengths are read in metres (SI), so a value meant in millimetres is 1000 times too large",
                        crate::numfmt::sig(v, 4)
                    ));
                }
            }
        }
        if let Some(Structure::Plate { plate, .. }) = &self.structure {
            let h = plate.thickness_m();
            if h > PLAUSIBLE_THICKNESS_M {
                w.push(format!(
                    "{file}: structure.material thickness = {} m is thicker than {PLAUSIBLE_THICKNESS_M} m; lengths are read in metres (SI), so a value meant in millimetres is 1000 times too large",
                    crate::numfmt::sig(h, 4)
                ));
            }
            let slender = plate.length_x_m.max(plate.length_y_m) / h;
            if slender > PLAUSIBLE_SLENDERNESS {
                w.push(format!(
                    "{file}: the longer side over the thickness is a/h = {} (side {} m, thickness {} m), above {PLAUSIBLE_SLENDERNESS}: a membrane more than a plate, and a sign of mixed units (lengths are read in metres, SI)",
                    crate::numfmt::sig(slender, 4),
                    crate::numfmt::sig(plate.length_x_m.max(plate.length_y_m), 4),
                    crate::numfmt::sig(h, 4)
                ));
            }
        }
        w
    }
}
