//! The group kernels, generic over a vector of lanes ([`Lanes`]); the widest the CPU has is
//! picked at run time. A vector of lanes is a [`Real`], so each lane runs the scalar scheme's
//! own per-mode update ([`crate::schemes::nsfd::update`], [`crate::schemes::exact::update`]):
//! the formulas have one source, and the operation counts of [`crate::schemes::real::count`]
//! are those of every lane.
use super::{A, ENERGY, GROUP, GroupArgs, HALF_GROUP, OUTPUT_TERMS, P, V, W};
use crate::schemes::nsfd::{ModeCoefficients, ModeState};
use crate::schemes::real::Real;

/// A vector of `L` f64 lanes: the lane-wise arithmetic of [`Real`], and loads, stores and splats.
pub trait Lanes: Real {
    const L: usize;
    /// # Safety
    /// `p` points to `L` readable f64, and the CPU has the vector's instructions.
    unsafe fn load(p: *const f64) -> Self;
    /// # Safety
    /// `p` points to `L` writable f64, and the CPU has the vector's instructions.
    unsafe fn store(self, p: *mut f64);
    /// # Safety
    /// The CPU has the vector's instructions.
    unsafe fn splat(x: f64) -> Self;
}

impl Lanes for f64 {
    const L: usize = 1;
    #[inline(always)]
    unsafe fn load(p: *const f64) -> f64 {
        unsafe { *p }
    }
    #[inline(always)]
    unsafe fn store(self, p: *mut f64) {
        unsafe { *p = self }
    }
    #[inline(always)]
    unsafe fn splat(x: f64) -> f64 {
        x
    }
}

#[cfg(target_arch = "x86_64")]
pub(super) mod x86 {
    use super::Lanes;
    use crate::schemes::real::Real;
    use std::arch::x86_64::*;
    use std::ops::{Add, Div, Mul, Neg, Sub};

    /// One x86 vector of f64 lanes with the arithmetic of [`Real`], from its intrinsics.
    ///
    /// A value is made only by the unsafe [`Lanes::load`] and [`Lanes::splat`], whose callers
    /// promise the CPU has the instructions, and only inside the `#[target_feature]` kernels
    /// below (after `is_x86_feature_detected!`); so holding one proves the instructions are
    /// there, and its arithmetic is safe.
    macro_rules! lanes {
        ($name:ident, $t:ty, $l:expr, $load:ident, $store:ident, $set1:ident,
         $mul:ident, $add:ident, $sub:ident, $div:ident) => {
            #[derive(Clone, Copy)]
            pub struct $name($t);
            impl Add for $name {
                type Output = $name;
                #[inline(always)]
                fn add(self, o: $name) -> $name {
                    // SAFETY: a value exists only where the CPU has the instructions (above).
                    $name(unsafe { $add(self.0, o.0) })
                }
            }
            impl Sub for $name {
                type Output = $name;
                #[inline(always)]
                fn sub(self, o: $name) -> $name {
                    // SAFETY: as for `add`.
                    $name(unsafe { $sub(self.0, o.0) })
                }
            }
            impl Mul for $name {
                type Output = $name;
                #[inline(always)]
                fn mul(self, o: $name) -> $name {
                    // SAFETY: as for `add`.
                    $name(unsafe { $mul(self.0, o.0) })
                }
            }
            impl Div for $name {
                type Output = $name;
                #[inline(always)]
                fn div(self, o: $name) -> $name {
                    // SAFETY: as for `add`.
                    $name(unsafe { $div(self.0, o.0) })
                }
            }
            impl Neg for $name {
                type Output = $name;
                #[inline(always)]
                fn neg(self) -> $name {
                    // SAFETY: as for `add`. (−0) − x is −x exactly, zeros included.
                    $name(unsafe { $sub($set1(-0.0), self.0) })
                }
            }
            impl Real for $name {}
            impl Lanes for $name {
                const L: usize = $l;
                #[inline(always)]
                unsafe fn load(p: *const f64) -> $name {
                    unsafe { $name($load(p)) }
                }
                #[inline(always)]
                unsafe fn store(self, p: *mut f64) {
                    unsafe { $store(p, self.0) }
                }
                #[inline(always)]
                unsafe fn splat(x: f64) -> $name {
                    unsafe { $name($set1(x)) }
                }
            }
        };
    }
    lanes!(
        F64x4,
        __m256d,
        4,
        _mm256_loadu_pd,
        _mm256_storeu_pd,
        _mm256_set1_pd,
        _mm256_mul_pd,
        _mm256_add_pd,
        _mm256_sub_pd,
        _mm256_div_pd
    );
    lanes!(
        F64x8,
        __m512d,
        8,
        _mm512_loadu_pd,
        _mm512_storeu_pd,
        _mm512_set1_pd,
        _mm512_mul_pd,
        _mm512_add_pd,
        _mm512_sub_pd,
        _mm512_div_pd
    );

