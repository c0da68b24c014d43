//! Blocked step loops for the uncoupled schemes, NSFD (Eqs. (25a)–(25d)) and the exact
//! integrator of [`super::exact`]: the modes in groups of [`GROUP`] lanes, *groups outside,
//! time steps inside*, so each group's state stays in vector registers through a block of
//! steps; the incident load is one array per block shared by every group; and at output steps
//! only, each group adds its lanes' output terms (φW, φV, φp, φω²W, e·W²) to per-output lane
//! accumulators (the first group writes them), from which [`Blocked::advance`] forms the probe
//! deflection, velocity, scattered pressure, acceleration and strain energy.
//!
//! Each lane runs its mode's update through the very functions [`super::nsfd::update`] and
//! [`super::exact::update`], generic over [`super::real::Real`], which the vector types
//! implement (`blocked/kernels.rs`), with separate multiplies and adds (no FMA: Rust does not
//! contract, and the intrinsics used are plain multiplies and adds), so every modal state is
//! bit-identical to the mode-by-mode steppers' (tested:
//! `blocked_states_are_the_steppers_states_bit_for_bit` and
//! `every_instruction_set_gives_the_same_bits` in `blocked/tests.rs`), and the operation counts
//! of [`super::real::count`] are the SIMD path's too. Only the sums over
//! modes are taken in another order (lanes, then groups, then threads), which changes the
//! outputs by rounding.
//!
//! The vector width is chosen at run time: AVX-512 (two 8-lane vectors per group), AVX2 (four
//! 4-lane vectors), or plain scalar code (the same arithmetic, for other CPUs).

use super::exact::Exact;
use super::nsfd::Nsfd;
use crate::model::daa1::ModalSystem;

/// Modes per group: two AVX-512 vectors (measured fastest: enough independent chains to hide
/// the latency of the 3-deep multiply–add chains, and the group's coefficients and state still
/// fit the 32 vector registers). The last group is padded with modes of zero coefficients,
/// zero state and zero output weights, which stay zero.
pub const GROUP: usize = 16;

/// Outputs per sub-block of [`Blocked::advance`] (their lane accumulators: 32 × 5 × 16 f64).
const OUTPUTS_PER_SUBBLOCK: usize = 32;

/// Fewest groups a thread steps (see [`Blocked::advance`]).
pub const MIN_GROUPS_PER_THREAD: usize = 2;

/// The output terms summed over the modes at each output step.
pub const OUTPUT_TERMS: usize = 5;
/// Index of each output term in an output's accumulator row and in [`Blocked::advance`]'s sums
/// (where `A` is the probe acceleration, in the accumulators its elastic part Σφω²W).
pub const W: usize = 0;
pub const V: usize = 1;
pub const P: usize = 2;
pub const A: usize = 3;
pub const ENERGY: usize = 4;

/// Which per-mode update the lanes run.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Kind {
    /// 9 coefficients (cos, sin/ω, (1 − cos)/ω², ω sin, ω², c/ms, e^{−DfΔt}, gain·ρc,
    /// gain·c), 4 states (W, V, p, lagged V̇).
    Nsfd,
    /// The 3 × 4 block of e^{MΔt} (12 coefficients), 3 states (W, V, p).
    Exact,
}

impl Kind {
    fn coefficients(self) -> usize {
        match self {
            Kind::Nsfd => 9,
            Kind::Exact => 12,
        }
    }
    fn states(self) -> usize {
        match self {
            Kind::Nsfd => 4,
            Kind::Exact => 3,
        }
    }
}

/// The modes of a system in groups, with their coefficients, states and output weights.
#[derive(Debug, Clone)]
pub struct Blocked {
    kind: Kind,
    groups: usize,
    modes: usize,
    /// Per group: `coefficients` rows of [`GROUP`] lanes.
    coef: Vec<f64>,
    /// Per group: `states` rows of [`GROUP`] lanes.
    state: Vec<f64>,
    /// Per group: φ (probe), φω², c (load coefficient), e (strain energy per W²), rows of
    /// [`GROUP`] lanes.
    weights: Vec<f64>,
    inv_ms: f64,
    /// Σ φ_k c_k over these modes: the load term of the probe acceleration.
    probe_load: f64,
    /// Sum only the deflection φW at outputs ([`Blocked::deflection_only`]).
    deflection_only: bool,
    /// Also sum φW at every step ([`Blocked::with_step_deflections`]).
    step_deflections: bool,
    /// The lane accumulators of a block's outputs, kept between blocks.
    accumulator: Vec<f64>,
    /// The lane rows of φW of a sub-block's steps, kept between blocks.
    step_rows: Vec<f64>,
    /// Σ φW of every step of the last block (with `step_deflections`).
    last_step_deflections: Vec<f64>,
}

