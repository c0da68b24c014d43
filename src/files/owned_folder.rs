//! Output folders that the tool owns only in part: `validate --out DIR` and `bench --out DIR`.
//!
//! A folder is **ours** when it holds a marker file, `.undex-daa-report` (written by `validate`)
//! or `.undex-daa-bench` (written by `bench`), each a manifest of the paths that command wrote
//! there. The rules:
//!
//! - a folder that does not exist, or is empty, may be written;
//! - a non-empty folder without a marker is refused (it is somebody's folder);
//! - in a marked folder, a command replaces or removes only the paths its own manifest lists;
//!   everything else (e.g. `TIMING.md` of `bench` for `validate`, a user's notes or sub-folders)
//!   is kept, with its content, permissions and inode; a new output that would need the name of
//!   such an entry is refused;
//! - `--out` may be a symlink to a folder: the folder it points to is written, the link stays.
//!
//! `validate` replaces its report as a whole, so that a kill at any moment leaves either the
//! complete old report or the complete new one:
//!
//! ```text
//! 1. stage   .DIR.undex-daa-staging-PID/  ← manifest first, then every new file
//! 2. carry   each entry of DIR that is not ours: files (and links, FIFOs, …) hard-linked —
//!            the same inode, nothing copied —, sub-folders moved in by rename
//! 3. swap    renameat2(staging, DIR, RENAME_EXCHANGE): one atomic step (Linux)
//! 4. retire  the old folder, now at the staging path: remove only the paths of its manifest
//!            and the second links of the user's files, then the empty folder
//! ```
//! A run killed between 2 and 3 leaves the user's moved sub-folders inside its staging folder;
//! the next `validate` into the same DIR (and only a staging folder whose process is gone and
//! which holds our marker) moves them back before anything else, and removes only manifest paths.
//! Nothing is ever removed recursively. Where the exchange is not supported (non-Linux, or a
//! file system without it), the swap is two renames, and a kill between them leaves DIR absent
//! with both complete reports beside it; the message says so.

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

fn staging_name(name: &str, pid: u32) -> String {
    format!(".{name}.undex-daa-staging-{pid}")
}

/// Remove from `folder` exactly the paths of its own manifest and its marker, plus every entry
/// that is a second link of the entry at the same path under `keep_links_in`; then the folder if
/// it is empty. Returns what could not be removed (never removed by force).
fn retire(folder: &Path, marker: &str, keep_links_in: &Path) -> Vec<String> {
    let mut left = Vec::new();
    let manifest = match Manifest::read(folder, marker) {
        Ok(m) => m,
        Err(e) => return vec![e.to_string()],
    };
    if let Ok(foreign) = foreign_entries(folder, &manifest, marker) {
        for (rel, is_dir) in foreign {
            let here = folder.join(&rel);
            if !is_dir && same_inode(&here, &keep_links_in.join(&rel)) {
                let _ = std::fs::remove_file(&here);
            } else {
                left.push(here.display().to_string());
            }
        }
    }
    for entry in manifest.deepest_first() {
        let p = folder.join(entry.trim_end_matches('/'));
        let _ = if entry.ends_with('/') {
            std::fs::remove_dir(&p)
        } else {
            std::fs::remove_file(&p)
        };
    }
    let _ = std::fs::remove_file(folder.join(marker));
    if std::fs::remove_dir(folder).is_err() && folder.exists() && left.is_empty() {
        left.push(folder.display().to_string());
    }
    left
}

