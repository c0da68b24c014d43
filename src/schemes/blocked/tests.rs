use super::*;
use crate::schemes::{Incident, ModalStates, Scheme, Stepper};

fn block_load(system: &ModalSystem, dt: f64, steps: usize) -> BlockLoad {
    let pressure_pa: Vec<f64> = (0..=steps)
        .map(|n| system.wave.pressure_pa(n as f64 * dt))
        .collect();
    let rate_pa_per_s = (0..steps)
        .map(|n| Incident::at(system, n as f64 * dt).rate_pa_per_s)
        .collect();
    BlockLoad {
        pressure_pa,
        rate_pa_per_s,
    }
}

/// Per mode, the blocked loops are the mode-by-mode steppers to the bit, with a full and a
/// padded last group (144 and 36 modes), whole and split in two parts (two threads).
#[test]
fn blocked_states_are_the_steppers_states_bit_for_bit() {
    let paper = crate::paper::Paper::bundled().unwrap();
    let thick = paper.table5_system(paper.table5_workload("thick_cfrp").unwrap());
    let steel = crate::model::daa1::ModalSystem::plate(
        crate::model::fluid::Fluid::SEA_WATER,
        crate::paper::steel_step_wave(),
        &paper.steel_plate(crate::paper::THICK_SIDE_M),
        6,
        crate::model::fluid::added_mass::AddedMassModel::Greenspon,
    );
    let dt = 1e-7;
    let steps = 3000;
    for system in [&thick, &steel] {
        for scheme in [Scheme::Nsfd, Scheme::Exact] {
            let mut stepper = Stepper::new(scheme, system, dt);
            let mut blocked = match &stepper {
                Stepper::Nsfd(s) => Blocked::from_nsfd(system, s),
                Stepper::Exact(s) => Blocked::from_exact(system, s),
                _ => unreachable!(),
            };
            let mut two = blocked.clone().split(2);
            let mut st = ModalStates::initial(system);
            for n in 0..steps {
                stepper.step(system, &mut st, n as f64 * dt);
            }
            let load = block_load(system, dt, steps);
            let one_thread = blocked.advance(&load, 7, 7);
            // Two parts, as two threads run them: their sums added in part order.
            let mut two_threads = two[0].advance(&load, 7, 7);
            for part in &mut two[1..] {
                for (t, p) in two_threads.iter_mut().zip(part.advance(&load, 7, 7)) {
                    for (x, y) in t.iter_mut().zip(p) {
                        *x += y;
                    }
                }
            }
            let states = blocked.modal_states();
            assert_eq!(
                states[0],
                st.w_m,
                "{scheme:?}, {} modes: W",
                system.modes.len()
            );
            assert_eq!(states[1], st.v_m_per_s, "{scheme:?}: V");
            assert_eq!(states[2], st.p_pa, "{scheme:?}: p");
            // At least MIN_GROUPS_PER_THREAD groups a part: 9 groups split, 3 do not.
            let expected = if blocked.groups() >= 2 * MIN_GROUPS_PER_THREAD {
                2
            } else {
                1
            };
            assert_eq!(two.len(), expected);
            let parts: Vec<Vec<Vec<f64>>> = two.iter().map(|b| b.modal_states()).collect();
            for (r, row) in states.iter().enumerate() {
                let joined: Vec<f64> = parts.iter().flat_map(|p| p[r].clone()).collect();
                assert_eq!(&joined, row, "{scheme:?}: two parts, state row {r}");
            }
            assert_eq!(one_thread.len(), steps / 7);
            // The sums differ by their order only: rounding, against each quantity's
            // largest value (the acceleration sums cancel large terms).
            for q in 0..OUTPUT_TERMS {
                let scale = one_thread.iter().map(|o| o[q].abs()).fold(0.0, f64::max);
                for (a, b) in one_thread.iter().zip(&two_threads) {
                    assert!((a[q] - b[q]).abs() <= 1e-12 * scale, "{} vs {}", a[q], b[q]);
                }
            }
        }
    }
}

