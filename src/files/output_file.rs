//! One output file written safely (`simulate --out`):
//!
//! - only a regular file is written: a folder, FIFO, socket or device at the path is refused;
//! - a symlink is followed: the file it points to is written and the link itself stays;
//! - an existing file is replaced only if it is a previous output of the same command (its first
//!   line is that command's header, or it is listed in the folder's manifest by the caller);
//! - the bytes go to a temporary file in the same folder (`.NAME.undex-daa-PID-XXXX.tmp`), which
//!   is removed on any error or interrupt and put in place only when complete, so a reader sees
//!   the old file or the whole new one;
//! - the file put in place is the one checked: a previous output is swapped with the new one in
//!   one atomic exchange (Linux), and removed only if it is still ours by the rule that admitted
//!   it when the run began (its first line; for a file known from a manifest, the same device,
//!   inode, modification and creation time), else it is swapped back and the run refused; where
//!   there was no file (or it was removed during the run), the new one is moved in only if none
//!   has appeared meanwhile. Elsewhere than Linux, a plain rename. The exchange is also cheaper:
//!   a rename over a file makes ext4 start writing the new one back at once (`auto_da_alloc`),
//!   0.2-0.6 ms of a 2-3 ms `simulate` here, and an exchange does not;
//! - temporary files left by a killed run (SIGKILL cannot be caught) are removed by the next run
//!   into the same folder: only files with our name pattern, whose process is gone, and whose
//!   first line is the command's header (the proof that a run of ours wrote it).

use super::{OutputError, parent_folder, process_alive};
use std::io::{BufRead, BufReader, Read, Write};
use std::path::{Path, PathBuf};

/// How an existing file at the target is recognised as a previous output of ours.
#[derive(Debug, Clone, Copy)]
pub enum Ownership<'a> {
    /// Ours if its first line is exactly this header.
    FirstLine(&'a str),
    /// Ours if its first line is any header of `family` (the forms of one command's output,
    /// e.g. `simulate` with and without `--stresses`); this run writes `header`.
    FirstLineOf {
        header: &'a str,
        family: &'a [&'a str],
    },
    /// The caller has established that the file is ours (e.g. it is listed in a manifest).
    Known,
}

impl Ownership<'_> {
    /// The header a run writes as its first line, if the rule is a header.
    fn written(&self) -> Option<&str> {
        match self {
            Ownership::FirstLine(header) | Ownership::FirstLineOf { header, .. } => Some(header),
            Ownership::Known => None,
        }
    }

    /// Whether a file with this first line is ours.
    fn is_ours(&self, line: &str) -> bool {
        match self {
            Ownership::FirstLine(header) => line == *header,
            Ownership::FirstLineOf { family, .. } => family.contains(&line),
            Ownership::Known => false,
        }
    }
}

/// A file being written: bytes go to a temporary sibling until [`OutputFile::commit`].
pub struct OutputFile {
    target: PathBuf,
    temp: tempfile::NamedTempFile,
    found: Found,
}

/// What was at the target when the output was prepared.
#[derive(Debug)]
enum Found {
    Nothing,
    /// A previous output, recognised by its first line (this header) or, for
    /// [`Ownership::Known`], by its [`identity`] (Unix; None elsewhere).
    Output {
        header: Option<String>,
        identity: Option<FileIdentity>,
    },
}

/// A file's device and inode numbers, modification time (s, ns) and creation time (where the
/// file system records it): the numbers name it whatever its path, and the times tell it from a
/// later file given the same freed inode, or from itself rewritten since. (Not the
/// status-change time: the exchange itself changes that.)
type FileIdentity = (u64, u64, i64, i64, Option<std::time::SystemTime>);

fn identity(meta: &std::fs::Metadata) -> Option<FileIdentity> {
    #[cfg(unix)]
    {
        use std::os::unix::fs::MetadataExt;
        Some((
            meta.dev(),
            meta.ino(),
            meta.mtime(),
            meta.mtime_nsec(),
            meta.created().ok(),
        ))
    }
    #[cfg(not(unix))]
    {
        let _ = meta;
        None
    }
}

/// Follow a symlink at `path` to the file it names (relative links are resolved against the
/// link's folder); return the path to write.
pub(crate) fn resolve_symlink(path: &Path) -> Result<PathBuf, OutputError> {
    let mut current = path.to_path_buf();
    for _ in 0..40 {
        match std::fs::symlink_metadata(&current) {
            Ok(m) if m.file_type().is_symlink() => {
                let link = std::fs::read_link(&current).map_err(|e| OutputError::write(path, e))?;
                current = if link.is_absolute() {
                    link
                } else {
                    parent_folder(&current).join(link)
                };
            }
            _ => return Ok(current),
        }
    }
    Err(OutputError::refused(
        path,
        "too many levels of symbolic links",
    ))
}

