//! The number type of the per-mode updates. Each scheme writes its update of one mode once,
//! generic over [`Real`]; the step loops run it on `f64`, and [`count`] runs the very
//! same code on [`Tally`], which counts every floating-point operation. That makes "work per
//! step" a count, independent of the machine, where a clock would not be.

use std::cell::Cell;
use std::ops::{Add, Div, Mul, Neg, Sub};

/// Arithmetic the per-mode updates use.
pub trait Real:
    Copy
    + Add<Output = Self>
    + Sub<Output = Self>
    + Mul<Output = Self>
    + Div<Output = Self>
    + Neg<Output = Self>
{
    /// Called by the DAA1 right-hand side ([`super::rk4::rate`]) each time it is evaluated: a
    /// no-op on `f64`; [`Tally`] counts it ([`count`]).
    #[inline(always)]
    fn right_hand_side_evaluated() {}
}

impl Real for f64 {}

/// An `f64` that adds one to its counter for every operation it takes part in.
#[derive(Clone, Copy)]
pub struct Tally<'a> {
    pub value: f64,
    counter: &'a Cell<u64>,
}

impl<'a> Tally<'a> {
    pub fn new(value: f64, counter: &'a Cell<u64>) -> Tally<'a> {
        Tally { value, counter }
    }
    fn result(self, value: f64) -> Tally<'a> {
        self.counter.set(self.counter.get() + 1);
        Tally {
            value,
            counter: self.counter,
        }
    }
}

impl Add for Tally<'_> {
    type Output = Self;
    fn add(self, o: Self) -> Self {
        self.result(self.value + o.value)
    }
}
impl Sub for Tally<'_> {
    type Output = Self;
    fn sub(self, o: Self) -> Self {
        self.result(self.value - o.value)
    }
}
impl Mul for Tally<'_> {
    type Output = Self;
    fn mul(self, o: Self) -> Self {
        self.result(self.value * o.value)
    }
}
impl Div for Tally<'_> {
    type Output = Self;
    fn div(self, o: Self) -> Self {
        self.result(self.value / o.value)
    }
}
impl Neg for Tally<'_> {
    type Output = Self;
    fn neg(self) -> Self {
        self.result(-self.value)
    }
}
impl Real for Tally<'_> {
    fn right_hand_side_evaluated() {
        RIGHT_HAND_SIDES.with(|n| n.set(n.get() + 1));
    }
}

thread_local! {
    /// Right-hand-side evaluations seen by [`count`] on this thread.
    static RIGHT_HAND_SIDES: Cell<u64> = const { Cell::new(0) };
}

/// What one per-mode update did, counted on the very code the step loops run.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Counts {
    /// Floating-point operations.
    pub operations: u64,
    /// Evaluations of the DAA1 right-hand side (Ẇ, V̇, ṗ).
    pub rhs_evaluations: u64,
}

/// The [`Counts`] of `update` (a closure that builds its inputs as [`Tally`] values on the given
/// counter and runs one per-mode update).
pub fn count(update: impl FnOnce(&Cell<u64>)) -> Counts {
    let counter = Cell::new(0);
    RIGHT_HAND_SIDES.with(|n| n.set(0));
    update(&counter);
    Counts {
        operations: counter.get(),
        rhs_evaluations: RIGHT_HAND_SIDES.with(|n| n.get()),
    }
}