    #[target_feature(enable = "avx512f")]
    pub unsafe fn run_avx512<const STEPS: bool>(
        nsfd: bool,
        a: &super::GroupArgs,
        st: &mut [f64],
        acc: &mut [f64],
        step_rows: &mut [f64],
    ) {
        unsafe { super::run_lanes::<F64x8, 2, STEPS>(nsfd, a, st, acc, step_rows) }
    }

    #[target_feature(enable = "avx2")]
    pub unsafe fn run_avx2<const STEPS: bool>(
        nsfd: bool,
        a: &super::GroupArgs,
        st: &mut [f64],
        acc: &mut [f64],
        step_rows: &mut [f64],
    ) {
        unsafe { super::run_lanes::<F64x4, 4, STEPS>(nsfd, a, st, acc, step_rows) }
    }
}

/// One group through one block, on the widest vectors the CPU has.
///
/// With `step_rows` non-empty, each step's φW lanes are also written (first group) or added
/// to its row of `step_rows` (one row of [`HALF_GROUP`] lanes per step).
pub fn run(nsfd: bool, args: &GroupArgs, st: &mut [f64], acc: &mut [f64], step_rows: &mut [f64]) {
    #[cfg(target_arch = "x86_64")]
    {
        if std::arch::is_x86_feature_detected!("avx512f") {
            // SAFETY: the CPU has AVX-512F; the slices hold a whole group (checked below).
            return unsafe {
                if step_rows.is_empty() {
                    x86::run_avx512::<false>(nsfd, args, st, acc, step_rows)
                } else {
                    x86::run_avx512::<true>(nsfd, args, st, acc, step_rows)
                }
            };
        }
        if std::arch::is_x86_feature_detected!("avx2") {
            // SAFETY: the CPU has AVX2.
            return unsafe {
                if step_rows.is_empty() {
                    x86::run_avx2::<false>(nsfd, args, st, acc, step_rows)
                } else {
                    x86::run_avx2::<true>(nsfd, args, st, acc, step_rows)
                }
            };
        }
    }
    // SAFETY: plain scalar loads and stores within the checked slices.
    unsafe {
        if step_rows.is_empty() {
            run_lanes::<f64, GROUP, false>(nsfd, args, st, acc, step_rows)
        } else {
            run_lanes::<f64, GROUP, true>(nsfd, args, st, acc, step_rows)
        }
    }
}

