//! The analytical two-step approach of Appendix C (Sone Oo et al. 2020), the "previous" model
//! the paper improves on: Taylor's impulsive velocity, then the free in-water vibration.
//!
//! ```text
//! vi  = 2 (P0 τ / ms) ψ^(−ψ/(ψ−1))                          (C1)
//! τc  = τ ln ψ/(ψ − 1)   (the time vi is reached: cavitation inception)
//! Wmn = 2 A_mn vi sin(ωmn t)/ωmn,   2 A_mn = 16/(mnπ²)      (C2)
//! ωmn = √(Kmn/(ms + Mf_mn)),  Mf_mn by Eq. (26)
//! ```
//!
//! Two uses: [`two_step`] evaluates (C1)–(C2) in closed form (the `psi_sweep` case's
//! reference), and [`free_response`] writes stage II as a [`ModalSystem`] that starts in motion,
//! so that `simulate` and `sweep` run it with the exact integrator like any DAA1 system (its
//! outputs, structural damping and stresses included). Which of the two models answers a load
//! is [`Approach`] and, by the paper's regions of Fig. 10, [`Region`].

use crate::model::daa1::ModalSystem;
use crate::model::fluid::Fluid;
use crate::model::fluid::added_mass::AddedMassModel;
use crate::model::load::incident::IncidentWave;
use crate::model::plate::{MIN_DECAY_OVER_T0, Plate};
use crate::model::taylor::{cavitation_time_s, impulse_reduction_factor};

/// `solver.approach`: which model answers a run.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Approach {
    /// The paper's DAA1 model everywhere (the default).
    #[default]
    Daa1,
    /// The two-step approach of Appendix C everywhere.
    TwoStep,
    /// The model of the load's region of Fig. 10 ([`Region::of`]).
    ByRegion,
}

impl Approach {
    pub fn name(self) -> &'static str {
        match self {
            Approach::Daa1 => "daa1",
            Approach::TwoStep => "two_step",
            Approach::ByRegion => "by_region",
        }
    }

    /// The model that answers a load of τ/T0 under this approach.
    pub fn region(self, tau_over_t0: f64) -> Region {
        match self {
            Approach::Daa1 => Region::Daa1,
            Approach::TwoStep => Region::TwoStep,
            Approach::ByRegion => Region::of(tau_over_t0),
        }
    }
}

/// Largest τ/T0 (T0 = [`Plate::reference_period_t0_s`]) at which the paper finds the two-step
/// approach close to the numerical model with cavitation, Sec. 5.2.2: "the two-step approach
/// seems to converge to the numerical model with cavitation notably before τ/T0 < 0.57
/// (ψ < 8.7)".
pub const TWO_STEP_MAX_DECAY_OVER_T0: f64 = 0.57;

/// The model that answers a load: the paper's two regions of Fig. 10 and the band between.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Region {
    /// τ/T0 ≥ 2.1, where "the analytical (DAA1) approach works quite well" (Sec. 5.2.2).
    Daa1,
    /// τ/T0 < 0.57, where the two-step approach converges to the numerical model with
    /// cavitation (Sec. 5.2.2).
    TwoStep,
    /// 0.57 ≤ τ/T0 < 2.1: neither region of the paper; both models run, the larger peak
    /// answers (the conservative one) and their spread is the stated model uncertainty.
    Band,
}

impl Region {
    /// The region of τ/T0 (Sec. 5.2.2, Fig. 10).
    pub fn of(tau_over_t0: f64) -> Region {
        if tau_over_t0 >= MIN_DECAY_OVER_T0 {
            Region::Daa1
        } else if tau_over_t0 < TWO_STEP_MAX_DECAY_OVER_T0 {
            Region::TwoStep
        } else {
            Region::Band
        }
    }

    /// Whether τ/T0 lies where the paper finds this region's model good (Sec. 5.2.2): always
    /// in the band, where both run.
    pub fn holds(self, tau_over_t0: f64) -> bool {
        match self {
            Region::Daa1 => tau_over_t0 >= MIN_DECAY_OVER_T0,
            Region::TwoStep => tau_over_t0 < TWO_STEP_MAX_DECAY_OVER_T0,
            Region::Band => true,
        }
    }