/// Staging folders of killed `validate` runs for `target`: move the user's entries back into
/// `target`, then remove our paths. Returns warnings for what had to stay.
fn recover_stale(parent: &Path, name: &str, target: &Path) -> Vec<String> {
    let mut warnings = Vec::new();
    let Ok(entries) = std::fs::read_dir(parent) else {
        return warnings;
    };
    let stem = format!(".{name}.undex-daa-staging-");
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
        if !folder.join(REPORT_MARKER).is_file() {
            // Not recognisably ours: only an empty folder is removed.
            if std::fs::remove_dir(&folder).is_err() {
                warnings.push(format!(
                    "{}: left alone (named like a staging folder of ours but it has no {REPORT_MARKER})",
                    folder.display()
                ));
            }
            continue;
        }
        let Ok(manifest) = Manifest::read(&folder, REPORT_MARKER) else {
            continue;
        };
        let Ok(foreign) = foreign_entries(&folder, &manifest, REPORT_MARKER) else {
            continue;
        };
        for (rel, is_dir) in foreign {
            let here = folder.join(&rel);
            let home = target.join(&rel);
            if home.symlink_metadata().is_ok() {
                if !is_dir && same_inode(&here, &home) {
                    let _ = std::fs::remove_file(&here);
                }
                // Otherwise both exist and differ: `retire` leaves it and reports it.
            } else if let Some(p) = home.parent()
                && (p.is_dir() || std::fs::create_dir_all(p).is_ok())
            {
                match std::fs::rename(&here, &home) {
                    Ok(()) => warnings.push(format!(
                        "restored {} from the staging folder of an interrupted run",
                        home.display()
                    )),
                    Err(e) => warnings.push(format!("{}: could not restore: {e}", here.display())),
                }
            }
        }
        warnings.extend(
            retire(&folder, REPORT_MARKER, target)
                .into_iter()
                .map(|p| format!("{p}: left in place (not ours to remove)")),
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

/// Replace the report in `dir` by `files` (relative paths) as one atomic step (module doc).
pub fn write_report(dir: &Path, files: &[(PathBuf, Vec<u8>)]) -> Result<Written, OutputError> {
    let (target, state) = inspect(dir, REPORT_MARKER)?;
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
        FolderState::Ours(old) => (true, foreign_entries(&target, old, REPORT_MARKER)?),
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
                "is not a file undex-daa wrote (it is not in the folder's manifest) and the new report needs this name: move it away, then run again",
            ));
        }
    }
    let staging = parent.join(staging_name(&name, std::process::id()));
    std::fs::create_dir(&staging).map_err(|e| OutputError::write(&staging, e))?;
    let result = (|| {
        // The marker first: from here on the staging folder is recognisably ours.
        let marker = staging.join(REPORT_MARKER);
        std::fs::write(&marker, new.render("validate"))
            .map_err(|e| OutputError::write(&marker, e))?;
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
        retire(&staging, REPORT_MARKER, &target);
        return Err(e);
    }
    // Carry the user's entries: files by a second link, folders (or what cannot be linked)
    // by rename, just before the swap.
    let mut moves = Vec::new();
    for (rel, is_dir) in &foreign {
        let (from, to) = (target.join(rel), staging.join(rel));
        if let Some(p) = to.parent() {
            std::fs::create_dir_all(p).map_err(|e| OutputError::write(p, e))?;
        }
        if *is_dir || std::fs::hard_link(&from, &to).is_err() {
            moves.push((from, to));
        }
    }
    test_pause("staged");
    for (from, to) in &moves {
        if let Err(e) = std::fs::rename(from, to) {
            // Put back what was moved so far, then give up with the old report in place.
            for (f, t) in &moves {
                if t.symlink_metadata().is_ok() && f.symlink_metadata().is_err() {
                    let _ = std::fs::rename(t, f);
                }
            }
            retire(&staging, REPORT_MARKER, &target);
            return Err(OutputError::write(from, e));
        }
    }
    test_pause("carried");
    if !exists {
        std::fs::rename(&staging, &target).map_err(|e| OutputError::write(&target, e))?;
        return Ok(Written {
            folder: target,
            warnings,
        });
    }
    let swapped = super::exchange(&staging, &target).map_err(|e| OutputError::write(&target, e))?;
    if !swapped {
        // Two renames: the report folder is absent between them.
        let retired = parent.join(format!(
            "{}-retired",
            staging_name(&name, std::process::id())
        ));
        std::fs::rename(&target, &retired).map_err(|e| OutputError::write(&target, e))?;
        std::fs::rename(&staging, &target).map_err(|e| OutputError::write(&target, e))?;
        std::fs::rename(&retired, &staging).map_err(|e| OutputError::write(&retired, e))?;
        warnings.push(
            "this file system has no atomic exchange: the report was swapped by two renames".into(),
        );
    }
    test_pause("swapped");
    // The old folder is now at the staging path.
    warnings.extend(
        retire(&staging, REPORT_MARKER, &target)
            .into_iter()
            .map(|p| format!("{p}: left in place (not ours to remove)")),
    );
    Ok(Written {
        folder: target,
        warnings,
    })
}