/// Steps per sub-block when φW is summed at every step: their lane rows (256 × 8 f64, 16 kB)
/// stay in the L1 cache across the groups.
const STEPS_PER_SUBBLOCK_WITH_STEP_DEFLECTIONS: usize = 256;

/// Lanes of a per-step φW row: each adds a group's lanes l and l + 8 (one AVX-512 vector, so
/// one store a step).
pub const HALF_GROUP: usize = GROUP / 2;

/// The incident load of one block of steps t_n, n = n0 … n0 + len − 1: Pi(t_n) for n0 … n0 +
/// len (the last one for the output at the block's end) and, for NSFD, Ṗi(t_n).
#[derive(Debug, Clone, Default)]
pub struct BlockLoad {
    pub pressure_pa: Vec<f64>,
    pub rate_pa_per_s: Vec<f64>,
}

impl Blocked {
    /// The blocked form of an NSFD stepper (its coefficients and initial lagged acceleration).
    pub fn from_nsfd(system: &ModalSystem, nsfd: &Nsfd) -> Blocked {
        let rows: [&[f64]; 9] = nsfd.coefficient_rows();
        let initial_p = super::ModalStates::initial(system).p_pa;
        let zeros = vec![0.0; system.modes.len()];
        let states: [&[f64]; 4] = [&zeros, &zeros, &initial_p, nsfd.lagged_acceleration()];
        Blocked::new(system, Kind::Nsfd, &rows, &states)
    }

    /// Whether its step reads the incident pressure's rate Ṗi (NSFD's pressure update,
    /// Eq. (25d)); the exact block carries the wave's forcing in its coefficients.
    pub fn reads_incident_rate(&self) -> bool {
        self.kind == Kind::Nsfd
    }

    /// The blocked form of an exact stepper.
    pub fn from_exact(system: &ModalSystem, exact: &Exact) -> Blocked {
        let rows: [&[f64]; 12] = exact.coefficient_rows();
        let initial = super::ModalStates::initial(system);
        let zeros = vec![0.0; system.modes.len()];
        let states: [&[f64]; 3] = [&zeros, &initial.v_m_per_s, &initial.p_pa];
        Blocked::new(system, Kind::Exact, &rows, &states)
    }

    fn new(system: &ModalSystem, kind: Kind, rows: &[&[f64]], states: &[&[f64]]) -> Blocked {
        let modes = system.modes.len();
        let groups = modes.div_ceil(GROUP);
        let grouped = |src: &[&[f64]]| {
            let mut out = vec![0.0; groups * src.len() * GROUP];
            for (r, row) in src.iter().enumerate() {
                for (k, &x) in row.iter().enumerate() {
                    let (g, lane) = (k / GROUP, k % GROUP);
                    out[(g * src.len() + r) * GROUP + lane] = x;
                }
            }
            out
        };
        let inv_ms = 1.0 / system.areal_mass_kg_per_m2;
        let phi_omega_sq: Vec<f64> = (system.modes.iter().zip(&system.probe))
            .map(|(m, phi)| phi * m.omega_sq_per_s2)
            .collect();
        let load: Vec<f64> = system.modes.iter().map(|m| m.load_coefficient).collect();
        let energy: Vec<f64> = system
            .modes
            .iter()
            .map(|m| m.strain_energy_per_w2)
            .collect();
        let weights = grouped(&[&system.probe, &phi_omega_sq, &load, &energy]);
        let mut blocked = Blocked {
            kind,
            groups,
            modes,
            coef: grouped(rows),
            state: grouped(states),
            weights,
            inv_ms,
            probe_load: 0.0,
            deflection_only: false,
            step_deflections: false,
            accumulator: Vec::new(),
            step_rows: Vec::new(),
            last_step_deflections: Vec::new(),
        };
        blocked.probe_load = blocked.sum_probe_load();
        blocked
    }

    /// Σ φ_k c_k over the groups' lanes (padding lanes are zero).
    fn sum_probe_load(&self) -> f64 {
        self.weights
            .chunks_exact(4 * GROUP)
            .flat_map(|w| w[..GROUP].iter().zip(&w[2 * GROUP..3 * GROUP]))
            .map(|(phi, c)| phi * c)
            .sum()
    }

    /// The same modes, summing only the probe deflection φW at outputs (the other output terms
    /// of [`Blocked::advance`] are then zero): the output-interval stepping's search for the
    /// Δt-grid peak, which outputs at every step.
    pub fn deflection_only(mut self) -> Blocked {
        self.deflection_only = true;
        self
    }

    /// The same modes, also summing the probe deflection φW at every step of a block
    /// ([`Blocked::step_deflections`]), for the peak |w| on the Δt grid whatever the output
    /// interval. The lanes are paired before the groups are added (one vector store a step,
    /// not two), so at an output step the sum equals the output's W to rounding, not to the
    /// bit; it is the same on every instruction set.
    pub fn with_step_deflections(mut self) -> Blocked {
        self.step_deflections = true;
        self
    }

