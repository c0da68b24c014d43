//! One parallel map for the whole crate, and its early-stopping fallible form [`try_map`] (`sweep`'s grid points, `validate`'s cases): items are
//! taken in turn from a shared counter by up to `threads` scoped threads, and the results come
//! back in item order whatever the scheduling. A thread that cannot be started (the system's
//! limit on threads or memory) is not an error: the calling thread works through the items
//! itself, so the map always completes, on fewer threads.

use std::sync::atomic::{AtomicUsize, Ordering};
use std::thread::{Scope, ScopedJoinHandle};

/// Start a scoped worker thread, as [`std::thread::Builder::spawn_scoped`] does. The one place
/// the crate starts its workers (this map and the blocked step loops of
/// `src/simulate/blocked.rs`), so that a failed start can be injected in tests
/// (`refuse_spawns_on_this_thread`, a test-only hook).
pub fn spawn_scoped<'scope, 'env, F, T>(
    scope: &'scope Scope<'scope, 'env>,
    f: F,
) -> std::io::Result<ScopedJoinHandle<'scope, T>>
where
    F: FnOnce() -> T + Send + 'scope,
    T: Send + 'scope,
{
    #[cfg(test)]
    if SPAWNS_ALLOWED.with(|allowed| {
        let left = allowed.get();
        allowed.set(left.map(|n| n.saturating_sub(1)));
        left == Some(0)
    }) {
        return Err(std::io::Error::other(
            "thread start refused by a test (fault injection)",
        ));
    }
    std::thread::Builder::new().spawn_scoped(scope, f)
}

#[cfg(test)]
thread_local! {
    /// Fault injection: how many more threads this thread may start (none: no limit).
    static SPAWNS_ALLOWED: std::cell::Cell<Option<usize>> = const { std::cell::Cell::new(None) };
}

/// Fault injection for tests: while `f` runs, [`spawn_scoped`] called on this thread starts
/// `allowed` threads and then fails, as when the system's limit on threads is reached.
#[cfg(test)]
pub fn refuse_spawns_on_this_thread<R>(allowed: usize, f: impl FnOnce() -> R) -> R {
    struct Reset;
    impl Drop for Reset {
        fn drop(&mut self) {
            SPAWNS_ALLOWED.with(|a| a.set(None));
        }
    }
    SPAWNS_ALLOWED.with(|a| a.set(Some(allowed)));
    let _reset = Reset;
    f()
}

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
            .filter_map(|_| spawn_scoped(scope, work).ok())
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

    /// Issue 23: a thread that cannot be started is not an error; the caller works through the
    /// items itself. Whether no worker starts or only some do, every item is done once, in order.
    #[test]
    fn a_failed_thread_start_leaves_the_map_complete() {
        for allowed in [0, 1, 2] {
            let caller = std::thread::current().id();
            let on_caller = AtomicUsize::new(0);
            let out = refuse_spawns_on_this_thread(allowed, || {
                map(40, 4, &|i| {
                    if std::thread::current().id() == caller {
                        on_caller.fetch_add(1, Ordering::Relaxed);
                    }
                    i + 1
                })
            });
            assert_eq!(
                out,
                (1..=40).collect::<Vec<_>>(),
                "{allowed} threads allowed"
            );
            if allowed == 0 {
                assert_eq!(on_caller.load(Ordering::Relaxed), 40, "all on the caller");
            }
            let r: Result<Vec<usize>, ()> =
                refuse_spawns_on_this_thread(allowed, || try_map(10, 3, &|i| Ok(i)));
            assert_eq!(r, Ok((0..10).collect()));
        }
        // The injection ends with its closure.
        std::thread::scope(|s| assert!(spawn_scoped(s, || ()).is_ok()));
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
