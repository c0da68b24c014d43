use super::*;

const HEADER: &str = "t_s,w_m";

#[test]
fn replaces_only_its_own_outputs_and_leaves_no_temporary_file() {
    let dir = tempfile::tempdir().unwrap();
    let p = dir.path().join("out.csv");
    let mut f = OutputFile::create(&p, Ownership::FirstLine(HEADER)).unwrap();
    writeln!(f, "1,2").unwrap();
    f.commit().unwrap();
    assert_eq!(std::fs::read_to_string(&p).unwrap(), "t_s,w_m\n1,2\n");
    // A previous output is replaced.
    let mut f = OutputFile::create(&p, Ownership::FirstLine(HEADER)).unwrap();
    writeln!(f, "3,4").unwrap();
    f.commit().unwrap();
    assert_eq!(std::fs::read_to_string(&p).unwrap(), "t_s,w_m\n3,4\n");
    // A user's file is not.
    let notes = dir.path().join("notes.csv");
    std::fs::write(&notes, "my data\n").unwrap();
    let e = OutputFile::create(&notes, Ownership::FirstLine(HEADER))
        .err()
        .unwrap()
        .to_string();
    assert!(e.contains("not an output of this command"), "{e}");
    assert_eq!(std::fs::read_to_string(&notes).unwrap(), "my data\n");
    // An abandoned write leaves nothing behind.
    let f = OutputFile::create(&dir.path().join("new.csv"), Ownership::FirstLine(HEADER)).unwrap();
    drop(f);
    let names: Vec<String> = std::fs::read_dir(dir.path())
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().to_string())
        .collect();
    assert_eq!(names.len(), 2, "{names:?}");
}

fn names_in(dir: &Path) -> Vec<String> {
    let mut names: Vec<String> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().to_string())
        .collect();
    names.sort();
    names
}

/// A family of headers: an output of either form is replaced by the other, a file with
/// a foreign first line is refused, and a header of the family marks a stale temporary file
/// as ours.
#[test]
fn a_header_family_owns_each_others_outputs() {
    const WIDE: &str = "t_s,w_m,sigma_pa";
    const FAMILY: [&str; 2] = [HEADER, WIDE];
    let dir = tempfile::tempdir().unwrap();
    let p = dir.path().join("out.csv");
    std::fs::write(&p, format!("{HEADER}\n1,2\n")).unwrap();
    let wide = Ownership::FirstLineOf {
        header: WIDE,
        family: &FAMILY,
    };
    let mut f = OutputFile::create(&p, wide).unwrap();
    writeln!(f, "1,2,3").unwrap();
    f.commit().unwrap();
    assert_eq!(
        std::fs::read_to_string(&p).unwrap(),
        format!("{WIDE}\n1,2,3\n")
    );
    let narrow = Ownership::FirstLineOf {
        header: HEADER,
        family: &FAMILY,
    };
    let mut f = OutputFile::create(&p, narrow).unwrap();
    writeln!(f, "4,5").unwrap();
    f.commit().unwrap();
    assert_eq!(
        std::fs::read_to_string(&p).unwrap(),
        format!("{HEADER}\n4,5\n")
    );
    std::fs::write(&p, "t_s,something_else\n").unwrap();
    let e = OutputFile::create(&p, wide).err().unwrap().to_string();
    assert!(e.contains("is not an output of this command"), "{e}");
    assert!(wide.is_ours(HEADER) && wide.is_ours(WIDE) && !wide.is_ours("t_s"));
}

