//! Output folders that the tool owns only in part: `validate --out DIR`, `bench --out DIR` and
//! `sweep --out DIR`.
//!
//! A folder is **ours** when it holds a marker file, `.undex-daa-report` (written by `validate`),
//! `.undex-daa-bench` (by `bench`) or `.undex-daa-sweep` (by `sweep`), each a manifest of the
//! paths that command wrote there. The rules:
//!
//! - a folder that does not exist, or is empty, may be written;
//! - a non-empty folder without a marker is refused (it is somebody's folder);
//! - in a marked folder, a command replaces or removes only the paths its own manifest lists;
//!   everything else (e.g. `TIMING.md` of `bench` for `validate`, a user's notes or sub-folders)
//!   is kept, with its content, permissions and inode; a new output that would need the name of
//!   such an entry is refused; an entry at one of our own names (a symlink put at `sweep.csv`) is
//!   replaced as the entry, never followed;
//! - `--out` may be a symlink to a folder: the folder it points to is written, the link stays.
//!
//! Every command replaces its files as a whole ([`write_folder`]), so that a kill at any moment
//! leaves either the complete old set or the complete new one:
//!
//! ```text
//! 1. stage   .DIR.undex-daa-staging-PID/  ← marker (manifest) first, then every new file
//! 2. carry   each entry of DIR that is not ours: files (and links, FIFOs, …) hard-linked —
//!            the same inode, nothing copied —, sub-folders moved in by rename
//! 3. swap    renameat2(staging, DIR, RENAME_EXCHANGE): one atomic step (Linux)
//! 4. give    the old folder, now at the staging path: an entry the user saved into DIR during
//!    back   1–3 (absent from the new folder, or replaced there since it was carried) is moved
//!            into the new folder
//! 5. retire  remove only the paths of the old manifest and the second links of the user's
//!            files; the marker and the folder only if nothing else is left in it
//! ```
//! A run killed anywhere leaves a staging folder that holds our marker (or, in the instant
//! between its creation and the marker's, an empty one); the next run into the same DIR (and only
//! for a staging folder whose process is gone and which holds one of our markers) gives the
//! user's entries back to DIR before anything else, and removes only manifest paths. A folder
//! named like a staging folder without our marker is never touched, even when empty. Nothing is
//! ever removed recursively. Where the exchange is not supported (non-Linux, or a file system
//! without it), the swap is two renames, and a kill between them leaves DIR absent with both
//! complete sets beside it; the message says so.

use super::{OutputError, parent_folder, process_alive, test_pause};
use std::collections::BTreeSet;
use std::path::{Component, Path, PathBuf};

/// Marker and manifest of a folder written by `validate`.
pub const REPORT_MARKER: &str = ".undex-daa-report";
/// Marker and manifest of a folder written by `bench`.
pub const BENCH_MARKER: &str = ".undex-daa-bench";
/// Marks a folder written by `sweep`.
pub const SWEEP_MARKER: &str = ".undex-daa-sweep";
const MARKERS: [&str; 3] = [REPORT_MARKER, BENCH_MARKER, SWEEP_MARKER];

/// The paths one command wrote into a folder: files, and folders with a trailing `/`.
#[derive(Debug, Clone, Default, PartialEq, Eq)]
pub struct Manifest {
    entries: BTreeSet<String>,
}

fn manifest_header(command: &str) -> String {
    format!(
        "# Written by `undex-daa {command}`: the paths below are its own and it replaces or removes only these.\n# Anything else in this folder is kept as it is.\n"
    )
}

/// A manifest entry must be a plain relative path: no `..`, no root, no `.`.
fn valid_entry(entry: &str) -> bool {
    let p = Path::new(entry.trim_end_matches('/'));
    !entry.is_empty()
        && p.components().all(|c| matches!(c, Component::Normal(_)))
        && p.components().count() > 0
}

