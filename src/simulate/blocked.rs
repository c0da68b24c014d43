//! [`super::run`] on the blocked step loops of [`crate::schemes::blocked`] (NSFD and the exact
//! scheme of an uncoupled system without cavitation or extra probes): blocks of
//! [`super::POLL_EVERY_STEPS`] steps, each group of modes through a whole block at a time,
//! outputs summed at output steps only, then the samples handed on in order; the interrupt
//! flag, the finiteness guard and the progress callback are polled after every block.
//!
//! With several threads the groups are split into parts ([`Blocked::split`]); one worker thread
//! per part after the first lives for the whole run, receives each block's load on a channel
//! and sends back its part's output sums, which are added in part order (so a run's outputs
//! depend on the thread count only by the rounding of that order; the modal states not at all).

use super::output_interval::TurnWatch;
use super::record::Recorder;
use super::{RunSummary, Sample, SimulationError, Solver};
use crate::model::daa1::ModalSystem;
use crate::schemes::blocked::{A, BlockLoad, Blocked, ENERGY, OUTPUT_TERMS, P, V, W};
use crate::schemes::exact::Exact;
use std::sync::Arc;
use std::sync::mpsc::{Receiver, Sender, channel};

/// What a worker receives per block: the load, the first output step, the output interval.
type Job = (Arc<BlockLoad>, usize, usize);
/// What it sends back: its part's output sums, its per-step probe deflections (empty when every
/// step is an output) and its first non-finite state, if any.
type Done = (Vec<[f64; OUTPUT_TERMS]>, Vec<f64>, Option<f64>);

pub(super) fn run<F>(
    system: &ModalSystem,
    solver: &Solver,
    blocked: Blocked,
    mut rec: Recorder<'_, F>,
) -> Result<RunSummary, SimulationError>
where
    F: FnMut(&Sample, &[f64], &[f64]) -> std::io::Result<()>,
{
    let threads = rec.control().threads;
    // With outputs less often than every step, the probe deflection of every step too: the
    // peak |w| is a result over the Δt grid, whatever the output interval.
    let blocked = if solver.output_every > 1 {
        blocked.with_step_deflections()
    } else {
        blocked
    };
    // The whole, kept for a run on this thread alone if a worker cannot be started.
    let whole = (threads > 1).then(|| blocked.clone());
    let mut parts = blocked.split(threads.max(1));
    let mut first = parts.remove(0);
    std::thread::scope(|scope| {
        let wanted = parts.len();
        let workers: Vec<(Sender<Job>, Receiver<Done>)> = parts
            .into_iter()
            .filter_map(|mut part| {
                let (to_worker, jobs) = channel::<Job>();
                let (to_main, from_worker) = channel::<Done>();
                crate::parallel::spawn_scoped(scope, move || {
                    for (load, first_output, every) in jobs {
                        let sums = part.advance(&load, first_output, every);
                        let steps = part.step_deflections().to_vec();
                        if to_main
                            .send((sums, steps, part.first_non_finite()))
                            .is_err()
                        {
                            break;
                        }
                    }
                })
                .ok()
                .map(|_| (to_worker, from_worker))
            })
            .collect();
        if workers.len() < wanted
            && let Some(mut whole) = whole
        {
            // A thread could not be started (the system's limits): the started ones end as
            // their job channels close, and this thread steps every group itself.
            drop(workers);
            return run_blocks(system, solver, &mut whole, &[], &mut rec);
        }
        // The workers end when their job channels close, as `workers` drops at the end.
        run_blocks(system, solver, &mut first, &workers, &mut rec)
    })?;
    Ok(rec.summary)
}