    /// Its name in `sweep.csv`'s `approach` column.
    pub fn name(self) -> &'static str {
        match self {
            Region::Daa1 => "daa1",
            Region::TwoStep => "two_step",
            Region::Band => "band",
        }
    }

    /// Why this model answers a load of τ/T0, citing the paper.
    pub fn why(self, tau_over_t0: f64) -> String {
        let t = crate::numfmt::sig(tau_over_t0, 3);
        match self {
            Region::Daa1 => format!(
                "τ/T0 = {t} ≥ {MIN_DECAY_OVER_T0}: DAA1 \"works quite well for the region bounded by τ/T0 ≥ 2.1\" (Sec. 5.2.2, Fig. 10)"
            ),
            Region::TwoStep => format!(
                "τ/T0 = {t} < {TWO_STEP_MAX_DECAY_OVER_T0}: \"the two-step approach seems to converge to the numerical model with cavitation notably before τ/T0 < 0.57\" (Sec. 5.2.2, Fig. 10)"
            ),
            Region::Band => format!(
                "τ/T0 = {t} lies between the two-step's region (< {TWO_STEP_MAX_DECAY_OVER_T0}) and DAA1's (≥ {MIN_DECAY_OVER_T0}) of Sec. 5.2.2: both models run, the larger peak answers"
            ),
        }
    }
}

/// Stage I of Appendix C: Taylor's impulsive velocity of a free plate under an exponential
/// wave, and when it is reached.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StageOne {
    /// ψ = ρw·cw·τ/ms.
    pub psi: f64,
    /// vi \[m/s\], Eq. (C1).
    pub impulsive_velocity_m_per_s: f64,
    /// τc = τ ln ψ/(ψ − 1) \[s\]: the time vi is reached, cavitation inception (Appendix C).
    pub cavitation_time_s: f64,
}

/// Stage I for `wave` on a plate of areal mass `ms`: `None` for a step wave, which has no
/// decay time (Taylor's theory is for the exponential wave).
pub fn stage_one(fluid: &Fluid, wave: &IncidentWave, ms_kg_per_m2: f64) -> Option<StageOne> {
    let IncidentWave::Exponential {
        peak_pressure_pa,
        decay_time_s,
    } = *wave
    else {
        return None;
    };
    let psi = fluid.fsi_parameter(decay_time_s, ms_kg_per_m2);
    Some(StageOne {
        psi,
        impulsive_velocity_m_per_s: 2.0 * peak_pressure_pa * decay_time_s / ms_kg_per_m2
            * impulse_reduction_factor(psi),
        cavitation_time_s: cavitation_time_s(decay_time_s, psi),
    })
}

/// Both stages for the DAA1 system `daa1`: stage I of its wave on its plate ([`stage_one`]) and
/// stage II written from it ([`free_response`]).
pub fn two_step_of(daa1: &ModalSystem) -> Result<(StageOne, ModalSystem), TwoStepError> {
    let stage = stage_one(&daa1.fluid, &daa1.wave, daa1.areal_mass_kg_per_m2)
        .ok_or(TwoStepError::NeedsExponentialWave)?;
    Ok((stage, free_response(daa1, &stage)?))
}

/// The spread of the two models' peaks in the band, |w_DAA1 − w_two-step| / the larger: the
/// stated model uncertainty of a `by_region` answer there.
pub fn model_spread(w_daa1_m: f64, w_two_step_m: f64) -> f64 {
    (w_daa1_m - w_two_step_m).abs() / w_daa1_m.max(w_two_step_m)
}

/// A DAA1 system that stage II cannot be written from, by the field that makes it so.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum TwoStepError {
    #[error(
        "the two-step approach is for the exponential wave (Taylor's stage I, Eq. (C1), needs its decay time): use load.kind = \"exponential\" or \"tnt\""
    )]
    NeedsExponentialWave,
    #[error("{field}: {why}")]
    NotCarried {
        field: &'static str,
        why: &'static str,
    },
}