    /// Σ φW of each step of the last [`Blocked::advance`] (the instant after each step, in
    /// order), with [`Blocked::with_step_deflections`]; empty otherwise.
    pub fn step_deflections(&self) -> &[f64] {
        &self.last_step_deflections
    }

    pub fn groups(&self) -> usize {
        self.groups
    }

    /// Cut the groups into at most `parts` contiguous ranges, each a `Blocked` of its own (for
    /// one thread each: [`crate::simulate`] keeps one worker per part for a whole run). The sum
    /// of the parts' [`Blocked::advance`] outputs, in part order, is the outputs of the whole
    /// on `parts` threads.
    pub fn split(self, parts: usize) -> Vec<Blocked> {
        let parts = parts.clamp(1, (self.groups / MIN_GROUPS_PER_THREAD).max(1));
        let per = self.groups.div_ceil(parts);
        let (nc, ns) = (self.kind.coefficients(), self.kind.states());
        (0..parts)
            .map(|p| {
                let (g0, g1) = (p * per, ((p + 1) * per).min(self.groups));
                let rows = |v: &[f64], r: usize| v[g0 * r * GROUP..g1 * r * GROUP].to_vec();
                let mut part = Blocked {
                    kind: self.kind,
                    groups: g1 - g0,
                    modes: (self.modes.min(g1 * GROUP)).saturating_sub(g0 * GROUP),
                    coef: rows(&self.coef, nc),
                    state: rows(&self.state, ns),
                    weights: rows(&self.weights, 4),
                    inv_ms: self.inv_ms,
                    probe_load: 0.0,
                    deflection_only: self.deflection_only,
                    step_deflections: self.step_deflections,
                    accumulator: Vec::new(),
                    step_rows: Vec::new(),
                    last_step_deflections: Vec::new(),
                };
                part.probe_load = part.sum_probe_load();
                part
            })
            .filter(|b| b.groups > 0)
            .collect()
    }

    /// The modal deflections W_k (for the finiteness guard and the tests).
    pub fn modal_states(&self) -> Vec<Vec<f64>> {
        let s = self.kind.states();
        (0..s)
            .map(|r| {
                (0..self.modes)
                    .map(|k| self.state[((k / GROUP) * s + r) * GROUP + k % GROUP])
                    .collect()
            })
            .collect()
    }

    /// The grouped modal states, as [`Blocked::set_states`] takes them.
    pub fn states(&self) -> &[f64] {
        &self.state
    }

    /// Set the modal states from another `Blocked` of the same kind and modes (its
    /// [`Blocked::states`]): the exact scheme at another step starting from this state.
    pub fn set_states(&mut self, states: &[f64]) {
        assert_eq!(states.len(), self.state.len(), "the same kind and modes");
        self.state.copy_from_slice(states);
    }

    /// The first non-finite modal state, if any.
    pub fn first_non_finite(&self) -> Option<f64> {
        self.state.iter().copied().find(|x| !x.is_finite())
    }

    /// Step the groups whose states are `state` (from group `first_group` on) through the
    /// steps of `pressure_pa` (one more value than steps: the instant after the last) and
    /// `rate_pa_per_s`; the first output comes after `first_output` steps (1-based) and then
    /// every `every` steps; each output's [`OUTPUT_TERMS`] × [`GROUP`] lane terms are written
    /// to `acc` by the first group and added by the others (one row of OUTPUT_TERMS × GROUP per
    /// output).
    #[allow(clippy::too_many_arguments)]
    fn step_groups(
        state: &mut [f64],
        this: &Blocked,
        first_group: usize,
        pressure_pa: &[f64],
        rate_pa_per_s: &[f64],
        first_output: usize,
        every: usize,
        acc: &mut [f64],
        step_rows: &mut [f64],
    ) {
        let (nc, ns) = (this.kind.coefficients(), this.kind.states());
        for (local, st) in state.chunks_exact_mut(ns * GROUP).enumerate() {
            let g = first_group + local;
            let coef = &this.coef[g * nc * GROUP..(g + 1) * nc * GROUP];
            let weights = &this.weights[g * 4 * GROUP..(g + 1) * 4 * GROUP];
            let args = GroupArgs {
                coef,
                weights,
                pressure_pa,
                rate_pa_per_s,
                first_output,
                every,
                inv_ms: this.inv_ms,
                first_group: local == 0,
                deflection_only: this.deflection_only,
            };
            kernels::run(this.kind == Kind::Nsfd, &args, st, acc, step_rows);
        }
    }

