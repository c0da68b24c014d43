//! The run plan: which integrator steps a run, and how, decided here on the scheme side from the
//! system and the solver's settings, and the one place that refuses a run no integrator of the
//! chosen scheme carries ([`check`]: each [`Integrator`] declares what it [`Carries`]).
//! [`crate::simulate`] follows the plan. Every step coefficient of the plan is checked finite
//! when it is made.

use super::blocked::Blocked;
use super::exact::Exact;
use super::{Scheme, Stepper};
use crate::model::daa1::{ModalSystem, NonFinite};

/// The integrators a plan chooses from, by the scheme and the system's layout (the membrane of
/// large deflection is carried around any exact one, [`super::exact_membrane`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Integrator {
    /// The paper's NSFD, Eqs. (15)–(16), (25a)–(25d), per mode.
    Nsfd,
    /// Classical RK4, per mode.
    Rk4,
    /// The exact per-mode propagator (W, V, p), [`super::exact`].
    Exact,
    /// The exact per-mode propagator with the rotations as states, [`super::exact_rotary`].
    ExactRotary,
    /// The exact integrator of the fluid-coupled system, [`super::exact_coupled`], with or
    /// without the rotations.
    ExactCoupled { rotary: bool },
}

/// What an integrator carries of a system.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Carries {
    /// The full exact added-mass matrix (`added_mass = "rayleigh_coupled"`).
    pub fluid_coupling: bool,
    /// The rotations' inertia (`rotary_inertia = true`).
    pub rotary_inertia: bool,
    /// The von Kármán membrane (`large_deflection = true`).
    pub membrane: bool,
    /// Structural damping 2ζω·Ẇ (`damping_ratio > 0`).
    pub damping: bool,
    /// A start in motion, V(0) ≠ 0 (`solver.approach = "two_step"`, whose stage II starts
    /// from the Taylor velocity): the NSFD and RK4 steppers start from the Sec. 2.1 state at
    /// rest (their lagged acceleration assumes it).
    pub initial_motion: bool,
}

/// What of a system the plan's decisions depend on: known from a built [`ModalSystem`]
/// ([`Layout::of`]) or, before one is built, from its inputs (`sweep`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct Layout {
    pub fluid_coupled: bool,
    pub rotary: bool,
    pub membrane: bool,
    pub damped: bool,
}

impl Layout {
    pub fn of(system: &ModalSystem) -> Layout {
        Layout {
            fluid_coupled: system.fluid_coupling.is_some(),
            rotary: system.rotary.is_some(),
            membrane: system.membrane.is_some(),
            damped: system.structurally_damped(),
        }
    }
}

impl Integrator {
    /// The integrator `scheme` steps a system of `layout` with.
    pub fn of(scheme: Scheme, layout: Layout) -> Integrator {
        match (scheme, layout.fluid_coupled, layout.rotary) {
            (Scheme::Nsfd, ..) => Integrator::Nsfd,
            (Scheme::Rk4, ..) => Integrator::Rk4,
            (Scheme::Exact, true, rotary) => Integrator::ExactCoupled { rotary },
            (Scheme::Exact, false, true) => Integrator::ExactRotary,
            (Scheme::Exact, false, false) => Integrator::Exact,
        }
    }

    /// What it carries. The per-mode exact matrix holds the damping term (−2ζω in the V row,
    /// ρc·2ζω in the p row, [`super::exact::augmented_matrix`]), and so does the coupled matrix
    /// built from it; the rotary matrix has none.
    pub fn carries(self) -> Carries {
        let exact = |fluid_coupling, rotary_inertia, damping, initial_motion| Carries {
            fluid_coupling,
            rotary_inertia,
            membrane: true,
            damping,
            initial_motion,
        };
        match self {
            Integrator::Nsfd | Integrator::Rk4 => Carries {
                fluid_coupling: false,
                rotary_inertia: false,
                membrane: false,
                damping: false,
                initial_motion: false,
            },
            Integrator::Exact => exact(false, false, true, true),
            Integrator::ExactRotary => exact(false, true, false, false),
            Integrator::ExactCoupled { rotary } => exact(true, true, !rotary, false),
        }
    }

