//! One parallel map for the whole crate, and its early-stopping fallible form [`try_map`] (`sweep`'s grid points, `validate`'s cases): items are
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

/// [`map`] of a fallible `f`, stopping early: once an item has failed no further item is
/// started (those under way finish). The error is that of the lowest failing item, as a
/// sequential run would return: every item below a failed one has been started, so the lowest
/// failure is always among those run.
pub fn try_map<T: Send, E: Send>(
    items: usize,
    threads: usize,
    f: &(dyn Fn(usize) -> Result<T, E> + Sync),
) -> Result<Vec<T>, E> {
    let failed = std::sync::atomic::AtomicBool::new(false);
    let results = map(items, threads, &|i| {
        if failed.load(Ordering::Relaxed) {
            return None;
        }
        let r = f(i);
        if r.is_err() {
            failed.store(true, Ordering::Relaxed);
        }
        Some(r)
    });
    let mut out = Vec::with_capacity(items);
    for r in results {
        match r {
            Some(Ok(v)) => out.push(v),
            Some(Err(e)) => return Err(e),
            // Skipped after a failure; a failed item comes before it in item order.
            None => {}
        }
    }
    Ok(out)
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

    #[test]
    fn try_map_returns_the_lowest_failure_and_starts_nothing_after_it() {
        for threads in [1, 2, 7] {
            let started = AtomicUsize::new(0);
            let r: Result<Vec<usize>, usize> = try_map(1000, threads, &|i| {
                started.fetch_add(1, Ordering::Relaxed);
                if i == 3 || i == 5 { Err(i) } else { Ok(i) }
            });
            assert_eq!(r, Err(3), "{threads} threads");
            // At most the items under way when item 3 failed are started after it.
            let n = started.load(Ordering::Relaxed);
            assert!(n <= 4 + threads, "{threads} threads: {n} items started");
        }
        let all: Result<Vec<usize>, ()> = try_map(10, 2, &|i| Ok(i));
        assert_eq!(all, Ok((0..10).collect()));
    }
}