impl Manifest {
    /// The manifest of a set of files (relative paths), with every folder they need.
    pub fn of_files(files: &[(PathBuf, Vec<u8>)]) -> Manifest {
        let mut entries = BTreeSet::new();
        for (rel, _) in files {
            entries.insert(slash(rel));
            let mut parent = rel.parent();
            while let Some(p) = parent.filter(|p| !p.as_os_str().is_empty()) {
                entries.insert(format!("{}/", slash(p)));
                parent = p.parent();
            }
        }
        Manifest { entries }
    }

    fn contains(&self, rel: &Path, is_dir: bool) -> bool {
        let key = if is_dir {
            format!("{}/", slash(rel))
        } else {
            slash(rel)
        };
        self.entries.contains(&key)
    }

    /// Any form of the path (file or folder).
    fn names(&self, rel: &Path) -> bool {
        self.contains(rel, false) || self.contains(rel, true)
    }

    pub fn render(&self, command: &str) -> String {
        let mut text = manifest_header(command);
        for e in &self.entries {
            text.push_str(e);
            text.push('\n');
        }
        text
    }

    fn parse(path: &Path, text: &str) -> Result<Manifest, OutputError> {
        let mut entries = BTreeSet::new();
        for line in text.lines().map(str::trim) {
            if line.is_empty() || line.starts_with('#') {
                continue;
            }
            if !valid_entry(line) {
                return Err(OutputError::refused(
                    path,
                    format!(
                        "the manifest lists `{line}`, which is not a plain relative path: refusing to act on it"
                    ),
                ));
            }
            entries.insert(line.to_string());
        }
        Ok(Manifest { entries })
    }

    /// Read `folder/marker`; an absent marker is an empty manifest.
    fn read(folder: &Path, marker: &str) -> Result<Manifest, OutputError> {
        let path = folder.join(marker);
        match std::fs::symlink_metadata(&path) {
            Ok(m) if m.is_file() => {
                let text = crate::files::input::read_text(&path, 1 << 20)
                    .map_err(|e| OutputError::refused(&path, e.to_string()))?;
                Manifest::parse(&path, &text)
            }
            Ok(_) => Err(OutputError::refused(
                &path,
                "the marker is not a regular file: refusing to act on this folder",
            )),
            Err(_) => Ok(Manifest::default()),
        }
    }

    /// Paths deepest first (files before the folders that hold them).
    fn deepest_first(&self) -> Vec<String> {
        let mut v: Vec<String> = self.entries.iter().cloned().collect();
        v.sort_by_key(|e| std::cmp::Reverse(e.trim_end_matches('/').matches('/').count()));
        v
    }
}

fn slash(p: &Path) -> String {
    p.components()
        .map(|c| c.as_os_str().to_string_lossy().to_string())
        .collect::<Vec<_>>()
        .join("/")
}

/// What is at an output folder's path.
enum FolderState {
    Absent,
    /// Exists and is ours (or empty); the manifest of the command about to write.
    Ours(Manifest),
}

/// Resolve `--out` (following a symlink to a folder) and check that it may be written.
fn inspect(dir: &Path, marker: &str) -> Result<(PathBuf, FolderState), OutputError> {
    let target = super::output_file::resolve_symlink(dir)?;
    let meta = match std::fs::symlink_metadata(&target) {
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => {
            return Ok((target, FolderState::Absent));
        }
        Err(e) => return Err(OutputError::write(&target, e)),
        Ok(m) => m,
    };
    if !meta.is_dir() {
        return Err(OutputError::refused(
            &target,
            "exists and is not a folder: refusing to replace it; give a new or empty folder",
        ));
    }
    let mut entries = std::fs::read_dir(&target).map_err(|e| OutputError::write(&target, e))?;
    let empty = entries.next().is_none();
    let marked = MARKERS.iter().any(|m| target.join(m).exists());
    if !empty && !marked {
        return Err(OutputError::refused(
            &target,
            format!(
                "is not empty and is not an undex-daa output folder (it has no {REPORT_MARKER}, {BENCH_MARKER} or {SWEEP_MARKER}): refusing to write into it; give a new or empty folder"
            ),
        ));
    }
    let manifest = Manifest::read(&target, marker)?;
    Ok((target, FolderState::Ours(manifest)))
}