    /// Its name in a refusal.
    fn name(self) -> &'static str {
        match self {
            Integrator::Nsfd => "the paper's NSFD",
            Integrator::Rk4 => "RK4",
            Integrator::Exact => "the per-mode exact integrator",
            Integrator::ExactRotary => "the rotary-inertia integrator",
            Integrator::ExactCoupled { .. } => "the fluid-coupled integrator",
        }
    }

    /// Why it has no damping term, for the refusal.
    fn without_damping(self) -> &'static str {
        match self {
            Integrator::Nsfd => "the paper's NSFD steps the undamped modal equation",
            Integrator::Rk4 => "RK4 here steps the undamped modal equation",
            Integrator::ExactRotary | Integrator::ExactCoupled { rotary: true } => {
                "the rotary-inertia integrator has no damping term"
            }
            Integrator::Exact | Integrator::ExactCoupled { rotary: false } => "",
        }
    }
}

/// A run no integrator of the chosen scheme carries, refused before it starts; each message
/// names the field to change.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum Refusal {
    #[error(
        "cavitation is modelled for the rigid plate only (Sec. 2.1); this system is a plate of {modes} modes"
    )]
    CavitationNeedsRigidPlate { modes: usize },
    #[error(
        "solver.scheme = \"{scheme}\" is not defined for modes coupled through the fluid (structure.added_mass = \"rayleigh_coupled\"): use scheme = \"exact\", or added_mass = \"rayleigh\" (the uncoupled diagonal)"
    )]
    CoupledNeedsExact { scheme: &'static str },
    #[error(
        "solver.scheme = \"{scheme}\" is not defined with structure.rotary_inertia = true: the paper's NSFD (Eqs. (25a)–(25d)) and RK4 here step the one-degree-of-freedom modal equation, and with rotatory inertia each mode has three; use scheme = \"exact\" (the rotations as states), or rotary_inertia = false (the paper's theory)"
    )]
    RotaryNeedsExact { scheme: &'static str },
    #[error(
        "solver.scheme = \"{scheme}\" is not defined with structure.large_deflection = true: the membrane's restoring pressure is integrated by splitting around the exact linear step; use scheme = \"exact\", or large_deflection = false (the paper's linear theory)"
    )]
    LargeDeflectionNeedsExact { scheme: &'static str },
    #[error(
        "solver.approach = \"two_step\" starts its stage II in motion (the Taylor velocity, Appendix C), which {integrator} does not carry: use scheme = \"exact\" without rotary inertia and with the diagonal added mass"
    )]
    InitialMotionNeedsExactPerMode { integrator: &'static str },
    #[error(
        "structure.damping_ratio = {ratio} is not defined with solver.scheme = \"{scheme}\" here: {why}; the damping is integrated by the exact scheme without rotary inertia only, so use scheme = \"exact\" with rotary_inertia = false, or damping_ratio = 0 (the paper's undamped plate)"
    )]
    DampingNeedsExactPerMode {
        ratio: f64,
        scheme: &'static str,
        why: &'static str,
    },
}

/// Input rule, defined once: cavitation (the total pressure clamped at zero, Sec. 2.1) is
/// modelled for the rigid plate only. [`check`] applies it to a built system (rigid: no plate
/// modes); the scenario reader to the file's structure, naming `solver.cavitation`.
pub fn cavitation_modelled(rigid_plate: bool) -> bool {
    rigid_plate
}

