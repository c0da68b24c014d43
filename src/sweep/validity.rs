//! Why a sweep point is outside the model's validity: each bound it fails, and its
//! `invalid_reason` cell.

use crate::model::plate::{MIN_DECAY_OVER_T0, SMALL_DEFLECTION_LIMIT};

/// Why a point is outside the model's validity: each bound it fails.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct InvalidReason {
    /// w_max/h > [`SMALL_DEFLECTION_LIMIT`] (Sec. 5.1), or in large deflection the slope above
    /// the moderate-rotation bound.
    pub deflection: bool,
    /// τ/T0 < [`MIN_DECAY_OVER_T0`] for a point DAA1 answers (Sec. 5.2.2, Fig. 10: there
    /// cavitation, which the plate model does not carry, starts to matter).
    pub cavitation: bool,
    /// τ/T0 ≥ [`crate::model::two_step::TWO_STEP_MAX_DECAY_OVER_T0`] for a point the two-step
    /// answers (`approach = "two_step"`): outside the region where the paper finds it close to
    /// the numerical model with cavitation (Sec. 5.2.2). Neither bound applies in the band
    /// between the regions, where both models run.
    pub two_step_range: bool,
    /// The standoff is too close for a plane wave over the plate
    /// ([`crate::model::load::far_field::FarField::near_field`]; Sec. 2).
    pub near_field: bool,
    /// The standoff is closer than the similitude bound of Eq. (2)
    /// ([`crate::model::load::far_field::FarField::outside_similitude`]).
    pub similitude: bool,
}

impl InvalidReason {
    /// The reason from the two validity bounds of the linear model (None: valid).
    pub fn of(w_max_over_h: f64, tau_over_t0: f64) -> Option<InvalidReason> {
        InvalidReason::of_bounds(
            w_max_over_h > SMALL_DEFLECTION_LIMIT,
            tau_over_t0 < MIN_DECAY_OVER_T0,
        )
    }

    /// The reason from whether the deflection bound (w_max/h for the linear model, the slope
    /// for large deflection) and the cavitation bound fail.
    pub fn of_bounds(deflection_fails: bool, cavitation_fails: bool) -> Option<InvalidReason> {
        InvalidReason {
            deflection: deflection_fails,
            cavitation: cavitation_fails,
            ..InvalidReason::default()
        }
        .some()
    }

    /// The reason of a point answered by the model of `region` (Sec. 5.2.2): the deflection
    /// bound, and τ/T0 outside that model's region (DAA1's `cavitation`, the two-step's
    /// `two_step_range`; neither in the band).
    pub fn of_answer(
        deflection_fails: bool,
        region: crate::model::two_step::Region,
        tau_over_t0: f64,
    ) -> Option<InvalidReason> {
        use crate::model::two_step::Region;
        let outside = !region.holds(tau_over_t0);
        InvalidReason {
            deflection: deflection_fails,
            cavitation: outside && region == Region::Daa1,
            two_step_range: outside && region == Region::TwoStep,
            ..InvalidReason::default()
        }
        .some()
    }

    /// The reason with the far-field bounds of `far` added.
    pub fn with_far_field(
        reason: Option<InvalidReason>,
        far: &crate::model::load::far_field::FarField,
    ) -> Option<InvalidReason> {
        InvalidReason {
            near_field: far.near_field(),
            similitude: far.outside_similitude(),
            ..reason.unwrap_or_default()
        }
        .some()
    }

    /// `Some(self)` when a bound fails.
    fn some(self) -> Option<InvalidReason> {
        (self.deflection
            || self.cavitation
            || self.two_step_range
            || self.near_field
            || self.similitude)
            .then_some(self)
    }

    /// The `invalid_reason` cell of `sweep.csv`: the bounds failed, joined by "+", in the order
    /// deflection ("large_deflection", or "large_rotation" for `large_rotation`), "cavitation",
    /// "two_step_range", "near_field", "similitude_range".
    pub fn label(self, large_rotation: bool) -> String {
        [
            (
                self.deflection,
                if large_rotation {
                    "large_rotation"
                } else {
                    "large_deflection"
                },
            ),
            (self.cavitation, "cavitation"),
            (self.two_step_range, "two_step_range"),
            (self.near_field, "near_field"),
            (self.similitude, "similitude_range"),
        ]
        .iter()
        .filter(|(fails, _)| *fails)
        .map(|(_, name)| *name)
        .collect::<Vec<_>>()
        .join("+")
    }

    pub fn large_deflection(self) -> bool {
        self.deflection
    }

    pub fn cavitation(self) -> bool {
        self.cavitation
    }

    /// τ/T0 outside the answering model's region: DAA1's (`cavitation`) or the two-step's.
    pub fn outside_region(self) -> bool {
        self.cavitation || self.two_step_range
    }

    /// Either far-field bound (the load is not the model's plane wave of Eq. (2)).
    pub fn far_field(self) -> bool {
        self.near_field || self.similitude
    }
}