    /// Advance every group through one block and return the block's outputs: one row of
    /// [`OUTPUT_TERMS`] sums per output step (lanes, then groups, in order). Several threads
    /// each advance a part of [`Blocked::split`].
    pub fn advance(
        &mut self,
        load: &BlockLoad,
        first_output: usize,
        every: usize,
    ) -> Vec<[f64; OUTPUT_TERMS]> {
        let steps = load.pressure_pa.len() - 1;
        let outputs = if first_output > steps {
            0
        } else {
            (steps - first_output) / every + 1
        };
        let row = OUTPUT_TERMS * GROUP;
        let mut acc = std::mem::take(&mut self.accumulator);
        // Every row is written by the first group before the others add to it.
        if acc.len() < outputs * row {
            acc.resize(outputs * row, 0.0);
        }
        let mut state = std::mem::take(&mut self.state);
        // Sub-blocks of OUTPUTS_PER_SUBBLOCK outputs, every group through one before the next:
        // their accumulator rows (20 kB) stay in the L1 cache across the groups.
        let mut length = (OUTPUTS_PER_SUBBLOCK * every).max(1);
        let mut step_rows = std::mem::take(&mut self.step_rows);
        let mut step_sums = std::mem::take(&mut self.last_step_deflections);
        step_sums.clear();
        if self.step_deflections {
            length = length.min(STEPS_PER_SUBBLOCK_WITH_STEP_DEFLECTIONS);
            step_rows.resize(length * HALF_GROUP, 0.0);
        }
        let mut s0 = 0;
        while s0 < steps {
            let s1 = (s0 + length).min(steps);
            // The first output after s0 steps: index i0 of the block's outputs, at local step
            // (1-based) `local_first`.
            let i0 = if s0 < first_output {
                0
            } else {
                (s0 - first_output) / every + 1
            };
            let local_first = first_output + i0 * every - s0;
            let rate = if load.rate_pa_per_s.is_empty() {
                &[][..]
            } else {
                &load.rate_pa_per_s[s0..s1]
            };
            Blocked::step_groups(
                &mut state,
                self,
                0,
                &load.pressure_pa[s0..=s1],
                rate,
                local_first,
                every,
                &mut acc[(i0 * row).min(outputs * row)..],
                &mut step_rows,
            );
            if self.step_deflections {
                step_sums.extend(
                    step_rows[..(s1 - s0) * HALF_GROUP]
                        .chunks_exact(HALF_GROUP)
                        .map(half_lane_sum),
                );
            }
            s0 = s1;
        }
        self.state = state;
        self.step_rows = step_rows;
        self.last_step_deflections = step_sums;
        let sums = (0..outputs)
            .map(|o| {
                let mut out = [0.0; OUTPUT_TERMS];
                if self.deflection_only {
                    out[W] = lane_sum(&acc[o * row + W * GROUP..o * row + (W + 1) * GROUP]);
                    return out;
                }
                for (q, x) in out.iter_mut().enumerate() {
                    *x = lane_sum(&acc[o * row + q * GROUP..o * row + (q + 1) * GROUP]);
                }
                // The acceleration Σφ(−ω²W + (c·Pi + p)/ms) from the lanes' Σφω²W and Σφp.
                let pi = load.pressure_pa[first_output + o * every];
                out[A] = (self.probe_load * pi + out[P]) * self.inv_ms - out[A];
                out
            })
            .collect();
        self.accumulator = acc;
        sums
    }
}

/// The sum of a group's lanes, pairwise in a fixed order (8 + 8, 4 + 4, 2 + 2, 1 + 1): short
/// dependency chains, the same on every CPU.
fn lane_sum(lanes: &[f64]) -> f64 {
    let half: [f64; 8] = std::array::from_fn(|i| lanes[i] + lanes[i + 8]);
    half_lane_sum(&half)
}

/// The sum of [`HALF_GROUP`] lanes in [`lane_sum`]'s order after its first stage.
fn half_lane_sum(half: &[f64]) -> f64 {
    let quarter: [f64; 4] = std::array::from_fn(|i| half[i] + half[i + 4]);
    (quarter[0] + quarter[2]) + (quarter[1] + quarter[3])
}

/// What one group's kernel reads.
pub struct GroupArgs<'a> {
    pub coef: &'a [f64],
    pub weights: &'a [f64],
    /// Pi(t_n) for the steps and the instant after the last (length steps + 1).
    pub pressure_pa: &'a [f64],
    /// Ṗi(t_n) for the steps (NSFD only; empty for the exact scheme).
    pub rate_pa_per_s: &'a [f64],
    pub first_output: usize,
    pub every: usize,
    pub inv_ms: f64,
    /// Whether this is the first group of its part: it writes the output rows, the others add.
    pub first_group: bool,
    /// Only the deflection term φW is written (see [`Blocked::deflection_only`]).
    pub deflection_only: bool,
}

mod kernels;

#[cfg(test)]
mod tests;