/// Whether the integrator `request.scheme` steps `system` with carries everything the run asks
/// (the fluid coupling, the rotations, the membrane, the damping, the cavitation clamp); the
/// first it lacks is refused, naming the field.
pub fn check(system: &ModalSystem, request: &PlanRequest) -> Result<(), Refusal> {
    if request.cavitation && !cavitation_modelled(system.plate_modes.is_empty()) {
        return Err(Refusal::CavitationNeedsRigidPlate {
            modes: system.modes.len(),
        });
    }
    let integrator = Integrator::of(request.scheme, Layout::of(system));
    let carries = integrator.carries();
    let scheme = request.scheme.name();
    if system.fluid_coupling.is_some() && !carries.fluid_coupling {
        return Err(Refusal::CoupledNeedsExact { scheme });
    }
    if system.rotary.is_some() && !carries.rotary_inertia {
        return Err(Refusal::RotaryNeedsExact { scheme });
    }
    if system.membrane.is_some() && !carries.membrane {
        return Err(Refusal::LargeDeflectionNeedsExact { scheme });
    }
    if !system.initial_velocity_m_per_s.is_empty() && !carries.initial_motion {
        return Err(Refusal::InitialMotionNeedsExactPerMode {
            integrator: integrator.name(),
        });
    }
    if system.structurally_damped() && !carries.damping {
        return Err(Refusal::DampingNeedsExactPerMode {
            ratio: system.structural_damping_ratio(),
            scheme,
            why: integrator.without_damping(),
        });
    }
    Ok(())
}

/// Whether a run of `request` on a system of `layout` reads its states at every step, one mode
/// vector at a time (so that the total pressure is seen at every step), rather than on the
/// blocked loops or from output to output (where it is seen at the outputs): [`plan`]'s
/// decision, without building anything.
pub fn every_step_per_mode(layout: Layout, request: &PlanRequest) -> bool {
    layout.membrane || (!request.at_output_interval() && !blocked(layout, request))
}

/// Whether the blocked loops step a run of `request` at every step ([`plan`]).
fn blocked(layout: Layout, request: &PlanRequest) -> bool {
    !layout.membrane
        && !request.extra_probes
        && !request.cavitation
        && !layout.damped
        && matches!(
            Integrator::of(request.scheme, layout),
            Integrator::Nsfd | Integrator::Exact
        )
}

/// What the plan depends on: the solver's settings and whether the run keeps extra probes.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PlanRequest {
    pub scheme: Scheme,
    pub time_step_s: f64,
    /// Outputs every this many steps (at least 1).
    pub output_every: u64,
    /// The cavitation clamp between steps (Sec. 2.1).
    pub cavitation: bool,
    /// Whether the run evaluates weight vectors on W beside the probe at every output.
    pub extra_probes: bool,
    /// Whether the exact scheme may step from output to output when it can.
    pub exact_output_interval: bool,
}

impl PlanRequest {
    /// Whether the run steps from output to output (one e^{M·kΔt} per output, the peak refined
    /// on the Δt grid): the exact scheme without cavitation, outputs sparser than every step.
    pub fn at_output_interval(&self) -> bool {
        self.scheme == Scheme::Exact
            && !self.cavitation
            && self.output_every > 1
            && self.exact_output_interval
    }
}

/// How a run is stepped.
#[derive(Debug, Clone)]
pub enum RunPlan {
    /// Every step on the blocked, vectorized loops (NSFD, or the per-mode exact scheme): no
    /// cavitation clamp, no extra probes, outputs at every `output_every` steps.
    Blocked(Blocked),
    /// The per-mode exact scheme from output to output on the blocked loops: `coarse` steps an
    /// output interval, `fine` re-steps it at Δt where the peak may lie.
    BlockedAtOutputInterval { fine: Exact, coarse: Exact },
    /// Any exact integrator from output to output, one mode vector at a time: `coarse` steps an
    /// output interval, `fine` re-steps it at Δt where the peak may lie.
    AtOutputInterval { fine: Stepper, coarse: Stepper },
    /// Step by step with one integrator, the cavitation clamp between steps where asked.
    EveryStep(Stepper),
}