/// An entry of a folder that is not in its manifest: (relative path, is a real folder).
type Foreign = (PathBuf, bool);

/// The entries of `folder` not listed in `manifest` (its own `marker` excepted: another
/// command's marker is foreign like any file of the user's); the folders of the manifest are
/// searched, foreign folders are not (they are carried whole).
fn foreign_entries(
    folder: &Path,
    manifest: &Manifest,
    marker: &str,
) -> Result<Vec<Foreign>, OutputError> {
    fn walk(
        root: &Path,
        rel: &Path,
        manifest: &Manifest,
        marker: &str,
        out: &mut Vec<Foreign>,
    ) -> Result<(), OutputError> {
        let here = root.join(rel);
        let mut entries: Vec<_> = std::fs::read_dir(&here)
            .map_err(|e| OutputError::write(&here, e))?
            .collect::<Result<_, _>>()
            .map_err(|e| OutputError::write(&here, e))?;
        entries.sort_by_key(|e| e.file_name());
        for entry in entries {
            let name = entry.file_name();
            let child = rel.join(&name);
            if rel.as_os_str().is_empty() && name == marker {
                continue;
            }
            let is_dir = entry
                .file_type()
                .map_err(|e| OutputError::write(&entry.path(), e))?
                .is_dir();
            if manifest.contains(&child, is_dir) {
                if is_dir {
                    walk(root, &child, manifest, marker, out)?;
                }
            } else {
                out.push((child, is_dir));
            }
        }
        Ok(())
    }
    let mut out = Vec::new();
    walk(folder, Path::new(""), manifest, marker, &mut out)?;
    Ok(out)
}

#[cfg(unix)]
fn same_inode(a: &Path, b: &Path) -> bool {
    use std::os::unix::fs::MetadataExt;
    match (std::fs::symlink_metadata(a), std::fs::symlink_metadata(b)) {
        (Ok(x), Ok(y)) => x.dev() == y.dev() && x.ino() == y.ino(),
        _ => false,
    }
}

#[cfg(not(unix))]
fn same_inode(_: &Path, _: &Path) -> bool {
    false
}

/// The staging folder of a run for the folder `name` (at most 100 bytes of the name are kept,
/// so that a long name still leaves room for the suffix within the 255-byte limit of a name).
fn staging_name(name: &str, pid: u32) -> String {
    format!("{}{pid}", staging_stem(name))
}

fn staging_stem(name: &str) -> String {
    format!(".{}.undex-daa-staging-", super::short_name(name, 100))
}

/// The marker of ours that `folder` holds, if any.
fn marker_in(folder: &Path) -> Option<&'static str> {
    MARKERS
        .into_iter()
        .find(|m| std::fs::symlink_metadata(folder.join(m)).is_ok_and(|meta| meta.is_file()))
}

/// Remove from `folder` exactly the paths of its own manifest, plus every entry that is a second
/// link of the entry at the same path under `keep_links_in`; then, if nothing else is left, its
/// marker and the folder. Whatever is left keeps the marker beside it, so that a later run
/// still recognises the folder as ours ([`recover_stale`]). Returns what was left (never
/// removed by force).
fn retire(folder: &Path, marker: &str, keep_links_in: &Path) -> Vec<String> {
    let mut left = Vec::new();
    let manifest = match Manifest::read(folder, marker) {
        Ok(m) => m,
        Err(e) => return vec![e.to_string()],
    };
    match foreign_entries(folder, &manifest, marker) {
        Ok(foreign) => {
            for (rel, is_dir) in foreign {
                let here = folder.join(&rel);
                if !is_dir && same_inode(&here, &keep_links_in.join(&rel)) {
                    let _ = std::fs::remove_file(&here);
                } else {
                    left.push(here.display().to_string());
                }
            }
        }
        Err(e) => left.push(e.to_string()),
    }
    for entry in manifest.deepest_first() {
        let p = folder.join(entry.trim_end_matches('/'));
        let _ = if entry.ends_with('/') {
            std::fs::remove_dir(&p)
        } else {
            std::fs::remove_file(&p)
        };
    }
    if left.is_empty() {
        let _ = std::fs::remove_file(folder.join(marker));
        if std::fs::remove_dir(folder).is_err() && folder.exists() {
            left.push(folder.display().to_string());
        }
    }
    left
}

