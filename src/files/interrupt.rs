//! Ctrl-C and `kill` (SIGINT, SIGTERM): a flag that long work polls, so it can stop, remove its
//! temporary files and exit with a clear message instead of being cut off mid-write; and a
//! watchdog for the phases that do not poll (a set-up's matrices, an eigenproblem): if the
//! process has not ended [`GRACE`] after the signal, the watchdog waits for any folder swap in
//! progress (`Critical`) to finish, removes the temporary files registered with
//! `register_temporary`, and exits with status 130. So every phase ends within about a
//! second, and what a killed run would leave (a staging folder) is cleaned by the next run.

use std::path::{Path, PathBuf};
use std::sync::Mutex;
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
use std::time::Duration;

static REQUESTED: AtomicBool = AtomicBool::new(false);
/// Folder swaps in progress: the watchdog waits for them.
static CRITICAL: AtomicUsize = AtomicUsize::new(0);
/// Temporary files of the run, removed by the watchdog before it exits.
static TEMPORARY: Mutex<Vec<PathBuf>> = Mutex::new(Vec::new());

/// How long the watchdog lets polled work stop by itself before it ends the process.
pub const GRACE: Duration = Duration::from_millis(600);

/// Route SIGINT and SIGTERM to the flag and start the watchdog (the binary calls this once at
/// start).
pub fn install() {
    for signal in [signal_hook::consts::SIGINT, signal_hook::consts::SIGTERM] {
        // Registration fails only for forbidden signals; these two are allowed.
        let _ = signal_hook::flag::register(signal, &REQUESTED);
    }
    let Ok(mut signals) = signal_hook::iterator::Signals::new([
        signal_hook::consts::SIGINT,
        signal_hook::consts::SIGTERM,
    ]) else {
        return;
    };
    // Without the watchdog (no thread could be started) the polled phases still stop.
    let _ = std::thread::Builder::new()
        .name("interrupt watchdog".into())
        .spawn(move || {
            if signals.forever().next().is_some() {
                REQUESTED.store(true, Ordering::SeqCst);
                std::thread::sleep(GRACE);
                while CRITICAL.load(Ordering::SeqCst) > 0 {
                    std::thread::sleep(Duration::from_millis(5));
                }
                end_interrupted(Ending::Unpolled);
            }
        });
}

/// Outputs put in place whole during this run (a file committed, a folder swapped in).
static WRITTEN: Mutex<Vec<PathBuf>> = Mutex::new(Vec::new());
/// Set by the first of the watchdog and the main thread to end the process after an interrupt.
static ENDING: AtomicBool = AtomicBool::new(false);

/// Where the process was when an interrupt ended it.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Ending {
    /// The watchdog: a phase that does not poll was still running after [`GRACE`].
    Unpolled,
    /// The command had finished: the signal came after its last poll.
    AfterLastPoll,
}

/// End the process after an interrupt, with exit status 130: remove the registered temporary
/// files and say truthfully what is on disk (the outputs put in place whole, or none) and that
/// the run was interrupted. Called by the watchdog and, when a command finished although a
/// signal came after its last poll, by the binary; whichever comes first ends the process.
pub fn end_interrupted(ending: Ending) -> ! {
    if ENDING.swap(true, Ordering::SeqCst) {
        // The other caller is ending the process.
        loop {
            std::thread::park();
        }
    }
    let temporary = TEMPORARY.lock().map(|t| t.clone()).unwrap_or_default();
    for path in temporary {
        let _ = std::fs::remove_file(path);
    }
    let written: Vec<String> = WRITTEN
        .lock()
        .map(|w| w.iter().map(|p| p.display().to_string()).collect())
        .unwrap_or_default();
    let when = match ending {
        Ending::Unpolled => "stopped during a phase that does not poll for interrupts",
        Ending::AfterLastPoll => "the signal came after the command's last check for it",
    };
    let what = match (written.len(), ending) {
        (0, Ending::Unpolled) => "no result is written".to_string(),
        (0, Ending::AfterLastPoll) => "what it printed is complete".to_string(),
        (1, _) => format!("{} is written whole", written[0]),
        _ => format!("{} are written whole", written.join(", ")),
    };
    use std::io::Write as _;
    let _ = writeln!(std::io::stderr(), "error: interrupted: {when}; {what}");
    std::process::exit(130);
}

/// An output is in place, whole (a committed file, a swapped-in folder): what
/// [`end_interrupted`] names.
pub(crate) fn note_written(path: &Path) {
    if let Ok(mut w) = WRITTEN.lock() {
        w.push(path.to_path_buf());
    }
}

/// Whether an interrupt was requested.
pub fn requested() -> bool {
    REQUESTED.load(Ordering::Relaxed)
}

/// The flag itself, set by SIGINT/SIGTERM once [`install`]ed: what the commands hand to the
/// runs they start ([`crate::simulate::RunControl::cancel`]).
pub fn flag() -> &'static AtomicBool {
    &REQUESTED
}

/// A temporary file the watchdog removes if it ends the process.
pub(crate) fn register_temporary(path: &Path) {
    if let Ok(mut t) = TEMPORARY.lock() {
        t.push(path.to_path_buf());
    }
}

/// The file at `path` is no longer temporary (put in place, or removed).
pub(crate) fn unregister_temporary(path: &Path) {
    if let Ok(mut t) = TEMPORARY.lock() {
        t.retain(|p| p != path);
    }
}

/// While alive, the watchdog does not end the process (a folder swap: carried entries in the
/// staging folder, the exchange, the give-back).
pub(crate) struct Critical;

impl Critical {
    pub(crate) fn enter() -> Critical {
        CRITICAL.fetch_add(1, Ordering::SeqCst);
        Critical
    }
}

impl Drop for Critical {
    fn drop(&mut self) {
        CRITICAL.fetch_sub(1, Ordering::SeqCst);
    }
}