/// Every kernel this CPU can run (scalar, AVX2, AVX-512) gives the same states and sums to
/// the bit.
#[test]
fn every_instruction_set_gives_the_same_bits() {
    let paper = crate::paper::Paper::bundled().unwrap();
    let system = paper.table5_system(paper.table5_workload("thick_cfrp").unwrap());
    let dt = 1e-7;
    let steps = 500;
    let load = block_load(&system, dt, steps);
    for scheme in [Scheme::Nsfd, Scheme::Exact] {
        let stepper = Stepper::new(scheme, &system, dt);
        let blocked = match &stepper {
            Stepper::Nsfd(s) => Blocked::from_nsfd(&system, s),
            Stepper::Exact(s) => Blocked::from_exact(&system, s),
            _ => unreachable!(),
        };
        let nsfd = scheme == Scheme::Nsfd;
        let (nc, ns) = (blocked.kind.coefficients(), blocked.kind.states());
        let args = GroupArgs {
            coef: &blocked.coef[..nc * GROUP],
            weights: &blocked.weights[..4 * GROUP],
            pressure_pa: &load.pressure_pa,
            rate_pa_per_s: &load.rate_pa_per_s,
            first_output: 10,
            every: 10,
            inv_ms: blocked.inv_ms,
            first_group: true,
            deflection_only: false,
        };
        // The states, the output rows and (the `true` instances) the per-step φW rows.
        type Kernel<'k> = &'k dyn Fn(&mut [f64], &mut [f64], &mut [f64]);
        let run = |f: Kernel, step_rows: bool| {
            let mut st = blocked.state[..ns * GROUP].to_vec();
            let mut acc = vec![0.0; steps / 10 * OUTPUT_TERMS * GROUP];
            let mut rows = vec![0.0; if step_rows { steps * HALF_GROUP } else { 0 }];
            f(&mut st, &mut acc, &mut rows);
            (st, acc, rows)
        };
        for step_rows in [false, true] {
            // SAFETY: scalar code runs anywhere.
            let scalar = if step_rows {
                run(
                    &|st, acc, r| unsafe {
                        kernels::run_lanes::<f64, GROUP, true>(nsfd, &args, st, acc, r)
                    },
                    true,
                )
            } else {
                run(
                    &|st, acc, r| unsafe {
                        kernels::run_lanes::<f64, GROUP, false>(nsfd, &args, st, acc, r)
                    },
                    false,
                )
            };
            #[cfg(target_arch = "x86_64")]
            {
                if std::arch::is_x86_feature_detected!("avx2") {
                    // SAFETY: detected.
                    let avx2 = if step_rows {
                        run(
                            &|st, acc, r| unsafe {
                                kernels::x86::run_avx2::<true>(nsfd, &args, st, acc, r)
                            },
                            true,
                        )
                    } else {
                        run(
                            &|st, acc, r| unsafe {
                                kernels::x86::run_avx2::<false>(nsfd, &args, st, acc, r)
                            },
                            false,
                        )
                    };
                    assert_eq!(avx2, scalar, "{scheme:?}: AVX2, step rows {step_rows}");
                }
                if std::arch::is_x86_feature_detected!("avx512f") {
                    // SAFETY: detected.
                    let avx512 = if step_rows {
                        run(
                            &|st, acc, r| unsafe {
                                kernels::x86::run_avx512::<true>(nsfd, &args, st, acc, r)
                            },
                            true,
                        )
                    } else {
                        run(
                            &|st, acc, r| unsafe {
                                kernels::x86::run_avx512::<false>(nsfd, &args, st, acc, r)
                            },
                            false,
                        )
                    };
                    assert_eq!(avx512, scalar, "{scheme:?}: AVX-512, step rows {step_rows}");
                }
            }
            assert!(scalar.0.iter().any(|&x| x != 0.0));
            if step_rows {
                // At each output, the step's row is the output's φW lanes paired (l, l + 8).
                for o in 0..steps / 10 {
                    let step = 10 * (o + 1) - 1;
                    let out = &scalar.1[o * OUTPUT_TERMS * GROUP + W * GROUP..];
                    let paired: Vec<f64> = (0..HALF_GROUP).map(|l| out[l] + out[l + 8]).collect();
                    assert_eq!(
                        paired,
                        scalar.2[step * HALF_GROUP..(step + 1) * HALF_GROUP],
                        "{scheme:?}: output {o}"
                    );
                }
            }
        }
    }
}