/// The four ways a run is stepped, as a driver implements them: [`RunPlan::drive`] hands the
/// plan's integrators to the one that applies, so the driver names no variant of the plan.
pub trait Drive {
    type Output;
    /// Every step on the blocked, vectorized loops ([`RunPlan::Blocked`]).
    fn blocked(self, blocked: Blocked) -> Self::Output;
    /// The per-mode exact scheme from output to output on the blocked loops.
    fn blocked_at_output_interval(self, fine: Exact, coarse: Exact) -> Self::Output;
    /// Any exact integrator from output to output, one mode vector at a time.
    fn at_output_interval(self, fine: Stepper, coarse: Stepper) -> Self::Output;
    /// Step by step with one integrator.
    fn every_step(self, stepper: Stepper) -> Self::Output;
}

impl RunPlan {
    /// Run the plan's strategy of `driver`.
    pub fn drive<D: Drive>(self, driver: D) -> D::Output {
        match self {
            RunPlan::Blocked(blocked) => driver.blocked(blocked),
            RunPlan::BlockedAtOutputInterval { fine, coarse } => {
                driver.blocked_at_output_interval(fine, coarse)
            }
            RunPlan::AtOutputInterval { fine, coarse } => driver.at_output_interval(fine, coarse),
            RunPlan::EveryStep(stepper) => driver.every_step(stepper),
        }
    }
}

fn not_finite(quantity: &'static str, inputs: &'static str) -> NonFinite {
    NonFinite {
        quantity,
        mode: "(all)".into(),
        value: f64::NAN,
        inputs,
    }
}

/// The plan of a run of `system` as `request` asks (already [`check`]ed).
pub fn plan(system: &ModalSystem, request: &PlanRequest) -> Result<RunPlan, NonFinite> {
    let stepper = Stepper::new(request.scheme, system, request.time_step_s);
    if !stepper.coefficients_finite() {
        return Err(not_finite(
            "a step coefficient",
            "solver.time_step against the plate's frequencies and fluid coupling",
        ));
    }
    // Large deflection: the membrane's kicks at every step (no output-interval propagator, no
    // blocked loops).
    if system.membrane.is_some() {
        return Ok(RunPlan::EveryStep(stepper));
    }
    let coarse_not_finite = || {
        not_finite(
            "an output-interval step coefficient",
            "solver.time_step × solver.output_every against the plate's frequencies",
        )
    };
    let every = request.output_every.max(1);
    // The blocked loops sum the probe acceleration's elastic part Σφω²W without the damping
    // term 2ζω·V: a structurally damped system takes the per-mode steppers, whose outputs
    // carry it.
    let damped = system.structurally_damped();
    if request.at_output_interval() {
        return match stepper {
            Stepper::Exact(fine) if !request.extra_probes && !damped => {
                let coarse = fine.power(every);
                if !coarse.coefficients_finite() {
                    return Err(coarse_not_finite());
                }
                Ok(RunPlan::BlockedAtOutputInterval { fine, coarse })
            }
            fine => {
                let coarse = match &fine {
                    Stepper::Exact(e) => Stepper::Exact(e.power(every)),
                    _ => Stepper::new(Scheme::Exact, system, request.time_step_s * every as f64),
                };
                if !coarse.coefficients_finite() {
                    return Err(coarse_not_finite());
                }
                Ok(RunPlan::AtOutputInterval { fine, coarse })
            }
        };
    }
    if blocked(Layout::of(system), request) {
        match &stepper {
            Stepper::Nsfd(s) => return Ok(RunPlan::Blocked(Blocked::from_nsfd(system, s))),
            Stepper::Exact(s) => return Ok(RunPlan::Blocked(Blocked::from_exact(system, s))),
            _ => {}
        }
    }
    Ok(RunPlan::EveryStep(stepper))
}

#[cfg(test)]
mod tests;