fn run_blocks<F>(
    system: &ModalSystem,
    solver: &Solver,
    first: &mut Blocked,
    workers: &[(Sender<Job>, Receiver<Done>)],
    rec: &mut Recorder<'_, F>,
) -> Result<(), SimulationError>
where
    F: FnMut(&Sample, &[f64], &[f64]) -> std::io::Result<()>,
{
    let steps = rec.summary.steps;
    let dt = solver.time_step_s;
    let every = solver.output_every.max(1);
    let nsfd = first.reads_incident_rate();
    let block = super::POLL_EVERY_STEPS;
    let mut n0 = 0u64;
    while n0 < steps {
        let len = block.min(steps - n0);
        let mut load = BlockLoad::default();
        load.pressure_pa
            .extend((n0..=n0 + len).map(|n| system.wave.pressure_pa(n as f64 * dt)));
        if nsfd {
            // Incident::at: the rate from the pressure at the same instant.
            load.rate_pa_per_s.extend(
                load.pressure_pa[..len as usize]
                    .iter()
                    .map(|&p| system.wave.rate_at_pressure(p)),
            );
        }
        let load = Arc::new(load);
        // The first output step of the block (1-based): the first n0 + j with (n0 + j) % every == 0.
        let first_output = (every - n0 % every) as usize;
        let t_end = (n0 + len) as f64 * dt;
        let lost = || SimulationError::Diverged {
            quantity: "a worker thread's modal states (the thread ended)",
            value: f64::NAN,
            t_s: t_end,
        };
        for (to_worker, _) in workers {
            to_worker
                .send((load.clone(), first_output, every as usize))
                .map_err(|_| lost())?;
        }
        let mut outputs = first.advance(&load, first_output, every as usize);
        let mut step_w = first.step_deflections().to_vec();
        let mut non_finite = first.first_non_finite();
        for (_, from_worker) in workers {
            let (sums, steps, bad) = from_worker.recv().map_err(|_| lost())?;
            for (total, part) in outputs.iter_mut().zip(&sums) {
                for (t, p) in total.iter_mut().zip(part) {
                    *t += p;
                }
            }
            // In part order, as the outputs: at an output step the same bits as its W.
            for (t, p) in step_w.iter_mut().zip(&steps) {
                *t += p;
            }
            non_finite = non_finite.or(bad);
        }
        if let Some(value) = non_finite {
            return Err(SimulationError::Diverged {
                quantity: "a modal state",
                value,
                t_s: t_end,
            });
        }
        // The peak over the block's steps (the outputs' own deflections are among them).
        for (j, w) in step_w.iter().enumerate() {
            rec.step_deflection(*w, (n0 + j as u64 + 1) as f64 * dt)?;
        }
        for (i, o) in outputs.iter().enumerate() {
            let n = n0 + (first_output + i * every as usize) as u64;
            let pi = load.pressure_pa[(n - n0) as usize];
            rec.sums(sample_of(system, o, pi, n as f64 * dt), o[ENERGY])?;
        }
        n0 += len;
        rec.poll(n0, t_end)?;
    }
    Ok(())
}

/// The output sample of one row of [`Blocked::advance`]'s sums at time `t_s`, where the incident
/// pressure is `pi`.
fn sample_of(system: &ModalSystem, o: &[f64; OUTPUT_TERMS], pi: f64, t_s: f64) -> Sample {
    Sample {
        t_s,
        w_m: o[W],
        v_m_per_s: o[V],
        a_m_per_s2: o[A],
        p_total_pa: system.blocked_pressure_factor() * pi + o[P],
        p_scattered_pa: o[P],
    }
}

/// The incident pressure Pi(t_n) for n = `n0`, `n0` + `stride`, …, `count` values.
fn pressures(system: &ModalSystem, dt: f64, n0: u64, stride: u64, count: u64) -> BlockLoad {
    BlockLoad {
        pressure_pa: (0..count)
            .map(|j| system.wave.pressure_pa((n0 + j * stride) as f64 * dt))
            .collect(),
        rate_pa_per_s: Vec::new(),
    }
}

/// Most output intervals [`run_at_output_interval`] keeps for re-stepping at the end (each holds
/// a copy of the modal states).
const MAX_PENDING_INTERVALS: usize = 64;

/// Steps per block of the Δt re-stepping of an interval (see `refine` below): 32 outputs'
/// accumulator rows are 20 kB, the sub-block of [`Blocked::advance`].
const REFINE_BLOCK_STEPS: u64 = 32;

/// An output interval to re-step at Δt: its tangent bound on |w|, its first step and the modal
/// states there.
struct Pending {
    bound: f64,
    first_step: u64,
    start: Vec<f64>,
}