/// Give the entries of `folder` (one of ours: an old folder swapped out, or a stale staging
/// folder) that are not in its manifest back to `target`: an entry the target lacks is moved
/// there; one the target holds as the very link this run carried (`carried`: the identity it
/// had when carried) but which the user replaced in `folder` meanwhile (an editor's save during
/// the swap) is moved over it. An entry of `folder` that is itself the file this run carried,
/// while `target` no longer holds that file (the user replaced or removed it there after the
/// swap), is this run's second link of a file the user has moved on from: it is dropped, so it
/// can neither stay behind nor come back. Returns what could not be given back, with why.
fn give_back(
    folder: &Path,
    marker: &str,
    target: &Path,
    carried: &[(PathBuf, Option<(u64, u64)>)],
) -> Vec<String> {
    let mut warnings = Vec::new();
    let Ok(manifest) = Manifest::read(folder, marker) else {
        return warnings;
    };
    let Ok(foreign) = foreign_entries(folder, &manifest, marker) else {
        return warnings;
    };
    for (rel, is_dir) in foreign {
        let here = folder.join(&rel);
        let home = target.join(&rel);
        let carried_here = carried
            .iter()
            .any(|(r, id)| r == &rel && id.is_some() && *id == inode_of(&here));
        if !is_dir && carried_here && !same_inode(&here, &home) {
            // The new folder received a link of this very file, and the user has since
            // replaced or removed it there: this copy is the superseded one.
            match std::fs::remove_file(&here) {
                Ok(()) => warnings.push(format!(
                    "{}: the earlier copy, superseded in {} while the run swapped the folder, is dropped",
                    rel.display(),
                    target.display()
                )),
                Err(e) => warnings.push(format!(
                    "{}: the earlier copy could not be dropped: {e}",
                    here.display()
                )),
            }
            continue;
        }
        let replaced_meanwhile = !is_dir
            && !same_inode(&here, &home)
            && carried
                .iter()
                .any(|(r, id)| r == &rel && id.is_some() && *id == inode_of(&home));
        if home.symlink_metadata().is_ok() && !replaced_meanwhile {
            // A second link of the same file (removed by `retire`), or two different entries:
            // `retire` leaves this one and says where it is.
            continue;
        }
        if let Some(p) = home.parent()
            && (p.is_dir() || std::fs::create_dir_all(p).is_ok())
        {
            match std::fs::rename(&here, &home) {
                Ok(()) => warnings.push(format!(
                    "{}: given back from {} (it was saved there while a run swapped the folder, or a run was killed)",
                    home.display(),
                    folder.display()
                )),
                Err(e) => warnings.push(format!(
                    "{}: could not be given back to {}: {e}",
                    here.display(),
                    home.display()
                )),
            }
        }
    }
    warnings
}

/// (device, inode) of the entry at `path` (not followed), where there is one (Unix).
fn inode_of(path: &Path) -> Option<(u64, u64)> {
    #[cfg(unix)]
    {
        use std::os::unix::fs::MetadataExt;
        std::fs::symlink_metadata(path)
            .ok()
            .map(|m| (m.dev(), m.ino()))
    }
    #[cfg(not(unix))]
    {
        let _ = path;
        None
    }
}