/// Write `files` (relative paths) into `dir` one by one, each atomically, replacing only files
/// listed in `dir/marker` (used by `bench`, whose files need no joint atomicity).
pub fn write_files(
    dir: &Path,
    marker: &str,
    command: &str,
    files: &[(PathBuf, Vec<u8>)],
) -> Result<Written, OutputError> {
    let (target, state) = inspect(dir, marker)?;
    let old = match state {
        FolderState::Absent => {
            std::fs::create_dir_all(&target).map_err(|e| OutputError::write(&target, e))?;
            Manifest::default()
        }
        FolderState::Ours(m) => m,
    };
    for (rel, _) in files {
        let path = target.join(rel);
        if path.symlink_metadata().is_ok() && !old.names(rel) {
            return Err(OutputError::refused(
                &path,
                format!(
                    "exists and is not listed in {marker} (undex-daa did not write it): refusing to replace it"
                ),
            ));
        }
    }
    let mut manifest = old.clone();
    manifest.entries.extend(Manifest::of_files(files).entries);
    // The manifest first, so a file of ours is never present without being listed.
    write_one(&target.join(marker), manifest.render(command).as_bytes())?;
    for (rel, bytes) in files {
        let path = target.join(rel);
        if let Some(p) = path.parent() {
            std::fs::create_dir_all(p).map_err(|e| OutputError::write(p, e))?;
        }
        write_one(&path, bytes)?;
    }
    Ok(Written {
        folder: target,
        warnings: Vec::new(),
    })
}