/// [`super::output_interval`] on the blocked loops (the exact scheme of an uncoupled system, no
/// extra probes): the same per-mode states, bit for bit, and the same rule for the intervals
/// that may hold the peak ([`TurnWatch`]); the sums over the modes are taken in the blocked
/// loops' order. The outputs come in chunks of up to [`super::POLL_EVERY_STEPS`] / `every`
/// coarse steps; an interval to re-step starts from the chunk's first state advanced to it (from
/// the chunk's previous candidate on), and is re-stepped at the end only if its bound still
/// reaches the largest |w| found by then.
pub(super) fn run_at_output_interval<F>(
    system: &ModalSystem,
    solver: &Solver,
    fine: Exact,
    coarse: Exact,
    first: Sample,
    mut rec: Recorder<'_, F>,
) -> Result<RunSummary, SimulationError>
where
    F: FnMut(&Sample, &[f64], &[f64]) -> std::io::Result<()>,
{
    let dt = solver.time_step_s;
    let every = solver.output_every;
    let steps = rec.summary.steps;
    let outputs = steps / every;
    let (mut fine, mut coarse) = {
        let blocked = (
            Blocked::from_exact(system, &fine).deflection_only(),
            Blocked::from_exact(system, &coarse),
        );
        drop((fine, coarse));
        blocked
    };
    let mut scratch = coarse.clone();
    let mut watch = TurnWatch::new(&first, dt * every as f64);
    let chunk = (super::POLL_EVERY_STEPS / every).max(1);
    // The fine-grid peak of the `count` steps from n0 on, from the states of `from`, in blocks
    // of at most REFINE_BLOCK_STEPS steps: every step is an output here, and one accumulator
    // row each (640 B) is the memory of a block, so it stays small and is reused (4096-step
    // blocks held 2.6 MB, zeroed at each interval).
    let mut refine = |from: &[f64], n0: u64, count: u64, rec: &mut Recorder<'_, F>| {
        fine.set_states(from);
        let mut done = 0;
        while done < count {
            let len = REFINE_BLOCK_STEPS.min(count - done);
            let first = n0 + done;
            let load = pressures(system, dt, first, 1, len + 1);
            for (j, o) in fine.advance(&load, 1, 1).iter().enumerate() {
                rec.step_deflection(o[W], (first + j as u64 + 1) as f64 * dt)?;
            }
            done += len;
            rec.interrupted((n0 + done) as f64 * dt)?;
        }
        Ok::<(), SimulationError>(())
    };
    // Intervals that may hold the peak, re-stepped once the outputs are all known: only those
    // whose bound still reaches the largest |w| then (the running largest only grows, so an
    // interval skipped this way cannot hold it), in time order.
    let mut pending: Vec<Pending> = Vec::new();
    let mut i0 = 0;
    while i0 < outputs {
        let len = chunk.min(outputs - i0);
        let start = coarse.states().to_vec();
        let load = pressures(system, dt, i0 * every, every, len + 1);
        let sums = coarse.advance(&load, 1, 1);
        // `scratch` follows the chunk at a lag, from its first state: the coarse steps it has
        // taken so far (None: not yet set to the chunk's first state).
        let mut scratch_steps: Option<usize> = None;
        let t_end = ((i0 + len) * every) as f64 * dt;
        if let Some(value) = coarse.first_non_finite() {
            return Err(SimulationError::Diverged {
                quantity: "a modal state",
                value,
                t_s: t_end,
            });
        }
        for (j, o) in sums.iter().enumerate() {
            let i = i0 + j as u64;
            let t_next = ((i + 1) * every) as f64 * dt;
            // The sample checks w, v, a and p for finiteness before anything is written.
            let sample = rec.sums(
                sample_of(system, o, load.pressure_pa[j + 1], t_next),
                o[ENERGY],
            )?;
            let best = rec.summary.peak_abs_deflection_m;
            if let Some(bound) = watch.next(sample.w_m, sample.v_m_per_s)
                && bound >= best
            {
                // The exact state at t_i: the chunk's first state, j coarse steps on (from where
                // `scratch` stands, so a chunk is stepped at most twice whatever its number of
                // candidates; the per-mode states are those of stepping from the start).
                let from = *scratch_steps.get_or_insert_with(|| {
                    scratch.set_states(&start);
                    0
                });
                if j > from {
                    let to_i = BlockLoad {
                        pressure_pa: load.pressure_pa[from..=j].to_vec(),
                        rate_pa_per_s: Vec::new(),
                    };
                    scratch.advance(&to_i, j - from + 1, 1);
                }
                scratch_steps = Some(j);
                pending.retain(|p| p.bound >= best);
                if pending.len() == MAX_PENDING_INTERVALS {
                    // Memory stays bounded: the oldest is re-stepped now.
                    let oldest = pending.remove(0);
                    refine(&oldest.start, oldest.first_step, every, &mut rec)?;
                }
                pending.push(Pending {
                    bound,
                    first_step: i * every,
                    start: scratch.states().to_vec(),
                });
            }
        }
        i0 += len;
        rec.poll(i0 * every, t_end)?;
    }
    for p in pending {
        if p.bound >= rec.summary.peak_abs_deflection_m {
            refine(&p.start, p.first_step, every, &mut rec)?;
        }
    }
    // The steps after the last output (duration not a multiple of the output interval).
    if steps > outputs * every {
        refine(
            coarse.states(),
            outputs * every,
            steps - outputs * every,
            &mut rec,
        )?;
    }
    Ok(rec.summary)
}