/// Stage II of Appendix C as a system: the free vibration of the wet plate, each mode
/// (ms + Mf) Ẅ + ms·2ζω·Ẇ + K W = 0 with Mf the DAA1 system's own added mass (the scenario's
/// `added_mass`; Appendix C prints Greenspon's), starting at t = 0 from W = 0 and the uniform
/// velocity vi projected on the modes, V_k(0) = c_k·vi, c_k = 16/(mnπ²) (Eq. (C2):
/// W_k = c_k vi sin(ω_k t)/ω_k undamped). No load and no radiation term: the water has cavitated
/// at τc and only its inertia stays with the plate, so the system's pressures are zero (its
/// fluid carries no impedance, its wave no pressure). Per mode, with Df = ρw·cw/Mf of `daa1`:
/// ω² → ω²·ms/(ms + Mf), 2ζω → 2ζω·ms/(ms + Mf).
///
/// `daa1` is the plate's DAA1 system under the exponential wave of `stage`; the fluid-coupled
/// added mass, rotary inertia, the membrane and the baffle are not carried (errors naming
/// their fields).
pub fn free_response(daa1: &ModalSystem, stage: &StageOne) -> Result<ModalSystem, TwoStepError> {
    let not = |field, why| Err(TwoStepError::NotCarried { field, why });
    if daa1.fluid_coupling.is_some() {
        return not(
            "structure.added_mass = \"rayleigh_coupled\"",
            "the two-step's stage II is written mode by mode (Eq. (C2)); use \"rayleigh\" (the exact diagonal), \"greenspon\" (Appendix C's) or \"improved\"",
        );
    }
    if daa1.rotary.is_some() {
        return not(
            "structure.rotary_inertia = true",
            "Eq. (C2) is the paper's FSDT without rotatory inertia; use rotary_inertia = false",
        );
    }
    if daa1.membrane.is_some() {
        return not(
            "structure.large_deflection = true",
            "the two-step's stage II is the linear free vibration of Eq. (C2); use large_deflection = false",
        );
    }
    if daa1.baffle {
        return not(
            "structure.baffle = true",
            "Appendix C's stage I is Taylor's free plate in the plane wave; use baffle = false",
        );
    }
    let IncidentWave::Exponential { decay_time_s, .. } = daa1.wave else {
        return Err(TwoStepError::NeedsExponentialWave);
    };
    let ms = daa1.areal_mass_kg_per_m2;
    let rho_c = daa1.fluid.impedance_pa_s_per_m();
    let mut system = daa1.clone();
    system.initial_velocity_m_per_s = daa1
        .modes
        .iter()
        .map(|m| m.load_coefficient * stage.impulsive_velocity_m_per_s)
        .collect();
    for m in &mut system.modes {
        // ms/(ms + Mf) with Mf = ρw·cw/Df, written without dividing by Df.
        let dry_fraction = m.decay_rate_per_s * ms / (m.decay_rate_per_s * ms + rho_c);
        m.omega_sq_per_s2 *= dry_fraction;
        m.structural_damping_per_s *= dry_fraction;
        m.load_coefficient = 0.0;
        m.incident_rate_coefficient = 0.0;
        m.initial_pressure_coefficient = 0.0;
        m.decay_rate_per_s = 0.0;
    }
    system.fluid = Fluid {
        density_kg_per_m3: 0.0,
        ..daa1.fluid
    };
    system.wave = IncidentWave::Exponential {
        peak_pressure_pa: 0.0,
        decay_time_s,
    };
    Ok(system)
}

/// Peak central deflection and peak strain energy of the two-step approach.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TwoStepPeaks {
    /// vi \[m/s\], Eq. (C1).
    pub impulsive_velocity_m_per_s: f64,
    pub peak_deflection_m: f64,
    pub peak_deflection_time_s: f64,
    pub peak_strain_energy_j: f64,
}