/// Staging folders of killed runs (of any of our commands) for `target`: give the user's
/// entries back to `target`, then remove our paths. A folder named like a staging folder but
/// holding none of our markers is not ours and is left alone, even when empty. Returns warnings
/// for what had to stay.
fn recover_stale(parent: &Path, name: &str, target: &Path) -> Vec<String> {
    let mut warnings = Vec::new();
    let Ok(entries) = std::fs::read_dir(parent) else {
        return warnings;
    };
    let stem = staging_stem(name);
    for entry in entries.flatten() {
        let file_name = entry.file_name().to_string_lossy().to_string();
        let Some(pid) = file_name
            .strip_prefix(&stem)
            .and_then(|p| p.parse::<u32>().ok())
        else {
            continue;
        };
        let folder = entry.path();
        let is_dir = std::fs::symlink_metadata(&folder).is_ok_and(|m| m.is_dir());
        if !is_dir || process_alive(pid) {
            continue;
        }
        let Some(marker) = marker_in(&folder) else {
            continue;
        };
        warnings.extend(give_back(&folder, marker, target, &[]));
        warnings.extend(
            retire(&folder, marker, target).into_iter().map(|p| {
                format!("{p}: left in place (not ours to remove; the next run tries again)")
            }),
        );
    }
    warnings
}

/// Outcome of a folder write: where it went, and anything the user should know.
#[derive(Debug, Clone, Default)]
pub struct Written {
    pub folder: PathBuf,
    pub warnings: Vec<String>,
}

/// Check, before a command spends its run, that [`write_folder`] may write `dir` as it stands:
/// the refusals of an unusable path (a file there or above it, a folder of somebody else's)
/// come at once instead of after the run. [`write_folder`] checks again when it writes.
pub fn check_folder(dir: &Path, marker: &'static str) -> Result<(), OutputError> {
    inspect(dir, marker).map(|_| ())
}

/// Replace the report in `dir` by `files` (relative paths) as one atomic step (module doc).
pub fn write_report(dir: &Path, files: &[(PathBuf, Vec<u8>)]) -> Result<Written, OutputError> {
    write_folder(dir, REPORT_MARKER, "validate", files)
}

