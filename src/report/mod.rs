//! The validation report: `VALIDATION.md`, `checks.csv` and `figures/`, written atomically.

pub mod checks_csv;
pub mod markdown;

use crate::cases::CaseOutput;
use crate::error::HarnessError;
use std::fs;
use std::path::{Path, PathBuf};

/// Files `validate` owns inside the report folder; anything else there (e.g. `TIMING.md`,
/// written by `bench`) is carried over untouched.
pub const OWNED: [&str; 3] = ["VALIDATION.md", "checks.csv", "figures"];

/// The report's files as (relative path, bytes).
pub fn render(outputs: &[CaseOutput]) -> Vec<(PathBuf, Vec<u8>)> {
    let mut files = vec![
        (
            PathBuf::from("VALIDATION.md"),
            markdown::render(outputs).into_bytes(),
        ),
        (
            PathBuf::from("checks.csv"),
            checks_csv::render(outputs).into_bytes(),
        ),
    ];
    for o in outputs {
        for f in &o.figures {
            files.push((
                Path::new("figures").join(&f.file_name),
                f.svg.clone().into_bytes(),
            ));
        }
    }
    files
}

fn write_error(path: &Path, e: std::io::Error) -> HarnessError {
    HarnessError::Write {
        path: path.to_path_buf(),
        reason: e.to_string(),
    }
}

/// Write `files` as the folder `dir`: everything goes to a temporary sibling first, which then
/// replaces `dir` by rename, so an interrupted run leaves the previous report intact.
pub fn write_atomic(dir: &Path, files: &[(PathBuf, Vec<u8>)]) -> Result<(), HarnessError> {
    let parent = match dir.parent() {
        Some(p) if !p.as_os_str().is_empty() => p.to_path_buf(),
        _ => PathBuf::from("."),
    };
    let name = dir
        .file_name()
        .ok_or_else(|| HarnessError::Write {
            path: dir.to_path_buf(),
            reason: "the output path has no folder name".into(),
        })?
        .to_string_lossy()
        .to_string();
    fs::create_dir_all(&parent).map_err(|e| write_error(&parent, e))?;
    // Leftovers of interrupted runs (their process is gone) are removed first.
    if let Ok(entries) = fs::read_dir(&parent) {
        for entry in entries.flatten() {
            let n = entry.file_name().to_string_lossy().to_string();
            let leftover = n
                .strip_prefix(&format!(".{name}.tmp-"))
                .or_else(|| n.strip_prefix(&format!(".{name}.old-")));
            // A folder of a process still running (another `validate`) is left alone.
            let running = leftover
                .and_then(|pid| pid.parse::<u32>().ok())
                .is_some_and(|pid| {
                    pid != std::process::id() && Path::new(&format!("/proc/{pid}")).exists()
                });
            if leftover.is_some() && !running {
                let _ = fs::remove_dir_all(entry.path());
            }
        }
    }
    let staging = parent.join(format!(".{name}.tmp-{}", std::process::id()));
    let retired = parent.join(format!(".{name}.old-{}", std::process::id()));
    if staging.exists() {
        fs::remove_dir_all(&staging).map_err(|e| write_error(&staging, e))?;
    }
    fs::create_dir_all(&staging).map_err(|e| write_error(&staging, e))?;
    for (rel, bytes) in files {
        let path = staging.join(rel);
        if let Some(p) = path.parent() {
            fs::create_dir_all(p).map_err(|e| write_error(p, e))?;
        }
        fs::write(&path, bytes).map_err(|e| write_error(&path, e))?;
    }
    // Test hook: pause before the swap so a test can kill the process mid-write.
    if let Some(ms) = std::env::var("UNDEX_DAA_TEST_PAUSE_BEFORE_RENAME_MS")
        .ok()
        .and_then(|v| v.parse::<u64>().ok())
    {
        std::thread::sleep(std::time::Duration::from_millis(ms));
    }
    if dir.is_dir() {
        // Carry over what validate does not own.
        for entry in fs::read_dir(dir).map_err(|e| write_error(dir, e))? {
            let entry = entry.map_err(|e| write_error(dir, e))?;
            let file_name = entry.file_name();
            if OWNED.iter().any(|o| file_name == *o) {
                continue;
            }
            let target = staging.join(&file_name);
            if entry.path().is_file() {
                fs::copy(entry.path(), &target).map_err(|e| write_error(&target, e))?;
            }
        }
        fs::rename(dir, &retired).map_err(|e| write_error(dir, e))?;
        fs::rename(&staging, dir).map_err(|e| write_error(dir, e))?;
        fs::remove_dir_all(&retired).map_err(|e| write_error(&retired, e))?;
    } else {
        fs::rename(&staging, dir).map_err(|e| write_error(dir, e))?;
    }
    Ok(())
}

/// Write one file atomically (temporary sibling, then rename).
pub fn write_file_atomic(path: &Path, bytes: &[u8]) -> Result<(), HarnessError> {
    let tmp = path.with_extension(format!("tmp-{}", std::process::id()));
    fs::write(&tmp, bytes).map_err(|e| write_error(&tmp, e))?;
    fs::rename(&tmp, path).map_err(|e| write_error(path, e))
}
