//! The last few results of a pure, expensive computation, kept for the process: the modal
//! added-mass matrix and the exact-acoustics kernels depend only on the fluid, the plate's size
//! and the modes, and several cases of `validate` ask for the same ones.

use std::sync::Mutex;

/// Up to `capacity` (key, value) pairs, the oldest dropped first.
pub struct Recent<K, V> {
    entries: Mutex<Vec<(K, V)>>,
    capacity: usize,
}

impl<K: PartialEq, V: Clone> Recent<K, V> {
    pub const fn new(capacity: usize) -> Recent<K, V> {
        Recent {
            entries: Mutex::new(Vec::new()),
            capacity,
        }
    }

    /// The kept value of `key`, or `compute()` (kept). Two threads asking for the same new key
    /// may both compute it; the value is the same.
    pub fn get_or_compute(&self, key: K, compute: impl FnOnce() -> V) -> V {
        // A poisoned lock only means another thread panicked while holding it; every entry is
        // pushed whole.
        let lock = || self.entries.lock().unwrap_or_else(|e| e.into_inner());
        if let Some((_, v)) = lock().iter().find(|(k, _)| *k == key) {
            return v.clone();
        }
        let value = compute();
        let mut entries = lock();
        if !entries.iter().any(|(k, _)| *k == key) {
            if entries.len() >= self.capacity {
                entries.remove(0);
            }
            entries.push((key, value.clone()));
        }
        value
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::cell::Cell;

    #[test]
    fn a_kept_value_is_not_computed_again_and_the_oldest_goes_first() {
        let recent: Recent<u32, u32> = Recent::new(2);
        let calls = Cell::new(0);
        let square = |x: u32| {
            calls.set(calls.get() + 1);
            x * x
        };
        assert_eq!(recent.get_or_compute(3, || square(3)), 9);
        assert_eq!(recent.get_or_compute(3, || square(3)), 9);
        assert_eq!(calls.get(), 1);
        recent.get_or_compute(4, || square(4));
        recent.get_or_compute(5, || square(5));
        assert_eq!(calls.get(), 3);
        // 3 was dropped for 5; 4 and 5 are kept.
        recent.get_or_compute(4, || square(4));
        assert_eq!(calls.get(), 3);
        recent.get_or_compute(3, || square(3));
        assert_eq!(calls.get(), 4);
    }
}
