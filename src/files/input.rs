//! Bounded reading of input files: only regular files (a symlink is followed to one), at most a
//! stated number of bytes, so a FIFO, a device such as `/dev/zero` or a runaway file is refused
//! at once instead of blocking or growing memory.

use crate::error::InputError;
use std::io::Read;
use std::path::Path;

/// Largest scenario file read (bytes): a scenario is a few dozen lines; 1 MiB is generous.
pub const MAX_SCENARIO_BYTES: u64 = 1 << 20;
/// Largest reference or digitized CSV read (bytes): a WebPlotDigitizer export of a dense curve
/// is well under 1 MiB; 16 MiB leaves ample room.
pub const MAX_REFERENCE_BYTES: u64 = 16 << 20;

/// Read `path` as UTF-8 text of at most `max_bytes` bytes.
pub fn read_text(path: &Path, max_bytes: u64) -> Result<String, InputError> {
    let unreadable = |reason: String| InputError::Unreadable {
        file: path.to_path_buf(),
        reason,
    };
    // Open first, without blocking (a FIFO renamed over the path after a check would otherwise
    // hang the open), then check the file that was opened: no race between check and read.
    // `open` follows symlinks: a link to a regular file is fine.
    let file = open_nonblocking(path).map_err(|e| unreadable(e.to_string()))?;
    let meta = file.metadata().map_err(|e| unreadable(e.to_string()))?;
    if !meta.is_file() {
        let kind = if meta.is_dir() {
            "a folder"
        } else {
            "not a regular file (a FIFO, socket or device)"
        };
        return Err(unreadable(format!("it is {kind}; expected a regular file")));
    }
    if meta.len() > max_bytes {
        return Err(unreadable(format!(
            "{} bytes is larger than the {max_bytes}-byte limit for this kind of file",
            meta.len()
        )));
    }
    // The file may grow between the size check and the read: read one byte past the limit.
    let mut bytes = Vec::with_capacity(meta.len() as usize);
    file.take(max_bytes + 1)
        .read_to_end(&mut bytes)
        .map_err(|e| unreadable(e.to_string()))?;
    if bytes.len() as u64 > max_bytes {
        return Err(unreadable(format!(
            "larger than the {max_bytes}-byte limit for this kind of file"
        )));
    }
    String::from_utf8(bytes).map_err(|e| {
        unreadable(format!(
            "not UTF-8 text (invalid byte at offset {})",
            e.utf8_error().valid_up_to()
        ))
    })
}

/// Open `path` for reading without blocking on a FIFO (`O_NONBLOCK`, which a regular file
/// ignores).
fn open_nonblocking(path: &Path) -> std::io::Result<std::fs::File> {
    let mut options = std::fs::OpenOptions::new();
    options.read(true);
    #[cfg(unix)]
    {
        use std::os::unix::fs::OpenOptionsExt;
        options.custom_flags(rustix::fs::OFlags::NONBLOCK.bits() as i32);
    }
    options.open(path)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn devices_folders_and_oversized_files_are_refused() {
        let e = read_text(Path::new("/dev/zero"), 1024)
            .unwrap_err()
            .to_string();
        assert!(e.contains("not a regular file"), "{e}");
        let dir = tempfile::tempdir().unwrap();
        let e = read_text(dir.path(), 1024).unwrap_err().to_string();
        assert!(e.contains("a folder"), "{e}");
        let big = dir.path().join("big.csv");
        std::fs::write(&big, vec![b'a'; 2000]).unwrap();
        let e = read_text(&big, 1024).unwrap_err().to_string();
        assert!(
            e.contains("2000 bytes") && e.contains("1024-byte limit"),
            "{e}"
        );
        assert_eq!(read_text(&big, 4096).unwrap().len(), 2000);
    }

    /// Issue 23: a FIFO renamed over the path between the check of the path and its blocking
    /// open hung the run. Now the file is opened first, without blocking, and the opened file
    /// is checked: the open of a FIFO with no writer (which a blocking open waits on forever)
    /// returns at once, and the FIFO is refused.
    #[cfg(unix)]
    #[test]
    fn a_fifo_is_refused_without_blocking() {
        let dir = tempfile::tempdir().unwrap();
        let fifo = dir.path().join("s.toml");
        rustix::fs::mkfifoat(
            rustix::fs::CWD,
            &fifo,
            rustix::fs::Mode::from_raw_mode(0o600),
        )
        .unwrap();
        let (tx, rx) = std::sync::mpsc::channel();
        let opened = fifo.clone();
        std::thread::spawn(move || {
            let file = open_nonblocking(&opened).unwrap();
            assert!(!file.metadata().unwrap().is_file());
            let _ = tx.send(read_text(&fifo, 1024).map(|_| ()).unwrap_err().to_string());
        });
        let e = rx
            .recv_timeout(std::time::Duration::from_secs(10))
            .expect("the read of a FIFO returned");
        assert!(e.contains("not a regular file"), "{e}");
    }
}