/// Evaluate (C1)–(C2) for an exponential wave; `added_mass` is Greenspon in Appendix C.
/// The peaks are searched on `samples` points over 1.5 wet fundamental periods.
pub fn two_step(
    fluid: &Fluid,
    wave: &IncidentWave,
    plate: &Plate,
    per_direction: u32,
    added_mass: AddedMassModel,
    samples: usize,
) -> Option<TwoStepPeaks> {
    let ms = plate.areal_mass_kg_per_m2();
    let vi = stage_one(fluid, wave, ms)?.impulsive_velocity_m_per_s;
    let basis = plate.basis();
    let modes: Vec<(f64, f64, f64, f64)> = plate
        .modes(per_direction)
        .into_iter()
        .map(|mode| {
            let k = plate.modal_stiffness_n_per_m3(mode);
            let mf = plate.added_mass_kg_per_m2(fluid, mode, added_mass);
            let omega = (k / (ms + mf)).sqrt();
            let phi = basis.shape(mode, plate.length_x_m / 2.0, plate.length_y_m / 2.0);
            let amplitude = basis.uniform_load_coefficient(mode) * vi / omega;
            let energy = 0.5 * k * plate.area_m2() * basis.norm_fraction(mode);
            (omega, amplitude, phi, energy)
        })
        .collect();
    let (peak_w, peak_t, peak_u) = peaks_on_grid(&modes, samples, RESTART);
    Some(TwoStepPeaks {
        impulsive_velocity_m_per_s: vi,
        peak_deflection_m: peak_w,
        peak_deflection_time_s: peak_t,
        peak_strain_energy_j: peak_u,
    })
}

/// Samples between restarts of the sine rotation in [`peaks_on_grid`].
const RESTART: usize = 256;

