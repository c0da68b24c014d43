//! The last few results of a pure, expensive computation, kept for the process: the modal
//! added-mass matrix and the exact-acoustics kernels depend only on the fluid, the plate's size
//! and the modes, and several cases of `validate` ask for the same ones.

use std::sync::{Arc, Mutex, OnceLock};

/// Up to `capacity` (key, value) pairs, the oldest dropped first.
pub struct Recent<K, V> {
    entries: Mutex<Vec<(K, Arc<OnceLock<V>>)>>,
    capacity: usize,
}

impl<K: PartialEq, V: Clone> Recent<K, V> {
    pub const fn new(capacity: usize) -> Recent<K, V> {
        Recent {
            entries: Mutex::new(Vec::new()),
            capacity,
        }
    }

    /// The kept value of `key`, or `compute()` (kept). A second thread asking for a key being
    /// computed waits for that value instead of computing it again.
    pub fn get_or_compute(&self, key: K, compute: impl FnOnce() -> V) -> V {
        let cell = {
            // A poisoned lock only means another thread panicked while holding it; the list
            // is whole at every unlock.
            let mut entries = self.entries.lock().unwrap_or_else(|e| e.into_inner());
            match entries.iter().find(|(k, _)| *k == key) {
                Some((_, cell)) => Arc::clone(cell),
                None => {
                    if entries.len() >= self.capacity {
                        entries.remove(0);
                    }
                    let cell = Arc::new(OnceLock::new());
                    entries.push((key, Arc::clone(&cell)));
                    cell
                }
            }
        };
        cell.get_or_init(compute).clone()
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