/// The kernel: `K` vectors of `T::L` lanes (K·L = [`GROUP`]); with `STEPS`, each step's
/// φW lanes also go to its row of `step_rows` (a separate instance: the loops without it
/// are unchanged).
///
/// # Safety
/// The CPU has `T`'s instructions.
#[inline(always)]
pub unsafe fn run_lanes<T: Lanes, const K: usize, const STEPS: bool>(
    nsfd: bool,
    a: &GroupArgs,
    st: &mut [f64],
    acc: &mut [f64],
    step_rows: &mut [f64],
) {
    assert_eq!(K * T::L, GROUP);
    let (nc, ns) = if nsfd { (9, 4) } else { (12, 3) };
    assert!(a.coef.len() >= nc * GROUP && st.len() >= ns * GROUP);
    assert!(a.weights.len() >= 4 * GROUP);
    let steps = a.pressure_pa.len() - 1;
    let outputs = if a.first_output > steps {
        0
    } else {
        (steps - a.first_output) / a.every + 1
    };
    assert!(acc.len() >= outputs * OUTPUT_TERMS * GROUP);
    assert!(!nsfd || a.rate_pa_per_s.len() >= steps);
    assert!(!STEPS || step_rows.len() >= steps * HALF_GROUP);
    // SAFETY (for every load and store below): the row offsets are within the slices
    // asserted above.
    unsafe {
        let at = |s: &[f64], row: usize, k: usize| T::load(s.as_ptr().add(row * GROUP + k * T::L));
        let weight = |row: usize, k: usize| at(a.weights, row, k);
        let inv = T::splat(a.inv_ms);
        let rows = step_rows.as_mut_ptr();
        // φW of step `n` (0-based in the block) into its row of HALF_GROUP lanes: lane l
        // takes φW of lanes l and l + 8 of the group (vectors k and k + K/2), the same
        // arithmetic on every instruction set.
        let step_row = |n: usize, w: &[T; K]| {
            for k in 0..K / 2 {
                let x = weight(0, k) * w[k] + weight(0, k + K / 2) * w[k + K / 2];
                let ptr = rows.add(n * HALF_GROUP + k * T::L);
                if a.first_group {
                    x.store(ptr);
                } else {
                    (T::load(ptr) + x).store(ptr);
                }
            }
        };
        if nsfd {
            let c: [ModeCoefficients<T>; K] = std::array::from_fn(|k| {
                let row = |r: usize| at(a.coef, r, k);
                // The rows of `Nsfd::coefficient_rows`, in the order of the struct.
                ModeCoefficients {
                    cos: row(0),
                    sin_over_omega: row(1),
                    one_minus_cos_over_omega_sq: row(2),
                    omega_sin: row(3),
                    omega_sq: row(4),
                    load_over_mass: row(5),
                    decay: row(6),
                    gain_impedance: row(7),
                    gain_load: row(8),
                }
            });
            let mut s: [ModeState<T>; K] = std::array::from_fn(|k| ModeState {
                w: at(st, 0, k),
                v: at(st, 1, k),
                p: at(st, 2, k),
                accel_lagged: at(st, 3, k),
            });
            let (pressure, rate) = (&a.pressure_pa[..steps], &a.rate_pa_per_s[..steps]);
            for (o, (start, end)) in segments(steps, a.first_output, a.every).enumerate() {
                for (j, (&pi, &dpi)) in pressure[start..end]
                    .iter()
                    .zip(&rate[start..end])
                    .enumerate()
                {
                    let pi = T::splat(pi);
                    let dpi = T::splat(dpi);
                    for k in 0..K {
                        crate::schemes::nsfd::update(&c[k], &mut s[k], pi, dpi, inv);
                    }
                    if STEPS {
                        step_row(start + j, &std::array::from_fn(|k| s[k].w));
                    }
                }
                // Each segment but possibly the last ends on an output step.
                if end == a.first_output + o * a.every {
                    for (k, sk) in s.iter().enumerate() {
                        accumulate(acc, o, k, [sk.w, sk.v, sk.p], a, &weight);
                    }
                }
            }
            for (k, sk) in s.iter().enumerate() {
                for (r, x) in [sk.w, sk.v, sk.p, sk.accel_lagged].into_iter().enumerate() {
                    x.store(st.as_mut_ptr().add(r * GROUP + k * T::L));
                }
            }
        } else {
            let c: [[T; 12]; K] =
                std::array::from_fn(|k| std::array::from_fn(|r| at(a.coef, r, k)));
            let mut s: [[T; 3]; K] = std::array::from_fn(|k| std::array::from_fn(|r| at(st, r, k)));
            let pressure = &a.pressure_pa[..steps];
            for (o, (start, end)) in segments(steps, a.first_output, a.every).enumerate() {
                for (j, &q) in pressure[start..end].iter().enumerate() {
                    let q = T::splat(q);
                    for k in 0..K {
                        crate::schemes::exact::update(&c[k], &mut s[k], q);
                    }
                    if STEPS {
                        step_row(start + j, &std::array::from_fn(|k| s[k][0]));
                    }
                }
                if end == a.first_output + o * a.every {
                    for (k, &[w, v, p]) in s.iter().enumerate() {
                        accumulate(acc, o, k, [w, v, p], a, &weight);
                    }
                }
            }
            for (k, sk) in s.iter().enumerate() {
                for (r, x) in sk.iter().enumerate() {
                    x.store(st.as_mut_ptr().add(r * GROUP + k * T::L));
                }
            }
        }
    }
}

/// The block's steps cut at its output steps: (start, end) index ranges of steps, each
/// ending on an output step (1-based: after `first_output`, then every `every` steps) but
/// possibly the last, which ends with the block.
fn segments(
    steps: usize,
    first_output: usize,
    every: usize,
) -> impl Iterator<Item = (usize, usize)> {
    let mut start = 0;
    let mut end = first_output.min(steps);
    std::iter::from_fn(move || {
        if start >= steps {
            return None;
        }
        let segment = (start, end);
        start = end;
        end = (end + every).min(steps);
        Some(segment)
    })
}

/// Write (the first group) or add one vector's output terms at output `o` to the lane
/// accumulators: φW, φV, φp, φω²W (the elastic part of the probe acceleration, which
/// [`super::Blocked::advance`] completes with the load and pressure terms) and e·W².
///
/// # Safety
/// `acc` holds output `o`'s row; the CPU has `T`'s instructions.
#[allow(clippy::too_many_arguments)]
#[inline(always)]
unsafe fn accumulate<T: Lanes>(
    acc: &mut [f64],
    o: usize,
    k: usize,
    [w, v, p]: [T; 3],
    args: &GroupArgs,
    weight: &impl Fn(usize, usize) -> T,
) {
    let (phi, phi_w2, e) = (weight(0, k), weight(1, k), weight(3, k));
    let first_group = args.first_group;
    unsafe {
        let row = o * OUTPUT_TERMS * GROUP;
        if args.deflection_only {
            let ptr = acc.as_mut_ptr().add(row + W * GROUP + k * T::L);
            let x = phi * w;
            if first_group {
                x.store(ptr);
            } else {
                (T::load(ptr) + x).store(ptr);
            }
            return;
        }
        let terms = [
            (W, phi * w),
            (V, phi * v),
            (P, phi * p),
            (A, phi_w2 * w),
            (ENERGY, e * w * w),
        ];
        for (q, x) in terms {
            let ptr = acc.as_mut_ptr().add(row + q * GROUP + k * T::L);
            if first_group {
                x.store(ptr);
            } else {
                (T::load(ptr) + x).store(ptr);
            }
        }
    }
}