/// Replace `command`'s own files in `dir` (marked by `marker`) by `files` (relative paths), all
/// together in one atomic step (module doc): `validate`, `bench` and `sweep` all write this
/// way, so a symlink of the user's at one of our names is replaced as the link, never followed,
/// a kill leaves the old set or the new one whole, and a killed run's staging folder is
/// cleaned (its user entries given back) by the next run into the same folder.
pub fn write_folder(
    dir: &Path,
    marker: &'static str,
    command: &str,
    files: &[(PathBuf, Vec<u8>)],
) -> Result<Written, OutputError> {
    let (target, state) = inspect(dir, marker)?;
    let parent = parent_folder(&target);
    let name = target
        .file_name()
        .ok_or_else(|| OutputError::refused(&target, "the path has no folder name"))?
        .to_string_lossy()
        .to_string();
    std::fs::create_dir_all(&parent).map_err(|e| OutputError::write(&parent, e))?;
    let mut warnings = recover_stale(&parent, &name, &target);
    let new = Manifest::of_files(files);
    let (exists, foreign) = match &state {
        FolderState::Absent => (false, Vec::new()),
        FolderState::Ours(old) => (true, foreign_entries(&target, old, marker)?),
    };
    // A new output must not take the name of an entry that is not ours.
    for (rel, _) in &foreign {
        let clash = new.names(rel)
            || files
                .iter()
                .any(|(f, _)| f.starts_with(rel) && f.as_path() != rel.as_path());
        if clash {
            return Err(OutputError::refused(
                &target.join(rel),
                format!(
                    "is not a file undex-daa wrote (it is not in the folder's manifest {marker}) and the new output needs this name: move it away, then run again"
                ),
            ));
        }
    }
    let staging = parent.join(staging_name(&name, std::process::id()));
    std::fs::create_dir(&staging).map_err(|e| OutputError::write(&staging, e))?;
    let result = (|| {
        // The marker first: from here on the staging folder is recognisably ours.
        let marker_path = staging.join(marker);
        std::fs::write(&marker_path, new.render(command))
            .map_err(|e| OutputError::write(&marker_path, e))?;
        for (rel, bytes) in files {
            let path = staging.join(rel);
            if let Some(p) = path.parent() {
                std::fs::create_dir_all(p).map_err(|e| OutputError::write(p, e))?;
            }
            std::fs::write(&path, bytes).map_err(|e| OutputError::write(&path, e))?;
        }
        if exists {
            let perms = std::fs::metadata(&target)
                .map_err(|e| OutputError::write(&target, e))?
                .permissions();
            std::fs::set_permissions(&staging, perms)
                .map_err(|e| OutputError::write(&staging, e))?;
        }
        if super::interrupt::requested() {
            return Err(OutputError::Interrupted);
        }
        Ok(())
    })();
    if let Err(e) = result {
        retire(&staging, marker, &target);
        return Err(e);
    }
    // Carry the user's entries: files by a second link, folders (or what cannot be linked)
    // by rename, just before the swap. From here to the end the interrupt watchdog waits.
    let _swap = super::interrupt::Critical::enter();
    let mut moves = Vec::new();
    let mut carried = Vec::new();
    for (rel, is_dir) in &foreign {
        let (from, to) = (target.join(rel), staging.join(rel));
        if let Some(p) = to.parent() {
            std::fs::create_dir_all(p).map_err(|e| OutputError::write(p, e))?;
        }
        if *is_dir || std::fs::hard_link(&from, &to).is_err() {
            moves.push((from, to));
        } else {
            carried.push((rel.clone(), inode_of(&to)));
        }
    }
    test_pause("staged");
    for (from, to) in &moves {
        if let Err(e) = std::fs::rename(from, to) {
            // Put back what was moved so far, then give up with the old folder in place.
            for (f, t) in &moves {
                if t.symlink_metadata().is_ok() && f.symlink_metadata().is_err() {
                    let _ = std::fs::rename(t, f);
                }
            }
            retire(&staging, marker, &target);
            return Err(OutputError::write(from, e));
        }
    }
    test_pause("carried");
    if !exists {
        std::fs::rename(&staging, &target).map_err(|e| OutputError::write(&target, e))?;
        super::interrupt::note_written(&target);
        return Ok(Written {
            folder: target,
            warnings,
        });
    }
    let swapped = super::exchange(&staging, &target).map_err(|e| OutputError::write(&target, e))?;
    if !swapped {
        // Two renames: the folder is absent between them.
        let retired = parent.join(format!(
            "{}-retired",
            staging_name(&name, std::process::id())
        ));
        std::fs::rename(&target, &retired).map_err(|e| OutputError::write(&target, e))?;
        std::fs::rename(&staging, &target).map_err(|e| OutputError::write(&target, e))?;
        std::fs::rename(&retired, &staging).map_err(|e| OutputError::write(&retired, e))?;
        warnings.push(format!(
            "this file system has no atomic exchange: {} was swapped by two renames",
            target.display()
        ));
    }
    super::interrupt::note_written(&target);
    test_pause("swapped");
    // The old folder is now at the staging path: what the user saved into it during the swap
    // goes to the new folder; then our paths go.
    warnings.extend(give_back(&staging, marker, &target, &carried));
    warnings.extend(
        retire(&staging, marker, &target)
            .into_iter()
            .map(|p| format!("{p}: left in place (not ours to remove; the next run into this folder tries again to give it back)")),
    );
    Ok(Written {
        folder: target,
        warnings,
    })
}

#[cfg(test)]
mod tests;
