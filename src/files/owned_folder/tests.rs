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
    write_folder(&dir, BENCH_MARKER, "bench", &timing).unwrap();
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
    write_folder(&dir, BENCH_MARKER, "bench", &timing).unwrap();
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
    // Issue 23: an empty folder that fits the pattern carries no proof of being ours.
    let empty_lookalike = root.path().join(staging_name("report", 4_194_306));
    std::fs::create_dir_all(&empty_lookalike).unwrap();
    let w = write_report(&dir, &files("2")).unwrap();
    assert_eq!(read(&dir.join("notes/n.txt")), "keep", "{:?}", w.warnings);
    assert!(!stale.exists(), "{} is still there", stale.display());
    assert_eq!(read(&lookalike.join("data.bin")), "x");
    assert!(empty_lookalike.is_dir());
}

/// Issue 23: a file saved into the folder during the swap window (after the carry, before
/// the exchange) was left in the old folder, which lost its marker, and never restored. As
/// the swapped-out old folder looks then: the late file and an editor's save over a carried
/// file are given to the new folder, and nothing is left beside it.
#[test]
fn files_saved_during_the_swap_are_given_back() {
    let root = tempfile::tempdir().unwrap();
    let new_dir = root.path().join("report");
    write_report(&new_dir, &files("2")).unwrap();
    std::fs::write(new_dir.join("notes.md"), "carried").unwrap();
    let carried = vec![(
        PathBuf::from("notes.md"),
        inode_of(&new_dir.join("notes.md")),
    )];
    let old = root.path().join(staging_name("report", std::process::id()));
    std::fs::create_dir_all(old.join("figures")).unwrap();
    std::fs::write(
        old.join(REPORT_MARKER),
        Manifest::of_files(&files("1")).render("validate"),
    )
    .unwrap();
    for (rel, bytes) in files("1") {
        std::fs::write(old.join(rel), bytes).unwrap();
    }
    std::fs::write(old.join("late.md"), "saved in the window").unwrap();
    std::fs::write(old.join("notes.md"), "edited in the window").unwrap();
    let mut warnings = give_back(&old, REPORT_MARKER, &new_dir, &carried);
    warnings.extend(retire(&old, REPORT_MARKER, &new_dir));
    assert_eq!(
        read(&new_dir.join("late.md")),
        "saved in the window",
        "{warnings:?}"
    );
    assert_eq!(read(&new_dir.join("notes.md")), "edited in the window");
    assert_eq!(read(&new_dir.join("VALIDATION.md")), "report 2");
    assert!(!old.exists(), "{warnings:?}");
    // Where a late file cannot be given back (the new folder has a different entry of that
    // name that this run did not carry), the old folder keeps its marker, so the next run
    // finds it again, and the warning names where it is.
    let old = root.path().join(staging_name("report", 4_194_307));
    std::fs::create_dir_all(&old).unwrap();
    std::fs::write(old.join(REPORT_MARKER), manifest_header("validate")).unwrap();
    std::fs::write(old.join("late.md"), "another late file").unwrap();
    let left = retire(&old, REPORT_MARKER, &new_dir);
    assert!(left.iter().any(|l| l.contains("late.md")), "{left:?}");
    assert!(old.join(REPORT_MARKER).is_file());
    let w = write_report(&new_dir, &files("3")).unwrap();
    assert!(
        w.warnings.iter().any(|l| l.contains("late.md")),
        "{:?}",
        w.warnings
    );
    assert_eq!(read(&old.join("late.md")), "another late file");
}

/// Issue 23: a symlink of the user's at one of our names is replaced as the link; the file it
/// points to is never written.
#[cfg(unix)]
#[test]
fn a_symlink_at_our_name_is_replaced_not_followed() {
    let root = tempfile::tempdir().unwrap();
    let dir = root.path().join("bench");
    let timing = |t: &str| vec![(PathBuf::from("TIMING.md"), t.as_bytes().to_vec())];
    write_folder(&dir, BENCH_MARKER, "bench", &timing("1")).unwrap();
    let precious = root.path().join("precious.md");
    std::fs::write(&precious, "mine").unwrap();
    std::fs::remove_file(dir.join("TIMING.md")).unwrap();
    std::os::unix::fs::symlink(&precious, dir.join("TIMING.md")).unwrap();
    write_folder(&dir, BENCH_MARKER, "bench", &timing("2")).unwrap();
    assert_eq!(read(&precious), "mine");
    assert!(
        std::fs::symlink_metadata(dir.join("TIMING.md"))
            .unwrap()
            .is_file()
    );
    assert_eq!(read(&dir.join("TIMING.md")), "2");
}