#[test]
fn a_file_put_at_the_target_during_the_run_is_left_alone() {
    let dir = tempfile::tempdir().unwrap();
    let p = dir.path().join("out.csv");
    // A previous output, replaced by a user's file while the run writes.
    std::fs::write(&p, format!("{HEADER}\n1,2\n")).unwrap();
    let mut f = OutputFile::create(&p, Ownership::FirstLine(HEADER)).unwrap();
    writeln!(f, "3,4").unwrap();
    std::fs::remove_file(&p).unwrap();
    std::fs::write(&p, "my data\n").unwrap();
    let e = f.commit().err().unwrap().to_string();
    assert!(e.contains("was replaced by another file"), "{e}");
    assert!(e.contains("left as it is"), "{e}");
    assert_eq!(std::fs::read_to_string(&p).unwrap(), "my data\n");
    assert_eq!(names_in(dir.path()), ["out.csv"]);
    // No file at first; one appears while the run writes.
    let q = dir.path().join("new.csv");
    let mut f = OutputFile::create(&q, Ownership::FirstLine(HEADER)).unwrap();
    writeln!(f, "3,4").unwrap();
    std::fs::write(&q, "their data\n").unwrap();
    let e = f.commit().err().unwrap().to_string();
    assert!(e.contains("was created by another process"), "{e}");
    assert_eq!(std::fs::read_to_string(&q).unwrap(), "their data\n");
    assert_eq!(names_in(dir.path()), ["new.csv", "out.csv"]);
    // The previous output removed during the run: the path is free, the output goes there.
    std::fs::write(&p, format!("{HEADER}\n1,2\n")).unwrap();
    let mut f = OutputFile::create(&p, Ownership::FirstLine(HEADER)).unwrap();
    writeln!(f, "5,6").unwrap();
    std::fs::remove_file(&p).unwrap();
    f.commit().unwrap();
    assert_eq!(std::fs::read_to_string(&p).unwrap(), "t_s,w_m\n5,6\n");
    assert_eq!(names_in(dir.path()), ["new.csv", "out.csv"]);
    // The previous output itself, rewritten in place, is still the file checked: replaced.
    std::fs::write(&p, format!("{HEADER}\n5,6\n")).unwrap();
    let mut f = OutputFile::create(&p, Ownership::FirstLine(HEADER)).unwrap();
    writeln!(f, "7,8").unwrap();
    f.commit().unwrap();
    assert_eq!(std::fs::read_to_string(&p).unwrap(), "t_s,w_m\n7,8\n");
    assert_eq!(names_in(dir.path()), ["new.csv", "out.csv"]);
    // A file known from a manifest (no header rule) is recognised by its identity: replaced
    // if unchanged, left alone if another file (here with another modification time) has
    // taken its place.
    let k = dir.path().join("TIMING.md");
    std::fs::write(&k, "old timing\n").unwrap();
    let mut f = OutputFile::create(&k, Ownership::Known).unwrap();
    writeln!(f, "new timing").unwrap();
    f.commit().unwrap();
    assert_eq!(std::fs::read_to_string(&k).unwrap(), "new timing\n");
    let mut f = OutputFile::create(&k, Ownership::Known).unwrap();
    writeln!(f, "newer timing").unwrap();
    std::fs::remove_file(&k).unwrap();
    let user = std::fs::File::create(&k).unwrap();
    let an_hour_ago = std::time::SystemTime::now() - std::time::Duration::from_secs(3600);
    user.set_modified(an_hour_ago).unwrap();
    drop(user);
    let e = f.commit().err().unwrap().to_string();
    assert!(e.contains("was replaced by another file"), "{e}");
    assert_eq!(std::fs::read_to_string(&k).unwrap(), "");
    assert_eq!(names_in(dir.path()), ["TIMING.md", "new.csv", "out.csv"]);
}

#[test]
fn stale_temporary_files_of_dead_processes_are_removed_only_if_ours() {
    let dir = tempfile::tempdir().unwrap();
    // pid 4194304 is above Linux's pid_max limit: never alive.
    let dead = dir
        .path()
        .join(format!("{}abc.tmp", temp_prefix("out.csv", 4_194_304)));
    std::fs::write(&dead, format!("{HEADER}\n1,2")).unwrap();
    let foreign = dir
        .path()
        .join(format!("{}xyz.tmp", temp_prefix("out.csv", 4_194_304)));
    std::fs::write(&foreign, "not ours").unwrap();
    let f = OutputFile::create(&dir.path().join("out.csv"), Ownership::FirstLine(HEADER)).unwrap();
    drop(f);
    assert!(!dead.exists(), "our stale temporary file is removed");
    assert!(foreign.exists(), "a file that is not ours stays");
    // Issue 23: a file that merely fits the pattern, with a blank first line, once went.
    let blank = dir
        .path()
        .join(format!("{}x.tmp", temp_prefix("out.csv", 4_194_304)));
    std::fs::write(&blank, "\nmy data").unwrap();
    let empty = dir
        .path()
        .join(format!("{}y.tmp", temp_prefix("out.csv", 4_194_304)));
    std::fs::write(&empty, "").unwrap();
    drop(OutputFile::create(&dir.path().join("out.csv"), Ownership::FirstLine(HEADER)).unwrap());
    assert_eq!(std::fs::read_to_string(&blank).unwrap(), "\nmy data");
    assert!(
        empty.exists(),
        "an empty file carries no proof of being ours"
    );
}

/// Issue 23: a 250-byte output name once failed, as the temporary name was longer than the
/// 255-byte limit; and a stale temporary file of such a name is still found.
#[test]
fn a_long_output_name_is_written() {
    let dir = tempfile::tempdir().unwrap();
    let name = format!("{}.csv", "é".repeat(123));
    assert_eq!(name.len(), 250);
    let target = dir.path().join(&name);
    let dead = dir
        .path()
        .join(format!("{}abc.tmp", temp_prefix(&name, 4_194_304)));
    std::fs::write(&dead, format!("{HEADER}\n1,2")).unwrap();
    let mut f = OutputFile::create(&target, Ownership::FirstLine(HEADER)).unwrap();
    writeln!(f, "1,2").unwrap();
    f.commit().unwrap();
    assert_eq!(
        std::fs::read_to_string(&target).unwrap(),
        format!("{HEADER}\n1,2\n")
    );
    assert!(!dead.exists());
    assert_eq!(std::fs::read_dir(dir.path()).unwrap().count(), 1);
}
