//! One parallel map for the whole crate (`sweep`'s grid points, `validate`'s cases): items are
//! taken in turn from a shared counter by up to `threads` scoped threads, and the results come
//! back in item order whatever the scheduling. A thread that cannot be started (the system's
//! limit on threads or memory) is not an error: the calling thread works through the items
//! itself, so the map always completes, on fewer threads.

use std::sync::atomic::{AtomicUsize, Ordering};

/// `f(i)` for every `i` in `0..items`, on at most `threads` threads (the caller's among them),
/// in item order. `f` is called exactly once per item.
pub fn map<T: Send>(items: usize, threads: usize, f: &(dyn Fn(usize) -> T + Sync)) -> Vec<T> {
    let threads = threads.clamp(1, items.max(1));
    let next = AtomicUsize::new(0);
    let work = || {
        let mut done = Vec::new();
        loop {
            let i = next.fetch_add(1, Ordering::Relaxed);
            if i >= items {
                break done;
            }
            done.push((i, f(i)));
        }
    };
    let mut results: Vec<Option<T>> = (0..items).map(|_| None).collect();
    std::thread::scope(|scope| {
        // Workers beyond the caller; any that cannot be spawned is simply not there.
        let workers: Vec<_> = (1..threads)
            .filter_map(|_| std::thread::Builder::new().spawn_scoped(scope, work).ok())
            .collect();
        for (i, r) in work() {
            results[i] = Some(r);
        }
        for w in workers {
            match w.join() {
                Ok(done) => {
                    for (i, r) in done {
                        results[i] = Some(r);
                    }
                }
                Err(panic) => std::panic::resume_unwind(panic),
            }
        }
    });
    results
        .into_iter()
        .map(|r| r.expect("every item is taken once from the counter"))
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_item_once_in_order_on_any_thread_count() {
        let calls = AtomicUsize::new(0);
        for threads in [0, 1, 2, 7, 100] {
            calls.store(0, Ordering::Relaxed);
            let out = map(25, threads, &|i| {
                calls.fetch_add(1, Ordering::Relaxed);
                i * i
            });
            assert_eq!(out, (0..25).map(|i| i * i).collect::<Vec<_>>());
            assert_eq!(calls.load(Ordering::Relaxed), 25);
        }
        assert!(map(0, 4, &|i| i).is_empty());
    }
}