/// (peak w, its time, peak strain energy) of Σ φ·A sin(ω t) on `samples` + 1 points over 1.5
/// periods of the first mode, for modes (ω, A, φ, energy per amplitude²). sin(ω t) on the
/// uniform grid t = i·dt comes from the rotation (sin, cos)(ω(t + dt)) = R(ω dt)·(sin, cos)(ω t),
/// restarted from `sin_cos` every `restart` samples: the rounding drift stays within `restart`
/// ulps of the direct sines (`restart` = 1 is the direct evaluation, the test's oracle), at a
/// fraction of the cost of a sine per mode and sample. Of peaks equal to within that drift, the
/// first is taken.
fn peaks_on_grid(
    modes: &[(f64, f64, f64, f64)],
    samples: usize,
    restart: usize,
) -> (f64, f64, f64) {
    let period = 2.0 * std::f64::consts::PI / modes[0].0;
    let dt = 1.5 * period / samples as f64;
    let steps: Vec<(f64, f64)> = modes.iter().map(|m| (m.0 * dt).sin_cos()).collect();
    let mut sin_cos = vec![(0.0, 0.0); modes.len()];
    let drift = 4.0 * restart as f64 * f64::EPSILON;
    let (mut peak_w, mut peak_t, mut peak_u) = (f64::NEG_INFINITY, 0.0, 0.0f64);
    for i in 0..=samples {
        let t = 1.5 * period * i as f64 / samples as f64;
        if i % restart == 0 {
            for (sc, m) in sin_cos.iter_mut().zip(modes) {
                *sc = (m.0 * t).sin_cos();
            }
        }
        let (mut w, mut u) = (0.0, 0.0);
        for ((_, amp, phi, e), (sin, _)) in modes.iter().zip(&sin_cos) {
            let wk = amp * sin;
            w += phi * wk;
            u += e * wk * wk;
        }
        // A later sample takes the peak only if it is higher by more than the drift: of maxima
        // equal to rounding (a single mode peaks equally at ω t = π/2 and 5π/2), the first.
        if w > peak_w + drift * w.abs() {
            peak_w = w;
            peak_t = t;
        }
        peak_u = peak_u.max(u);
        for ((sin, cos), (step_sin, step_cos)) in sin_cos.iter_mut().zip(&steps) {
            (*sin, *cos) = (
                *sin * step_cos + *cos * step_sin,
                *cos * step_cos - *sin * step_sin,
            );
        }
    }
    (peak_w, peak_t, peak_u)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::paper;

    /// The sine rotation (restarted every 256 samples) gives the peaks of the direct sines: the
    /// same peak sample and values within 1e-13, on a 36-mode spectrum over 20 000 samples.
    #[test]
    fn the_sine_rotation_gives_the_peaks_of_the_direct_sines() {
        let modes: Vec<(f64, f64, f64, f64)> = (0..36)
            .map(|k| {
                let omega = 3000.0 * (1.0 + k as f64).powf(1.3);
                (omega, 1e-3 / (1.0 + k as f64), (-1f64).powi(k), 1e4 * omega)
            })
            .collect();
        let rotated = peaks_on_grid(&modes, 20_000, RESTART);
        let direct = peaks_on_grid(&modes, 20_000, 1);
        assert_eq!(rotated.1, direct.1, "the same peak sample");
        crate::assert_rel!(rotated.0, direct.0, 1e-13);
        crate::assert_rel!(rotated.2, direct.2, 1e-13);
    }

    /// Stage II as a system, run by the exact integrator, is (C1)–(C2): on Table 4's thick CFRP
    /// plate (36 modes, Greenspon) under case 1's load, the peak centre deflection and the peak
    /// strain energy agree with the closed-form sum to the sampling of the closed form's grid
    /// (1.5 fundamental periods on 200 000 points against the run's 0.05 µs steps), and the
    /// run's pressures are zero.
    #[test]
    fn the_free_response_system_is_c1_c2() {
        let paper = paper::Paper::bundled().unwrap();
        let plate = paper.cfrp_plate(paper::THICK_SIDE_M, Default::default());
        let wave = IncidentWave::Exponential {
            peak_pressure_pa: 2.3e6,
            decay_time_s: 0.024e-3,
        };
        let fluid = Fluid::SEA_WATER;
        let closed =
            two_step(&fluid, &wave, &plate, 6, AddedMassModel::Greenspon, 200_000).unwrap();
        let daa1 = ModalSystem::plate(fluid, wave, &plate, 6, AddedMassModel::Greenspon);
        let stage = stage_one(&fluid, &wave, plate.areal_mass_kg_per_m2()).unwrap();
        let system = free_response(&daa1, &stage).unwrap();
        let period = 1.0
            / plate.frequency_in_water_hz(
                &fluid,
                crate::model::plate::Mode { m: 1, n: 1 },
                AddedMassModel::Greenspon,
            );
        let solver = crate::simulate::solver(crate::schemes::Scheme::Exact, 5e-8, 1.5 * period);
        let history = crate::simulate::simulate(&system, &solver, &[]).unwrap();
        let (w, _) = history.peak_deflection();
        crate::assert_rel!(w, closed.peak_deflection_m, 2e-6);
        crate::assert_rel!(
            history.peak_strain_energy,
            closed.peak_strain_energy_j,
            2e-6
        );
        assert!(
            history
                .samples
                .iter()
                .all(|s| s.p_total_pa == 0.0 && s.p_scattered_pa == 0.0)
        );
        crate::assert_rel!(
            stage.cavitation_time_s,
            0.024e-3 * stage.psi.ln() / (stage.psi - 1.0),
            1e-15
        );
    }

    /// Stage II stepped from output to output (the exact scheme's output interval, whose turn
    /// watch starts here from a state in motion, not at rest) finds the peak of the Δt grid:
    /// the same peak and time as at every step, on 144 modes over 2 ms.
    #[test]
    fn the_free_response_peak_is_the_same_from_output_to_output() {
        let paper = paper::Paper::bundled().unwrap();
        let plate = paper.cfrp_plate(paper::THICK_SIDE_M, Default::default());
        let wave = IncidentWave::Exponential {
            peak_pressure_pa: 1.939e6,
            decay_time_s: 0.051e-3,
        };
        let fluid = Fluid::SEA_WATER;
        let daa1 = ModalSystem::plate(fluid, wave, &plate, 12, AddedMassModel::Greenspon);
        let stage = stage_one(&fluid, &wave, plate.areal_mass_kg_per_m2()).unwrap();
        let system = free_response(&daa1, &stage).unwrap();
        let peak = |every: u64| {
            let solver = crate::simulate::Solver {
                output_every: every,
                ..crate::simulate::solver(crate::schemes::Scheme::Exact, 1e-7, 2e-3)
            };
            let s =
                crate::simulate::run(&system, &solver, &[], Default::default(), |_, _, _| Ok(()))
                    .unwrap();
            (s.peak_abs_deflection_m, s.peak_time_s)
        };
        let (every_step, interval) = (peak(1), peak(100));
        crate::assert_rel!(interval.0, every_step.0, 1e-12);
        assert_eq!(interval.1, every_step.1);
    }

    /// What stage II does not carry is refused by its field.
    #[test]
    fn the_free_response_refuses_what_it_does_not_carry() {
        let paper = paper::Paper::bundled().unwrap();
        let plate = paper.steel_plate(0.1);
        let wave = IncidentWave::Exponential {
            peak_pressure_pa: 1e6,
            decay_time_s: 1e-4,
        };
        let stage = stage_one(&Fluid::SEA_WATER, &wave, plate.areal_mass_kg_per_m2()).unwrap();
        let baffled =
            ModalSystem::plate(Fluid::SEA_WATER, wave, &plate, 2, AddedMassModel::Greenspon)
                .baffled();
        let e = free_response(&baffled, &stage).unwrap_err().to_string();
        assert!(e.starts_with("structure.baffle = true"), "{e}");
        let coupled = ModalSystem::plate(
            Fluid::SEA_WATER,
            wave,
            &plate,
            2,
            AddedMassModel::RayleighCoupled,
        );
        let e = free_response(&coupled, &stage).unwrap_err().to_string();
        assert!(e.contains("rayleigh_coupled"), "{e}");
        let step = ModalSystem::plate(
            Fluid::SEA_WATER,
            IncidentWave::Step {
                peak_pressure_pa: 1e6,
            },
            &plate,
            2,
            AddedMassModel::Greenspon,
        );
        assert_eq!(
            free_response(&step, &stage),
            Err(TwoStepError::NeedsExponentialWave)
        );
        assert!(
            stage_one(
                &Fluid::SEA_WATER,
                &IncidentWave::Step {
                    peak_pressure_pa: 1e6
                },
                10.0
            )
            .is_none()
        );
    }

    #[test]
    fn the_regions_are_those_of_sec_5_2_2() {
        assert_eq!(Region::of(5.24), Region::Daa1);
        assert_eq!(Region::of(2.1), Region::Daa1);
        assert_eq!(Region::of(0.593), Region::Band);
        assert_eq!(Region::of(0.57), Region::Band);
        assert_eq!(Region::of(0.279), Region::TwoStep);
        assert_eq!(Approach::Daa1.region(0.1), Region::Daa1);
        assert_eq!(Approach::TwoStep.region(9.0), Region::TwoStep);
    }

    #[test]
    fn one_mode_two_step_is_a_sine_with_known_amplitude() {
        let plate = paper::Paper::bundled().unwrap().steel_plate(0.1);
        let wave = IncidentWave::Exponential {
            peak_pressure_pa: 1e6,
            decay_time_s: 1e-4,
        };
        let p = two_step(
            &Fluid::SEA_WATER,
            &wave,
            &plate,
            1,
            AddedMassModel::Greenspon,
            20_000,
        )
        .unwrap();
        let mode = crate::model::plate::Mode { m: 1, n: 1 };
        let ms = plate.areal_mass_kg_per_m2();
        let omega = 2.0
            * std::f64::consts::PI
            * plate.frequency_in_water_hz(&Fluid::SEA_WATER, mode, AddedMassModel::Greenspon);
        let expected =
            plate.basis().uniform_load_coefficient(mode) * p.impulsive_velocity_m_per_s / omega;
        crate::assert_rel!(p.peak_deflection_m, expected, 1e-6);
        crate::assert_abs!(
            p.peak_deflection_time_s * omega,
            std::f64::consts::FRAC_PI_2,
            1e-3
        );
        let psi = Fluid::SEA_WATER.fsi_parameter(1e-4, ms);
        crate::assert_abs!(
            p.impulsive_velocity_m_per_s,
            2.0 * 1e6 * 1e-4 / ms * psi.powf(-psi / (psi - 1.0)),
            1e-12
        );
    }
}
