//! The commands' bodies: what `undex-daa validate | list | run | simulate | bench | sweep |
//! modes` do, in the library, so that they can be called and tested in-process. The binary
//! (`src/main.rs`, `src/cli.rs`) only parses the command line, hands in standard output and a
//! [`Console`] for standard error, and turns the outcome into an exit status.
//!
//! Every command writes its result to `out` (the binary's checked standard output) and its
//! summary, warnings and progress through the console; files go through [`crate::files`], so
//! nothing of the user's is replaced but the tool's own outputs.

pub mod bench;
pub mod modes;
pub mod simulate;
mod stress_output;
pub mod sweep;
pub mod validate;

/// Where a command talks to its user: lines on standard error and progress indicators.
pub trait Console: Sync {
    /// One line for the user (a summary, a warning, "written to …").
    fn say(&self, line: &str);
    /// A progress indicator of `len` steps, named `what`.
    fn progress(&self, len: u64, what: &str) -> Box<dyn Progress>;
}

/// A progress indicator: [`Progress::set`] as work is done, [`Progress::finish`] to clear it.
pub trait Progress: Send + Sync {
    fn set(&self, done: u64);
    fn finish(&self);
}

/// What a command found, for its exit status.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Outcome {
    /// Done, and (for `validate` and `run`) every check met its expected outcome.
    Done,
    /// Done, but some check did not meet its expected outcome.
    NotAsExpected,
}

/// Write `text` to the command's standard output.
fn print(out: &mut dyn std::io::Write, text: &str) -> anyhow::Result<()> {
    use anyhow::Context;
    out.write_all(text.as_bytes())
        .context("writing to standard output")
}

/// Each warning as a line "warning: …".
fn say_warnings(console: &dyn Console, warnings: &[String]) {
    for w in warnings {
        console.say(&format!("warning: {w}"));
    }
}

/// A console that keeps every line and shows no progress: for tests and for callers that
/// collect a command's messages.
#[derive(Debug, Default)]
pub struct Recorded {
    lines: std::sync::Mutex<Vec<String>>,
}

impl Recorded {
    /// The lines said so far.
    pub fn lines(&self) -> Vec<String> {
        self.lines.lock().map(|l| l.clone()).unwrap_or_default()
    }
}

struct NoProgress;

impl Progress for NoProgress {
    fn set(&self, _done: u64) {}
    fn finish(&self) {}
}

impl Console for Recorded {
    fn say(&self, line: &str) {
        if let Ok(mut lines) = self.lines.lock() {
            lines.push(line.to_string());
        }
    }
    fn progress(&self, _len: u64, _what: &str) -> Box<dyn Progress> {
        Box::new(NoProgress)
    }
}