fn write_one(path: &Path, bytes: &[u8]) -> Result<(), OutputError> {
    use std::io::Write;
    let mut f = super::output_file::OutputFile::create(path, super::output_file::Ownership::Known)?;
    f.write_all(bytes)
        .map_err(|e| OutputError::write(path, e))?;
    f.commit().map(|_| ())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn files(tag: &str) -> Vec<(PathBuf, Vec<u8>)> {
        vec![
            (
                PathBuf::from("VALIDATION.md"),
                format!("report {tag}").into(),
            ),
            (PathBuf::from("checks.csv"), format!("checks {tag}").into()),
            (
                PathBuf::from("figures/fig1.svg"),
                format!("<svg>{tag}</svg>").into(),
            ),
        ]
    }

    fn read(p: &Path) -> String {
        std::fs::read_to_string(p).unwrap()
    }

    #[test]
    fn manifest_round_trip_and_refusal_of_unsafe_entries() {
        let m = Manifest::of_files(&files("a"));
        let text = m.render("validate");
        assert!(
            text.contains("figures/\n") && text.contains("figures/fig1.svg\n"),
            "{text}"
        );
        assert_eq!(Manifest::parse(Path::new("m"), &text).unwrap(), m);
        for bad in ["../x", "/etc/passwd", "a/../../b", "./x"] {
            let e = Manifest::parse(Path::new("m"), bad)
                .unwrap_err()
                .to_string();
            assert!(e.contains("not a plain relative path"), "{bad}: {e}");
        }
    }

    #[test]
    fn keeps_everything_that_is_not_ours() {
        let root = tempfile::tempdir().unwrap();
        let dir = root.path().join("report");
        write_report(&dir, &files("1")).unwrap();
        std::fs::write(dir.join("notes.md"), "mine").unwrap();
        std::fs::create_dir_all(dir.join("drafts/deep")).unwrap();
        std::fs::write(dir.join("drafts/deep/a.txt"), "draft").unwrap();
        std::fs::write(dir.join("figures/mine.png"), "png").unwrap();
        #[cfg(unix)]
        std::os::unix::fs::symlink("/etc/hostname", dir.join("link")).unwrap();
        let w = write_report(&dir, &files("2")).unwrap();
        assert!(w.warnings.is_empty(), "{:?}", w.warnings);
        assert_eq!(read(&dir.join("VALIDATION.md")), "report 2");
        assert_eq!(read(&dir.join("notes.md")), "mine");
        assert_eq!(read(&dir.join("drafts/deep/a.txt")), "draft");
        assert_eq!(read(&dir.join("figures/mine.png")), "png");
        #[cfg(unix)]
        let link = dir.join("link").symlink_metadata().unwrap();
        assert!(link.file_type().is_symlink(), "{link:?}");
        // Nothing of ours or theirs is left beside the folder.
        let siblings: Vec<_> = std::fs::read_dir(root.path()).unwrap().collect();
        assert_eq!(siblings.len(), 1);
    }

    #[test]
    fn keeps_the_files_and_the_marker_of_another_command() {
        let root = tempfile::tempdir().unwrap();
        let dir = root.path().join("report");
        let timing = vec![(PathBuf::from("TIMING.md"), b"timings".to_vec())];
        write_files(&dir, BENCH_MARKER, "bench", &timing).unwrap();
        for tag in ["1", "2"] {
            let w = write_report(&dir, &files(tag)).unwrap();
            assert!(w.warnings.is_empty(), "{:?}", w.warnings);
            assert_eq!(read(&dir.join("TIMING.md")), "timings");
            assert!(read(&dir.join(BENCH_MARKER)).contains("TIMING.md"));
            assert!(read(&dir.join(REPORT_MARKER)).contains("VALIDATION.md"));
            let siblings: Vec<_> = std::fs::read_dir(root.path()).unwrap().collect();
            assert_eq!(siblings.len(), 1, "nothing left beside the folder");
        }
        // And bench, run again, replaces its own file only.
        let timing = vec![(PathBuf::from("TIMING.md"), b"new timings".to_vec())];
        write_files(&dir, BENCH_MARKER, "bench", &timing).unwrap();
        assert_eq!(read(&dir.join("TIMING.md")), "new timings");
        assert_eq!(read(&dir.join("VALIDATION.md")), "report 2");
    }

    #[test]
    fn refuses_a_foreign_folder_and_a_name_clash() {
        let root = tempfile::tempdir().unwrap();
        let dir = root.path().join("src");
        std::fs::create_dir_all(&dir).unwrap();
        std::fs::write(dir.join("main.rs"), "fn main() {}").unwrap();
        let e = write_report(&dir, &files("1")).unwrap_err().to_string();
        assert!(e.contains("not an undex-daa output folder"), "{e}");
        assert_eq!(read(&dir.join("main.rs")), "fn main() {}");
        // A marked folder in which the user created a folder named like our figures/.
        let dir = root.path().join("report");
        write_report(&dir, &files("1")).unwrap();
        std::fs::write(dir.join(REPORT_MARKER), manifest_header("validate")).unwrap();
        let e = write_report(&dir, &files("2")).unwrap_err().to_string();
        assert!(e.contains("needs this name"), "{e}");
        assert_eq!(read(&dir.join("VALIDATION.md")), "report 1");
    }

    #[test]
    fn stale_staging_of_a_dead_run_gives_the_user_entries_back() {
        let root = tempfile::tempdir().unwrap();
        let dir = root.path().join("report");
        write_report(&dir, &files("1")).unwrap();
        // As a run killed after carrying would leave it: staging with the new report, the
        // user's folder moved into it.
        let stale = root.path().join(staging_name("report", 4_194_304));
        std::fs::create_dir_all(stale.join("figures")).unwrap();
        std::fs::write(
            stale.join(REPORT_MARKER),
            Manifest::of_files(&files("x")).render("validate"),
        )
        .unwrap();
        for (rel, bytes) in files("x") {
            std::fs::write(stale.join(rel), bytes).unwrap();
        }
        std::fs::create_dir_all(stale.join("notes")).unwrap();
        std::fs::write(stale.join("notes/n.txt"), "keep").unwrap();
        // A folder of the user's that merely looks like a staging folder is left alone.
        let lookalike = root.path().join(staging_name("report", 4_194_305));
        std::fs::create_dir_all(&lookalike).unwrap();
        std::fs::write(lookalike.join("data.bin"), "x").unwrap();
        let w = write_report(&dir, &files("2")).unwrap();
        assert_eq!(read(&dir.join("notes/n.txt")), "keep", "{:?}", w.warnings);
        assert!(!stale.exists(), "{} is still there", stale.display());
        assert_eq!(read(&lookalike.join("data.bin")), "x");
    }
}