fn first_line(path: &Path) -> Option<String> {
    let f = std::fs::File::open(path).ok()?;
    let mut line = String::new();
    BufReader::new(f.take(4096)).read_line(&mut line).ok()?;
    Some(line.trim_end_matches(['\n', '\r']).to_string())
}

impl OutputFile {
    /// Prepare to write `path`. With [`Ownership::FirstLine`] the header is written at once as
    /// the first line, so a leftover temporary file is recognisable as ours.
    pub fn create(path: &Path, ownership: Ownership) -> Result<OutputFile, OutputError> {
        let target = resolve_symlink(path)?;
        let found = match std::fs::symlink_metadata(&target) {
            Ok(meta) => {
                if !meta.is_file() {
                    let kind = if meta.is_dir() {
                        "a folder"
                    } else {
                        "not a regular file (a FIFO, socket or device)"
                    };
                    return Err(OutputError::refused(
                        &target,
                        format!("is {kind}: refusing to write there; give the path of a file"),
                    ));
                }
                let found_line = ownership.written().and_then(|_| first_line(&target));
                if let Some(header) = ownership.written()
                    && !found_line.as_deref().is_some_and(|l| ownership.is_ours(l))
                {
                    return Err(OutputError::refused(
                        &target,
                        format!(
                            "exists and is not an output of this command (its first line is not `{header}`): refusing to replace it; choose another path or remove the file yourself"
                        ),
                    ));
                }
                Found::Output {
                    header: match ownership {
                        Ownership::Known => None,
                        _ => found_line,
                    },
                    identity: identity(&meta),
                }
            }
            Err(e) if e.kind() == std::io::ErrorKind::NotFound => Found::Nothing,
            Err(e) => return Err(OutputError::write(&target, e)),
        };
        let folder = parent_folder(&target);
        let name = target
            .file_name()
            .ok_or_else(|| OutputError::refused(&target, "the path has no file name"))?
            .to_string_lossy()
            .to_string();
        let prefix = temp_prefix(&name, std::process::id());
        if ownership.written().is_some() {
            remove_stale_temps(&folder, &name, &ownership);
        }
        let mode = std::fs::metadata(&target).ok().map(|m| m.permissions());
        let new_file_mode = mode.clone();
        let mut builder = tempfile::Builder::new();
        builder.prefix(&prefix).suffix(".tmp");
        #[cfg(unix)]
        {
            use std::os::unix::fs::PermissionsExt;
            // A new file gets the usual 0666 & ~umask; a replaced one keeps its permissions.
            let perms = new_file_mode.unwrap_or_else(|| std::fs::Permissions::from_mode(0o666));
            builder.permissions(perms);
        }
        let mut temp = builder
            .tempfile_in(&folder)
            .map_err(|e| OutputError::write(&folder, e))?;
        super::interrupt::register_temporary(temp.path());
        if let Some(perms) = mode {
            // Exactly the replaced file's permissions (the umask applied at creation).
            std::fs::set_permissions(temp.path(), perms)
                .map_err(|e| OutputError::write(temp.path(), e))?;
        }
        if let Some(header) = ownership.written() {
            // One write (`writeln!` on the unbuffered file made two system calls).
            temp.as_file_mut()
                .write_all(format!("{header}\n").as_bytes())
                .map_err(|e| OutputError::write(&target, e))?;
        }
        Ok(OutputFile {
            target,
            temp,
            found,
        })
    }

    /// The file that will be written.
    pub fn target(&self) -> &Path {
        &self.target
    }

    /// Finish: flush, and put the temporary file in place of the target (module doc): swapped
    /// with the previous output that was checked, or moved in where there was none. Refused,
    /// with the target left as it is, if another file has taken its place during the run.
    pub fn commit(self) -> Result<PathBuf, OutputError> {
        let placed = self.put_in_place()?;
        super::interrupt::note_written(&placed);
        Ok(placed)
    }

    fn put_in_place(mut self) -> Result<PathBuf, OutputError> {
        self.temp
            .as_file_mut()
            .flush()
            .map_err(|e| OutputError::write(&self.target, e))?;
        super::test_pause("output_complete");
        let _swap = super::interrupt::Critical::enter();
        super::interrupt::unregister_temporary(self.temp.path());
        let target = self.target.clone();
        let Found::Output {
            header,
            identity: checked,
        } = self.found
        else {
            return put_new(self.temp, target);
        };
        let exchanged = match super::exchange(self.temp.path(), &target) {
            Ok(exchanged) => exchanged,
            // The earlier output was removed during the run: the path is free again.
            Err(e) if e.kind() == std::io::ErrorKind::NotFound => {
                return put_new(self.temp, target);
            }
            Err(e) => return Err(OutputError::write(&target, e)),
        };
        if !exchanged {
            // No exchange on this system or file system: a plain rename over the target.
            self.temp
                .persist(&target)
                .map_err(|e| OutputError::write(&target, e.error))?;
            return Ok(target);
        }
        // The temporary name now holds what was at the target. Still ours by the rule that
        // admitted it: its first line, or its identity?
        let swapped_out = self.temp.path();
        let still_ours = std::fs::symlink_metadata(swapped_out).is_ok_and(|m| {
            m.is_file()
                && match &header {
                    Some(header) => first_line(swapped_out).as_ref() == Some(header),
                    None => identity(&m) == checked,
                }
        });
        if !still_ours {
            super::exchange(swapped_out, &target).map_err(|e| OutputError::write(&target, e))?;
            return Err(changed_meanwhile(&target, "was replaced by another file"));
        }
        // The earlier output goes; if its removal fails, the leftover (our name, our header)
        // is removed by the next run into this folder.
        let _ = self.temp.close();
        Ok(target)
    }
}

/// Move `temp` to `target`, which was free when the run began, unless a file has appeared there.
/// Where the no-replace move itself is not possible (tempfile falls back to a hard link, which
/// some file systems, e.g. FAT, do not have), a plain rename, as before this check existed.
fn put_new(temp: tempfile::NamedTempFile, target: PathBuf) -> Result<PathBuf, OutputError> {
    match temp.persist_noclobber(&target) {
        Ok(_) => Ok(target),
        Err(e) if e.error.kind() == std::io::ErrorKind::AlreadyExists => {
            Err(changed_meanwhile(&target, "was created by another process"))
        }
        Err(e) => match e.file.persist(&target) {
            Ok(_) => Ok(target),
            Err(e) => Err(OutputError::write(&target, e.error)),
        },
    }
}

/// The refusal when another file took the target's place during the run.
fn changed_meanwhile(target: &Path, what: &str) -> OutputError {
    OutputError::refused(
        target,
        format!(
            "{what} while this run was writing it: it is left as it is, and the new output was not written (run again)"
        ),
    )
}

impl Write for OutputFile {
    fn write(&mut self, buf: &[u8]) -> std::io::Result<usize> {
        self.temp.as_file_mut().write(buf)
    }
    fn flush(&mut self) -> std::io::Result<()> {
        self.temp.as_file_mut().flush()
    }
}

fn temp_prefix(name: &str, pid: u32) -> String {
    format!("{}{pid}-", temp_stem(name))
}

/// The start of every temporary name for the output `name` (at most 100 bytes of it: see
/// [`super::short_name`]).
fn temp_stem(name: &str) -> String {
    format!(".{}.undex-daa-", super::short_name(name, 100))
}

/// Remove temporary files of killed runs for `name` in `folder` (see the module doc).
fn remove_stale_temps(folder: &Path, name: &str, ownership: &Ownership) {
    let Ok(entries) = std::fs::read_dir(folder) else {
        return;
    };
    let stem = temp_stem(name);
    for entry in entries.flatten() {
        let file_name = entry.file_name().to_string_lossy().to_string();
        let Some(rest) = file_name.strip_prefix(&stem) else {
            continue;
        };
        let Some((pid, tail)) = rest.split_once('-') else {
            continue;
        };
        let Ok(pid) = pid.parse::<u32>() else {
            continue;
        };
        if !tail.ends_with(".tmp") || process_alive(pid) {
            continue;
        }
        let path = entry.path();
        let is_file = std::fs::symlink_metadata(&path).is_ok_and(|m| m.is_file());
        // Proof of being ours: the header, which a run writes as soon as it creates the file.
        // A file without it (even an empty one, as a kill in that instant would leave) is left.
        let ours = first_line(&path).is_some_and(|line| ownership.is_ours(&line));
        if is_file && ours {
            let _ = std::fs::remove_file(&path);
        }
    }
}

#[cfg(test)]
mod tests;
