//! Nothing of the user's is ever lost, no silent garbage, bounded runs (issue 9), through the real
//! binary: output folders and files, write errors, refused unstable or unbounded runs, the run
//! summary and its warnings, input files that are not files.
use std::path::{Path, PathBuf};
use std::process::{Command, Output, Stdio};
use std::time::{Duration, Instant};

fn bin() -> Command {
    Command::new(env!("CARGO_BIN_EXE_undex-daa"))
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).to_string()
}

/// The case these tests validate: the folder rules do not depend on which cases ran, and the
/// lightest case with checks and a figure keeps each run short (`commands::validate_is_deterministic`
/// and CI's drift check run every case).
const LIGHT_CASE: &str = "rigid_plate";

fn validate(out: &Path) -> Output {
    bin()
        .args(["validate", "--case", LIGHT_CASE])
        .arg("--out")
        .arg(out)
        .output()
        .unwrap()
}

/// Assert that `validate` wrote its report: exit 0, or 1 when some check is not as expected
/// (these tests are about files, whatever the state of the model).
fn assert_written(o: &Output) {
    assert!(
        matches!(o.status.code(), Some(0 | 1)),
        "validate did not write its report: {}",
        stderr(o)
    );
}

fn example(name: &str) -> String {
    std::fs::read_to_string(
        Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("examples/scenarios")
            .join(name),
    )
    .unwrap()
}

fn write(dir: &Path, name: &str, text: &str) -> PathBuf {
    let p = dir.join(name);
    std::fs::write(&p, text).unwrap();
    p
}

/// Every path under `dir` (relative) with its content ("<dir>" for folders, "-> target" for
/// links), sorted: a fingerprint to compare before and after.
fn tree(dir: &Path) -> Vec<(String, String)> {
    fn walk(root: &Path, here: &Path, out: &mut Vec<(String, String)>) {
        for e in std::fs::read_dir(here).unwrap() {
            let e = e.unwrap();
            let p = e.path();
            let rel = p.strip_prefix(root).unwrap().display().to_string();
            let ft = e.file_type().unwrap();
            if ft.is_symlink() {
                out.push((
                    rel,
                    format!("-> {}", std::fs::read_link(&p).unwrap().display()),
                ));
            } else if ft.is_dir() {
                out.push((rel, "<dir>".into()));
                walk(root, &p, out);
            } else if ft.is_file() {
                out.push((
                    rel,
                    String::from_utf8_lossy(&std::fs::read(&p).unwrap()).into(),
                ));
            } else {
                out.push((rel, "<special>".into()));
            }
        }
    }
    let mut out = Vec::new();
    walk(dir, dir, &mut out);
    out.sort();
    out
}

fn mkfifo(p: &Path) {
    let ok = Command::new("mkfifo").arg(p).status().unwrap().success();
    assert!(ok, "mkfifo {}", p.display());
}

#[test]
fn validate_refuses_a_folder_that_is_not_a_report_folder() {
    let dir = tempfile::tempdir().unwrap();
    let project = dir.path().join("project");
    std::fs::create_dir_all(project.join(".git/objects")).unwrap();
    std::fs::create_dir_all(project.join("src")).unwrap();
    write(&project.join(".git"), "HEAD", "ref: refs/heads/main\n");
    write(&project.join("src"), "main.rs", "fn main() {}\n");
    write(&project, "notes.md", "my notes\n");
    let before = tree(&project);
    let o = validate(&project);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    assert!(
        stderr(&o).contains("not an undex-daa output folder"),
        "{}",
        stderr(&o)
    );
    assert_eq!(tree(&project), before, "the folder is untouched");
    // The reference folder itself, given as both input and output.
    let reference = Path::new(env!("CARGO_MANIFEST_DIR")).join("reference");
    let copy = dir.path().join("ref");
    let status = Command::new("cp")
        .arg("-r")
        .arg(&reference)
        .arg(&copy)
        .status()
        .unwrap();
    assert!(status.success(), "cp -r {}", reference.display());
    let before = tree(&copy);
    let o = bin()
        .args(["validate", "--reference"])
        .arg(&copy)
        .arg("--out")
        .arg(&copy)
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    assert_eq!(
        tree(&copy),
        before,
        "--reference R --out R leaves R untouched"
    );
    // A file where the folder should be.
    let file = write(dir.path(), "a_file", "x");
    let o = validate(&file);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    assert_eq!(std::fs::read_to_string(&file).unwrap(), "x");
}

#[cfg(unix)]
#[test]
fn validate_in_a_report_folder_replaces_only_its_own_files() {
    use std::os::unix::fs::{MetadataExt, PermissionsExt};
    let dir = tempfile::tempdir().unwrap();
    let report = dir.path().join("report");
    let o = validate(&report);
    assert_written(&o);
    assert!(
        report.join(".undex-daa-report").is_file(),
        "the folder is marked as ours"
    );
    // The user adds their own things, and locks the folder down to themselves.
    write(&report, "TIMING.md", "timings of mine\n");
    write(&report, "notes.md", "my notes\n");
    std::fs::create_dir_all(report.join("drafts/old")).unwrap();
    write(&report.join("drafts/old"), "a.txt", "draft\n");
    write(&report.join("figures"), "my_plot.png", "png\n");
    std::os::unix::fs::symlink("/etc/hostname", report.join("link")).unwrap();
    mkfifo(&report.join("pipe"));
    let notes_inode = std::fs::metadata(report.join("notes.md")).unwrap().ino();
    std::fs::set_permissions(&report, std::fs::Permissions::from_mode(0o700)).unwrap();
    // Something named like our old leftovers, which the tool once deleted.
    for name in [
        ".report.old-1",
        ".report.tmp-1",
        ".report.undex-daa-staging-4194304",
    ] {
        std::fs::create_dir_all(dir.path().join(name)).unwrap();
        write(&dir.path().join(name), "keep.txt", "mine\n");
    }
    let mine: Vec<(String, String)> = tree(&report)
        .into_iter()
        .filter(|(p, _)| {
            !(p == "VALIDATION.md"
                || p == "checks.csv"
                || p == ".undex-daa-report"
                || (p.starts_with("figures/") && p.ends_with(".svg")))
        })
        .collect();
    let siblings_before = tree(dir.path())
        .into_iter()
        .filter(|(p, _)| !p.starts_with("report"))
        .collect::<Vec<_>>();
    let o = validate(&report);
    assert_written(&o);
    let after = tree(&report);
    for entry in &mine {
        assert!(after.contains(entry), "{entry:?} kept; now: {after:?}");
    }
    let meta = std::fs::metadata(&report).unwrap();
    assert_eq!(meta.permissions().mode() & 0o777, 0o700, "permissions kept");
    assert_eq!(
        std::fs::metadata(report.join("notes.md")).unwrap().ino(),
        notes_inode,
        "the user's file is the same file, not a copy"
    );
    let siblings_after = tree(dir.path())
        .into_iter()
        .filter(|(p, _)| !p.starts_with("report"))
        .collect::<Vec<_>>();
    assert_eq!(
        siblings_after, siblings_before,
        "folders beside the report are untouched"
    );
}

/// Spawn `validate --out report` paused at `point`, wait for it to get there, kill it (SIGKILL).
fn kill_validate_at(report: &Path, point: &str) {
    use std::io::{BufRead, BufReader};
    let mut child = bin()
        .args(["validate", "--case", LIGHT_CASE])
        .arg("--out")
        .arg(report)
        .env("UNDEX_DAA_TEST_PAUSE_AT", point)
        .env("UNDEX_DAA_TEST_PAUSE_MS", "60000")
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let mut lines = BufReader::new(child.stderr.take().unwrap()).lines();
    let start = Instant::now();
    loop {
        let line = lines
            .next()
            .expect("validate ended before the pause")
            .unwrap();
        if line == format!("paused at {point}") {
            break;
        }
        assert!(
            start.elapsed() < Duration::from_secs(120),
            "never paused at {point}"
        );
    }
    child.kill().unwrap();
    child.wait().unwrap();
}

#[test]
fn a_kill_at_any_moment_leaves_a_complete_report_and_loses_nothing() {
    let dir = tempfile::tempdir().unwrap();
    let report = dir.path().join("report");
    assert_written(&validate(&report));
    let complete = tree(&report);
    // An old report the new run will replace, and the user's own entries.
    write(&report, "VALIDATION.md", "previous report\n");
    write(&report, "checks.csv", "previous checks\n");
    write(&report, "notes.md", "my notes\n");
    std::fs::create_dir_all(report.join("data")).unwrap();
    write(&report.join("data"), "x.csv", "1,2\n");
    let old = tree(&report);
    let user = |t: &[(String, String)]| {
        t.iter()
            .filter(|(p, _)| p == "notes.md" || p.starts_with("data"))
            .cloned()
            .collect::<Vec<_>>()
    };
    for point in ["staged", "carried", "swapped"] {
        kill_validate_at(&report, point);
        let now = tree(&report);
        let ours = |t: &[(String, String)]| {
            t.iter()
                .filter(|(p, _)| p == "VALIDATION.md" || p == "checks.csv")
                .cloned()
                .collect::<Vec<_>>()
        };
        assert!(
            ours(&now) == ours(&old) || ours(&now) == ours(&complete),
            "killed at {point}: the report is neither the complete old one nor the new one: {:?}",
            ours(&now)
        );
        // The next run puts back anything the killed one had moved aside, and leaves nothing
        // of its own beside the folder.
        assert_written(&validate(&report));
        let after = tree(&report);
        assert_eq!(
            user(&after),
            user(&old),
            "killed at {point}: the user's entries are all there"
        );
        let siblings: Vec<_> = std::fs::read_dir(dir.path())
            .unwrap()
            .map(|e| e.unwrap().file_name().to_string_lossy().to_string())
            .collect();
        assert_eq!(
            siblings,
            vec!["report"],
            "killed at {point}: leftovers {siblings:?}"
        );
        // Back to the old state for the next kill point.
        write(&report, "VALIDATION.md", "previous report\n");
        write(&report, "checks.csv", "previous checks\n");
    }
}

/// Issue 23: a SIGTERM that came after `validate`'s last poll (during the folder swap, which
/// the watchdog lets finish) was ignored: exit 0, as if the run had ended by itself. Now the
/// report is complete, the run ends with exit 130, and the message names the folder written
/// whole instead of saying that nothing was written.
#[cfg(unix)]
#[test]
fn a_signal_after_the_last_poll_ends_with_130_and_names_the_complete_report() {
    use std::io::{BufRead, BufReader, Read};
    let dir = tempfile::tempdir().unwrap();
    let reference = dir.path().join("reference");
    assert_written(&validate(&reference));
    let report = dir.path().join("report");
    assert_written(&validate(&report));
    write(&report, "VALIDATION.md", "previous report\n");
    let mut child = bin()
        .args(["validate", "--case", LIGHT_CASE])
        .arg("--out")
        .arg(&report)
        .env("UNDEX_DAA_TEST_PAUSE_AT", "swapped")
        .env("UNDEX_DAA_TEST_PAUSE_MS", "1500")
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let mut err = BufReader::new(child.stderr.take().unwrap());
    let mut line = String::new();
    while line.trim_end() != "paused at swapped" {
        line.clear();
        assert!(err.read_line(&mut line).unwrap() > 0, "never paused");
    }
    let status = Command::new("kill")
        .args(["-TERM", &child.id().to_string()])
        .status()
        .unwrap();
    assert!(status.success());
    let mut rest = String::new();
    err.read_to_string(&mut rest).unwrap();
    let code = child.wait().unwrap().code();
    assert_eq!(code, Some(130), "stderr: {rest}");
    assert!(
        rest.contains("interrupted") && rest.contains("written whole") && rest.contains("report"),
        "the message names the complete report: {rest}"
    );
    assert!(!rest.contains("no result is written"), "{rest}");
    assert_eq!(
        tree(&report),
        tree(&reference),
        "the report is the complete new one"
    );
}

#[cfg(unix)]
#[test]
fn simulate_out_writes_regular_files_only_and_replaces_only_its_own_output() {
    let dir = tempfile::tempdir().unwrap();
    let scenario = write(dir.path(), "s.toml", &example("steel_step.toml"));
    let simulate_to = |out: &Path| {
        bin()
            .arg("simulate")
            .arg(&scenario)
            .arg("--out")
            .arg(out)
            .output()
            .unwrap()
    };
    let only_entries = |want: &[&str]| {
        let mut names: Vec<String> = std::fs::read_dir(dir.path())
            .unwrap()
            .map(|e| e.unwrap().file_name().to_string_lossy().to_string())
            .collect();
        names.sort();
        let mut want: Vec<String> = want.iter().map(|s| s.to_string()).collect();
        want.sort();
        assert_eq!(names, want, "no temporary file is left behind");
    };
    // A user's file, a folder, a FIFO and a device are refused and left as they are.
    let user_file = write(dir.path(), "results.csv", "my own data\n");
    let o = simulate_to(&user_file);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    assert!(
        stderr(&o).contains("not an output of this command"),
        "{}",
        stderr(&o)
    );
    assert_eq!(
        std::fs::read_to_string(&user_file).unwrap(),
        "my own data\n"
    );
    let folder = dir.path().join("folder");
    std::fs::create_dir(&folder).unwrap();
    let fifo = dir.path().join("fifo");
    mkfifo(&fifo);
    for (target, needle) in [(&folder, "a folder"), (&fifo, "not a regular file")] {
        let o = simulate_to(target);
        assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
        assert!(stderr(&o).contains(needle), "{}", stderr(&o));
    }
    let o = simulate_to(Path::new("/dev/null"));
    assert_eq!(o.status.code(), Some(2), "/dev/null: {}", stderr(&o));
    only_entries(&["s.toml", "results.csv", "folder", "fifo"]);
    // A new file, then a second run replaces it (it is ours).
    let csv = dir.path().join("w.csv");
    assert_eq!(simulate_to(&csv).status.code(), Some(0));
    let first = std::fs::read_to_string(&csv).unwrap();
    assert!(first.starts_with("t_s,w_m,"), "{}", &first[..40]);
    assert_eq!(simulate_to(&csv).status.code(), Some(0));
    assert_eq!(std::fs::read_to_string(&csv).unwrap(), first);
    // A symlink is followed: its target is written, the link stays a link.
    let link = dir.path().join("latest.csv");
    std::os::unix::fs::symlink("w.csv", &link).unwrap();
    assert_eq!(simulate_to(&link).status.code(), Some(0));
    assert!(
        link.symlink_metadata().unwrap().file_type().is_symlink(),
        "{} is still a link",
        link.display()
    );
    only_entries(&[
        "s.toml",
        "results.csv",
        "folder",
        "fifo",
        "w.csv",
        "latest.csv",
    ]);
}

#[test]
fn a_file_put_at_the_output_path_during_a_run_is_not_replaced() {
    use std::io::{BufRead, BufReader};
    let dir = tempfile::tempdir().unwrap();
    let scenario = write(dir.path(), "s.toml", &example("steel_step.toml"));
    let out = dir.path().join("w.csv");
    // `simulate` paused with its output complete, just before putting it in place; meanwhile
    // the path gets another file: first where an earlier output was, then where there was none.
    let resume = tempfile::tempdir().unwrap();
    let resume = resume.path().join("resume");
    let run_and_replace_meanwhile = |replace: &dyn Fn()| {
        let _ = std::fs::remove_file(&resume);
        let mut child = bin()
            .arg("simulate")
            .arg(&scenario)
            .arg("--out")
            .arg(&out)
            .env("UNDEX_DAA_TEST_PAUSE_AT", "output_complete")
            .env("UNDEX_DAA_TEST_PAUSE_MS", "30000")
            .env("UNDEX_DAA_TEST_RESUME_FILE", &resume)
            .stderr(Stdio::piped())
            .spawn()
            .unwrap();
        let mut lines = BufReader::new(child.stderr.take().unwrap()).lines();
        let mut rest = String::new();
        loop {
            let line = lines
                .next()
                .expect("simulate ended before the pause")
                .unwrap();
            if line == "paused at output_complete" {
                break;
            }
        }
        replace();
        std::fs::write(&resume, "").unwrap();
        for line in lines {
            rest += &(line.unwrap() + "\n");
        }
        (child.wait().unwrap().code(), rest)
    };
    assert_eq!(
        bin()
            .arg("simulate")
            .arg(&scenario)
            .arg("--out")
            .arg(&out)
            .status()
            .unwrap()
            .code(),
        Some(0)
    );
    let (code, err) = run_and_replace_meanwhile(&|| {
        std::fs::remove_file(&out).unwrap();
        std::fs::write(&out, "my own data\n").unwrap();
    });
    assert_eq!(code, Some(2), "{err}");
    assert!(err.contains("was replaced by another file"), "{err}");
    assert_eq!(std::fs::read_to_string(&out).unwrap(), "my own data\n");
    std::fs::remove_file(&out).unwrap();
    let (code, err) = run_and_replace_meanwhile(&|| std::fs::write(&out, "their data\n").unwrap());
    assert_eq!(code, Some(2), "{err}");
    assert!(err.contains("was created by another process"), "{err}");
    assert_eq!(std::fs::read_to_string(&out).unwrap(), "their data\n");
    let mut names: Vec<String> = std::fs::read_dir(dir.path())
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().to_string())
        .collect();
    names.sort();
    assert_eq!(
        names,
        ["s.toml", "w.csv"],
        "no temporary file is left behind"
    );
}

/// Issue 23: phases that do not poll (the exact added-mass matrix and the wet eigenproblem of
/// `modes --coupled`, the coupled set-up of `simulate`) once ignored SIGINT and SIGTERM for
/// 18–60 s. Each now ends within about a second of the signal, with exit 130 and no temporary
/// file left.
#[test]
fn every_phase_ends_within_a_second_of_an_interrupt() {
    let dir = tempfile::tempdir().unwrap();
    // Seconds of set-up before the first row (the full exact added mass: 22 × 22 modes for
    // `simulate`, about 3 s here; 28 × 28 for `modes --coupled`, whose eigenproblem is lighter
    // than the coupled exponential and took 0.5 s at 20 × 20, before the signal came).
    let plate = r#"
[load]
kind = "step"
peak_pressure = 1e6
[structure]
kind = "plate"
length_x = 0.1
length_y = 0.1
density = 7800
modes = 22
added_mass = "rayleigh_coupled"
material = { kind = "isotropic", youngs_modulus = 200e9, poisson_ratio = 0.3, thickness = 5.76e-3 }
[solver]
scheme = "exact"
time_step = 1e-7
duration = 1e-4
"#;
    let scenario = write(dir.path(), "heavy.toml", plate);
    let modes_scenario = write(
        dir.path(),
        "modes.toml",
        &plate.replace("modes = 22", "modes = 28"),
    );
    let out = dir.path().join("out.csv");
    for (args, signal, scenario) in [
        (vec!["modes", "--coupled"], "-INT", &modes_scenario),
        (
            vec!["simulate", "--out", out.to_str().unwrap()],
            "-TERM",
            &scenario,
        ),
    ] {
        let child = bin()
            .args(&args[..1])
            .arg(scenario)
            .args(&args[1..])
            .stdout(Stdio::null())
            .stderr(Stdio::piped())
            .spawn()
            .unwrap();
        let (o, took) = signal_after(child, signal, 700);
        assert_eq!(o.status.code(), Some(130), "{args:?}: {}", stderr(&o));
        assert!(
            took < Duration::from_millis(1500),
            "{args:?} took {took:?} after {signal}"
        );
        assert_eq!(
            names_in(dir.path()),
            vec!["heavy.toml", "modes.toml"],
            "{args:?}: no output and no temporary file"
        );
    }
}

#[test]
fn an_interrupted_or_failed_simulate_leaves_no_temporary_file() {
    let dir = tempfile::tempdir().unwrap();
    // A long run (about 10 s of stepping), stopped by SIGTERM: no output, no temporary file.
    let long = example("cfrp_exponential.toml")
        .replace("duration = 1e-3", "duration = 1.0")
        .replace("output_every = 10", "output_every = 1000");
    let scenario = write(dir.path(), "long.toml", &long);
    let out = dir.path().join("out.csv");
    let child = bin()
        .arg("simulate")
        .arg(&scenario)
        .arg("--out")
        .arg(&out)
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    std::thread::sleep(Duration::from_millis(1500));
    let status = Command::new("kill")
        .args(["-TERM", &child.id().to_string()])
        .status()
        .unwrap();
    assert!(status.success(), "kill -TERM");
    let o = child.wait_with_output().unwrap();
    assert_eq!(o.status.code(), Some(130), "{}", stderr(&o));
    assert!(stderr(&o).contains("interrupted"), "{}", stderr(&o));
    let names: Vec<String> = std::fs::read_dir(dir.path())
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().to_string())
        .collect();
    assert_eq!(names, vec!["long.toml"], "no output and no temporary file");
}

#[test]
fn write_errors_on_stdout_are_errors() {
    let dir = tempfile::tempdir().unwrap();
    let scenario = write(dir.path(), "s.toml", &example("steel_step.toml"));
    let full = std::fs::OpenOptions::new()
        .write(true)
        .open("/dev/full")
        .unwrap();
    let o = bin()
        .arg("simulate")
        .arg(&scenario)
        .stdout(full)
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    assert!(
        stderr(&o).contains("No space left on device"),
        "{}",
        stderr(&o)
    );
    let full = std::fs::OpenOptions::new()
        .write(true)
        .open("/dev/full")
        .unwrap();
    let o = bin().arg("list").stdout(full).output().unwrap();
    assert_eq!(o.status.code(), Some(2), "list > /dev/full: {}", stderr(&o));
}

/// Issue 23: a closed standard output (`>&-`) or one open for reading only (`1</dev/null`)
/// once exited 0 with nothing written; `--help` and `--version` into `/dev/full` likewise.
#[test]
fn a_closed_or_read_only_stdout_is_an_output_error() {
    let dir = tempfile::tempdir().unwrap();
    let scenario = write(dir.path(), "s.toml", &example("steel_step.toml"));
    let exe = env!("CARGO_BIN_EXE_undex-daa");
    for args in [
        vec!["modes", scenario.to_str().unwrap()],
        vec!["simulate", scenario.to_str().unwrap()],
        vec!["list"],
        vec!["--version"],
        vec!["--help"],
    ] {
        let closed = Command::new("sh")
            .arg("-c")
            .arg("exe=$1; shift; \"$exe\" \"$@\" >&-")
            .arg("sh")
            .arg(exe)
            .args(&args)
            .output()
            .unwrap();
        assert_eq!(
            closed.status.code(),
            Some(2),
            "{args:?} >&-: {}",
            stderr(&closed)
        );
        assert!(
            stderr(&closed).contains("standard output is closed"),
            "{}",
            stderr(&closed)
        );
        let read_only = bin()
            .args(&args)
            .stdout(std::fs::File::open("/dev/null").unwrap())
            .output()
            .unwrap();
        assert_eq!(
            read_only.status.code(),
            Some(2),
            "{args:?} 1</dev/null: {}",
            stderr(&read_only)
        );
        assert!(
            stderr(&read_only).contains("not open for writing"),
            "{}",
            stderr(&read_only)
        );
    }
    for flag in ["--help", "--version"] {
        let full = std::fs::OpenOptions::new()
            .write(true)
            .open("/dev/full")
            .unwrap();
        let o = bin().arg(flag).stdout(full).output().unwrap();
        assert_eq!(
            o.status.code(),
            Some(2),
            "{flag} > /dev/full: {}",
            stderr(&o)
        );
        assert!(
            stderr(&o).contains("No space left on device"),
            "{}",
            stderr(&o)
        );
    }
    // A shell's `> /dev/null` is a writable output: exit 0.
    let o = bin()
        .arg("modes")
        .arg(&scenario)
        .stdout(
            std::fs::OpenOptions::new()
                .write(true)
                .open("/dev/null")
                .unwrap(),
        )
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
}

/// Issue 23: a full standard error (`2>/dev/full`) once panicked in `eprintln!`. The summary and
/// warnings are lost, but the run is done: exit 0, the file written, no panic.
#[test]
fn a_full_stderr_is_not_a_panic() {
    let dir = tempfile::tempdir().unwrap();
    let scenario = write(dir.path(), "s.toml", &example("steel_step.toml"));
    let out = dir.path().join("out.csv");
    let full = std::fs::OpenOptions::new()
        .write(true)
        .open("/dev/full")
        .unwrap();
    let o = bin()
        .arg("simulate")
        .arg(&scenario)
        .arg("--out")
        .arg(&out)
        .stderr(full)
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(0));
    assert!(std::fs::read_to_string(&out).unwrap().starts_with("t_s,"));
    // An error with a full stderr: the status still says so.
    let full = std::fs::OpenOptions::new()
        .write(true)
        .open("/dev/full")
        .unwrap();
    let o = bin()
        .arg("simulate")
        .arg(dir.path().join("missing.toml"))
        .stderr(full)
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(2));
}

#[test]
fn unstable_steps_are_refused_before_the_run_with_the_largest_stable_step() {
    // NSFD at 5 µs on a 0.3 × 0.5 m aluminium plate with 144 modes once printed |w| ≈ 2e8 m
    // with exit 0.
    let dir = tempfile::tempdir().unwrap();
    let alu = r#"
[load]
kind = "exponential"
peak_pressure = 1.5e6
decay_time = 1.3e-3
[structure]
kind = "plate"
length_x = 0.3
length_y = 0.5
density = 2700
modes = 12
added_mass = "greenspon"
material = { kind = "isotropic", youngs_modulus = 70e9, poisson_ratio = 0.33, thickness = 5e-3 }
[solver]
scheme = "nsfd"
time_step = 5e-6
duration = 5e-3
"#;
    let s = write(dir.path(), "alu.toml", alu);
    let o = bin().arg("simulate").arg(&s).output().unwrap();
    let err = stderr(&o);
    assert_eq!(o.status.code(), Some(2), "{err}");
    for needle in [
        "\"nsfd\" is unstable",
        "mode (23,1)",
        "largest stable step is about 2.5",
        "\"exact\"",
    ] {
        assert!(err.contains(needle), "`{needle}` not in {err}");
    }
    assert!(o.stdout.is_empty(), "no row is printed");
    // The advice leads to a step that is accepted (issue 23: "about 1.26e-6" was once refused
    // again at 1.26e-6, since the printed step was rounded up and only the modes unstable at
    // the first step were searched). Stability is not accuracy (issue 41): the refusal names
    // the largest stable step and the largest step within solver.tolerance, and it is the
    // second that is accepted when followed. The stability check does not depend on the
    // duration, the accuracy does: 30 µs keeps every run short (RK4's advice is below a
    // nanosecond: the fluid's decay rate of the highest Greenspon mode is stiff).
    for (scheme, time_step) in [
        ("nsfd", "5e-6"),
        ("rk4", "5e-6"),
        ("nsfd", "2.6e-6"),
        ("rk4", "1.3e-5"),
    ] {
        let text = alu
            .replace("\"nsfd\"", &format!("\"{scheme}\""))
            .replace("time_step = 5e-6", &format!("time_step = {time_step}"))
            .replace("duration = 5e-3", "duration = 3e-5");
        let s = write(dir.path(), "alu_advice.toml", &text);
        let o = bin().arg("simulate").arg(&s).output().unwrap();
        let err = stderr(&o);
        assert_eq!(o.status.code(), Some(2), "{scheme} at {time_step}: {err}");
        let number_after = |key: &str| {
            err.split(key)
                .nth(1)
                .and_then(|r| r.split(' ').next())
                .map(str::to_string)
        };
        let stable = number_after("largest stable step is about ")
            .unwrap_or_else(|| panic!("no stable step in {err}"));
        let accurate = if err.contains(", and its peak |w| is within solver.tolerance") {
            stable.clone()
        } else {
            number_after("of the exact propagator's is ")
                .unwrap_or_else(|| panic!("no accurate step in {err}"))
        };
        assert!(
            err.contains("checked"),
            "the advised step's accuracy is computed: {err}"
        );
        let follow = |step: &str| {
            let s = write(
                dir.path(),
                "alu_advice.toml",
                &text.replace(
                    &format!("time_step = {time_step}"),
                    &format!("time_step = {step}"),
                ),
            );
            bin().arg("simulate").arg(&s).output().unwrap()
        };
        let o = follow(&accurate);
        assert_eq!(
            o.status.code(),
            Some(0),
            "{scheme}: the advised step {accurate} (from {time_step}) is refused: {}",
            stderr(&o)
        );
        assert!(
            stderr(&o).contains(&format!("accuracy: {scheme}'s peak |w| = ")),
            "{}",
            stderr(&o)
        );
        if accurate != stable {
            // The stable step itself is refused for its accuracy, with the same advice.
            let o = follow(&stable);
            let refused = stderr(&o);
            assert_eq!(o.status.code(), Some(2), "{refused}");
            assert!(
                refused.contains("is not accurate enough")
                    && refused.contains(&format!("use solver.time_step = {accurate} s")),
                "{scheme}: {refused}"
            );
        }
    }
    // The same plate with the exact integrator runs at that step.
    let s = write(
        dir.path(),
        "alu_exact.toml",
        &alu.replace("\"nsfd\"", "\"exact\""),
    );
    let o = bin().arg("simulate").arg(&s).output().unwrap();
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
}

#[test]
fn the_run_summary_states_the_peak_and_warns_outside_the_linear_range() {
    let dir = tempfile::tempdir().unwrap();
    // The peak of the rows written at every step (NSFD, the example's scheme).
    let every_step = example("steel_step.toml").replace("output_every = 10", "output_every = 1");
    let s = write(dir.path(), "steel1.toml", &every_step);
    let o = bin().arg("simulate").arg(&s).output().unwrap();
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let (mut peak, mut t_peak) = (0.0f64, 0.0);
    for line in String::from_utf8_lossy(&o.stdout).lines().skip(1) {
        let cells: Vec<f64> = line.split(',').map(|c| c.parse().unwrap()).collect();
        if cells[1].abs() > peak {
            (peak, t_peak) = (cells[1].abs(), cells[0]);
        }
    }
    let sig4 = |x: f64| undex_daa::numfmt::sig(x, 4);
    let stated = format!("peak |w| = {} m at t = {} s", sig4(peak), sig4(t_peak));
    // Whatever the output interval (10, 7 which does not divide the steps, and more than the
    // run's 10 000 steps, where only t = 0 is written), the summary states that peak of the
    // Δt grid: it once reported the peak of the rows written, and 0 m with none after t = 0.
    for every in [10, 7, 1_000_000] {
        let text = every_step.replace("output_every = 1\n", &format!("output_every = {every}\n"));
        let s = write(dir.path(), &format!("steel_{every}.toml"), &text);
        let o = bin().arg("simulate").arg(&s).output().unwrap();
        let err = stderr(&o);
        assert_eq!(o.status.code(), Some(0), "output_every = {every}: {err}");
        assert!(
            err.contains(&stated),
            "output_every = {every}: `{stated}` not in {err}"
        );
        let ratio = format!("w_max/h = {}", sig4(peak / 5.76e-3));
        assert!(err.contains(&ratio), "`{ratio}` not in {err}");
        // One row (t = 0) cannot show the total pressure's sign between rows: that is said
        // (issue 41), and it is the only warning.
        let warnings: Vec<&str> = err.lines().filter(|l| l.starts_with("warning")).collect();
        if every == 1_000_000 {
            assert!(
                warnings.len() == 1
                    && warnings[0].contains("stays at or above zero at the 1 output row,")
                    && warnings[0].contains("set solver.output_every to at most 56"),
                "{err}"
            );
        } else {
            assert!(warnings.is_empty(), "{err}");
        }
    }
    // Ten times the pressure: w_max/h ≈ 1.0 is beyond the paper's linear limit of 0.5.
    let s = write(
        dir.path(),
        "steel10.toml",
        &example("steel_step.toml").replace("peak_pressure = 2.5e6", "peak_pressure = 2.5e7"),
    );
    let o = bin().arg("simulate").arg(&s).output().unwrap();
    let err = stderr(&o);
    assert_eq!(o.status.code(), Some(0), "{err}");
    assert!(
        err.contains("warning: w_max/h = ") && err.contains("exceeds 0.5, the limit"),
        "{err}"
    );
    // A TNT load states P0, τ and ψ.
    let tnt = example("cfrp_exponential.toml").replace(
        "kind = \"exponential\"\npeak_pressure = 1.5e6\ndecay_time = 1.3e-3",
        "kind = \"tnt\"\ncharge_mass = 586.94\nstandoff = 169.32",
    );
    assert!(tnt.contains("tnt"), "{tnt}");
    let s = write(dir.path(), "tnt.toml", &tnt);
    let o = bin().arg("simulate").arg(&s).output().unwrap();
    let err = stderr(&o);
    assert_eq!(o.status.code(), Some(0), "{err}");
    assert!(
        err.contains("P0 = 1.500 MPa, τ = 0.001307 s, ψ = ρw·cw·τ/ms = 225.4"),
        "{err}"
    );
    // The paper's CFRP stack carries a bending–twisting coupling the Navier solution drops.
    assert!(
        err.contains("warning:") && err.contains("|D16|/D11 = 0.057"),
        "{err}"
    );
}

/// Issue 23: the two warnings of the summary that the paper's own limits call for, through the
/// binary: a peak at the very end of the run (the maximum may come later: a lower bound), and a
/// decay time below 2.1 T0 with T0 = 1/(4 f0) (Sec. 3.3, 5.2.2), where cavitation the plate
/// model does not carry starts to matter. The example as shipped gets neither.
#[test]
fn the_summary_warns_of_a_peak_at_the_end_and_of_a_short_decay() {
    let dir = tempfile::tempdir().unwrap();
    let run = |text: &str| {
        let path = write(dir.path(), "s.toml", text);
        let o = bin().arg("simulate").arg(&path).output().unwrap();
        assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
        stderr(&o)
    };
    let example = example("cfrp_exponential.toml");
    let shipped = run(&example);
    assert!(!shipped.contains("at the end of the run"), "{shipped}");
    assert!(!shipped.contains("τ/T0"), "{shipped}");
    // 20 µs: the deflection is still rising when the run ends.
    let short = run(&example.replace("duration = 1e-3", "duration = 2e-5"));
    assert!(
        short.contains("warning: the peak |w| is at the end of the run"),
        "{short}"
    );
    // τ = 0.1 ms against T0 = 86 µs: τ/T0 ≈ 1.2.
    // (The exact scheme: NSFD at the paper's step is 1.07 % off the exact peak here, above the
    // default solver.tolerance, and is refused.)
    let fast = run(&example
        .replace("decay_time = 1.3e-3", "decay_time = 1e-4")
        .replace("scheme = \"nsfd\"", "scheme = \"exact\""));
    assert!(
        fast.contains("warning: τ/T0 = ") && fast.contains("is below 2.1"),
        "{fast}"
    );
}

#[test]
fn input_files_that_are_not_regular_files_fail_at_once() {
    let dir = tempfile::tempdir().unwrap();
    let fifo = dir.path().join("scenario.toml");
    mkfifo(&fifo);
    for input in [Path::new("/dev/zero"), fifo.as_path()] {
        let start = Instant::now();
        let o = bin().arg("simulate").arg(input).output().unwrap();
        assert_eq!(
            o.status.code(),
            Some(2),
            "{}: {}",
            input.display(),
            stderr(&o)
        );
        assert!(stderr(&o).contains("not a regular file"), "{}", stderr(&o));
        assert!(
            start.elapsed() < Duration::from_secs(10),
            "{}: took {:?}",
            input.display(),
            start.elapsed()
        );
    }
    let big = dir.path().join("big.toml");
    std::fs::write(&big, vec![b'#'; 2 << 20]).unwrap();
    let o = bin().arg("modes").arg(&big).output().unwrap();
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    assert!(stderr(&o).contains("limit"), "{}", stderr(&o));
}

#[test]
fn simulate_streams_rows_with_flat_memory() {
    // 2e6 rows (about 140 MB of CSV) to /dev/null: the process must not hold them.
    let dir = tempfile::tempdir().unwrap();
    let text = example("rigid_plate.toml")
        .replace("duration = 4e-3", "duration = 2e-1")
        .replace("output_every = 10", "output_every = 1");
    assert!(
        text.contains("duration = 2e-1") && text.contains("output_every = 1\n"),
        "{text}"
    );
    let s = write(dir.path(), "long.toml", &text);
    let mut child = bin()
        .arg("simulate")
        .arg(&s)
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .spawn()
        .unwrap();
    let status_file = format!("/proc/{}/status", child.id());
    let mut peak_kb = 0u64;
    while child.try_wait().unwrap().is_none() {
        if let Ok(status) = std::fs::read_to_string(&status_file)
            && let Some(line) = status.lines().find(|l| l.starts_with("VmHWM:"))
        {
            let kb: u64 = line.split_whitespace().nth(1).unwrap().parse().unwrap();
            peak_kb = peak_kb.max(kb);
        }
        std::thread::sleep(Duration::from_millis(20));
    }
    let status = child.wait().unwrap();
    assert!(status.success(), "{status}");
    assert!(peak_kb > 0, "measured the child's memory");
    assert!(
        peak_kb < 64 * 1024,
        "peak resident memory {peak_kb} kB for 2e6 rows"
    );
}

#[test]
fn progress_is_shown_on_a_terminal_only() {
    let dir = tempfile::tempdir().unwrap();
    let text = example("cfrp_exponential.toml").replace("duration = 1e-3", "duration = 2e-2");
    let s = write(dir.path(), "s.toml", &text);
    // Not a terminal: no progress bar on stderr.
    let o = bin()
        .arg("simulate")
        .arg(&s)
        .arg("--out")
        .arg(dir.path().join("a.csv"))
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    assert!(!stderr(&o).contains("simulate ["), "{}", stderr(&o));
    // A terminal (script(1) gives the command one): the bar is drawn.
    let cmd = format!(
        "{} simulate {} --out {}",
        env!("CARGO_BIN_EXE_undex-daa"),
        s.display(),
        dir.path().join("b.csv").display()
    );
    let o = Command::new("script")
        .args(["-qec", &cmd, "/dev/null"])
        .output()
        .unwrap();
    let tty = String::from_utf8_lossy(&o.stdout);
    assert!(o.status.success(), "{tty}");
    assert!(
        tty.contains("simulate ["),
        "no progress bar on a terminal: {tty}"
    );
}

/// Issue 23: an error once echoed a 500 kB value verbatim.
#[test]
fn an_error_does_not_echo_a_huge_value() {
    let dir = tempfile::tempdir().unwrap();
    let huge = "x".repeat(500_000);
    let s = write(
        dir.path(),
        "huge.toml",
        &example("steel_step.toml").replace("kind = \"step\"", &format!("kind = \"{huge}\"")),
    );
    let o = bin().arg("simulate").arg(&s).output().unwrap();
    let err = stderr(&o);
    assert_eq!(o.status.code(), Some(2), "{}", &err[..err.len().min(2000)]);
    assert!(err.len() < 10_000, "{} bytes of message", err.len());
    assert!(err.contains("characters not shown"), "{err}");
    assert!(err.contains("huge.toml"), "{err}");
}

/// The light sweep with its charge range up to `to_kg`.
fn light_sweep(to_kg: f64) -> String {
    crate::LIGHT_SWEEP.replace("to = 100.0", &format!("to = {to_kg}"))
}

/// The names in `dir`.
/// The names in `dir`, sorted.
fn names_in(dir: &Path) -> Vec<String> {
    let mut names: Vec<String> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().to_string())
        .collect();
    names.sort();
    names
}

/// Send `signal` to `child` after `after_ms`: its output, and how long it took to end after the
/// signal.
fn signal_after(child: std::process::Child, signal: &str, after_ms: u64) -> (Output, Duration) {
    std::thread::sleep(Duration::from_millis(after_ms));
    let sent = Instant::now();
    let status = Command::new("kill")
        .args([signal, &child.id().to_string()])
        .status()
        .unwrap();
    assert!(status.success(), "kill {signal}");
    let o = child.wait_with_output().unwrap();
    (o, sent.elapsed())
}

/// Issue 23: a sweep killed between writing `sweep.csv` and `sweep.svg` once left a new map
/// beside the old picture. Killed at each step of its folder write, the folder holds the old
/// pair or the new pair, never one of each, and the next run completes it.
#[test]
fn a_sweep_killed_at_any_moment_leaves_a_matching_pair() {
    use std::io::{BufRead, BufReader};
    let dir = tempfile::tempdir().unwrap();
    let sweep = |scenario: &Path, out: &Path| {
        bin()
            .arg("sweep")
            .arg(scenario)
            .arg("--out")
            .arg(out)
            .output()
            .unwrap()
    };
    let pair = |out: &Path| {
        (
            std::fs::read_to_string(out.join("sweep.csv")).unwrap(),
            std::fs::read_to_string(out.join("sweep.svg")).unwrap(),
        )
    };
    // The two maps, each written whole into a folder of its own.
    let (old_s, new_s) = (
        write(dir.path(), "old.toml", &light_sweep(100.0)),
        write(dir.path(), "new.toml", &light_sweep(50.0)),
    );
    let (old_ref, new_ref) = (dir.path().join("old_ref"), dir.path().join("new_ref"));
    assert_eq!(sweep(&old_s, &old_ref).status.code(), Some(0));
    assert_eq!(sweep(&new_s, &new_ref).status.code(), Some(0));
    let (old_pair, new_pair) = (pair(&old_ref), pair(&new_ref));
    assert_ne!(old_pair.0, new_pair.0, "the two maps differ");
    for point in ["staged", "carried", "swapped"] {
        let out = dir.path().join(format!("map_{point}"));
        assert_eq!(sweep(&old_s, &out).status.code(), Some(0));
        let mut child = bin()
            .arg("sweep")
            .arg(&new_s)
            .arg("--out")
            .arg(&out)
            .env("UNDEX_DAA_TEST_PAUSE_AT", point)
            .env("UNDEX_DAA_TEST_PAUSE_MS", "60000")
            .stderr(Stdio::piped())
            .spawn()
            .unwrap();
        let lines = BufReader::new(child.stderr.take().unwrap()).lines();
        let paused = lines
            .map_while(Result::ok)
            .any(|l| l == format!("paused at {point}"));
        assert!(paused, "sweep never paused at {point}");
        child.kill().unwrap();
        child.wait().unwrap();
        let now = pair(&out);
        assert!(
            now == old_pair || now == new_pair,
            "killed at {point}: sweep.csv and sweep.svg are not from the same run"
        );
        // The next run cleans what the killed one left and writes the new pair.
        assert_eq!(
            sweep(&new_s, &out).status.code(),
            Some(0),
            "after a kill at {point}"
        );
        assert_eq!(pair(&out), new_pair, "after a kill at {point}");
    }
    let leftovers: Vec<String> = names_in(dir.path())
        .into_iter()
        .filter(|n| n.contains("staging"))
        .collect();
    assert!(leftovers.is_empty(), "leftovers {leftovers:?}");
}

/// Issue 23: SIGINT during `bench` once panicked in its timing loop (src/bench.rs:144). It ends
/// within a second with exit 130, no panic and no output folder.
#[test]
fn an_interrupted_bench_ends_at_once_without_a_panic() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("timing");
    let child = bin()
        .arg("bench")
        .arg("--out")
        .arg(&out)
        .stdout(Stdio::null())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let (o, took) = signal_after(child, "-INT", 700);
    let err = stderr(&o);
    assert_eq!(o.status.code(), Some(130), "{err}");
    assert!(!err.contains("panicked"), "{err}");
    assert!(
        took < Duration::from_millis(1500),
        "bench took {took:?} after SIGINT"
    );
    assert!(!out.exists(), "no output folder after an interrupt");
}

/// Issue 41: the new user's plate (0.5 m × 0.5 m × 5 mm steel, 10 kg of TNT at 10 m) as a new
/// user would try it. NSFD at its largest stable step was accepted 47 % off the exact peak; it
/// is refused with a step within solver.tolerance, and that step is accepted and within the
/// tolerance of the exact scheme's peak at the same step. The far-field, negative-pressure and
/// unit warnings fire where they are built to, and not on the paper's own load.
#[test]
fn a_new_users_plate_gets_an_accurate_step_and_the_warnings_of_its_load() {
    let dir = tempfile::tempdir().unwrap();
    let plate = r#"
[load]
kind = "tnt"
charge_mass = 10.0
standoff = 10.0
[structure]
kind = "plate"
length_x = 0.5
length_y = 0.5
density = 7850.0
modes = 6
added_mass = "greenspon"
material = { kind = "isotropic", youngs_modulus = 210e9, poisson_ratio = 0.3, thickness = 5e-3 }
[solver]
scheme = "nsfd"
time_step = 1.73e-5
duration = 1e-2
"#;
    let run = |name: &str, text: &str| {
        let path = write(dir.path(), name, text);
        let o = bin().arg("simulate").arg(&path).output().unwrap();
        (
            o.status.code(),
            stderr(&o),
            String::from_utf8_lossy(&o.stdout).to_string(),
        )
    };
    let (code, err, out) = run("stable.toml", plate);
    assert_eq!(code, Some(2), "{err}");
    assert!(out.is_empty(), "no row of an inaccurate run is printed");
    assert!(
        err.contains("is not accurate enough") && err.contains("47.4 % off"),
        "{err}"
    );
    let advice = err
        .split("use solver.time_step = ")
        .nth(1)
        .and_then(|r| r.split(' ').next())
        .expect("an advised step")
        .to_string();
    let followed = plate.replace("time_step = 1.73e-5", &format!("time_step = {advice}"));
    let (code, err, _) = run("advised.toml", &followed);
    assert_eq!(code, Some(0), "the advice {advice} is refused: {err}");
    assert!(err.contains("accuracy: nsfd's peak |w| = "), "{err}");
    let peak = |err: &str| -> f64 {
        err.split("peak |w| = ")
            .nth(1)
            .and_then(|r| r.split(' ').next())
            .unwrap()
            .parse()
            .unwrap()
    };
    let (code, exact_err, _) = run(
        "exact.toml",
        &followed.replace("scheme = \"nsfd\"", "scheme = \"exact\""),
    );
    assert_eq!(code, Some(0), "{exact_err}");
    let gap = (peak(&err) / peak(&exact_err) - 1.0).abs();
    assert!(
        gap <= 0.01 + 5e-4,
        "NSFD at the advice: {gap} off the exact peak (4 digits printed)"
    );
    // The paper's rule is quoted as the paper's, never as advice.
    assert!(
        err.contains("the paper's own rule for its NSFD, Sec. 2.1"),
        "{err}"
    );
    assert!(!err.contains("accuracy rule"), "{err}");
    // At 10 m the load is far field, but the centre's total pressure goes below zero.
    assert!(!exact_err.contains("near field"), "{exact_err}");
    assert!(
        exact_err.contains("warning: the total pressure at the plate centre goes below zero")
            && exact_err.contains("lowest p_total/P0 = -"),
        "{exact_err}"
    );
    // At 0.2 m, closer than the plate's side: both far-field bounds fail, each stated.
    let near = followed
        .replace("scheme = \"nsfd\"", "scheme = \"exact\"")
        .replace("standoff = 10.0", "standoff = 0.2");
    let (code, err, _) = run("near.toml", &near);
    assert_eq!(code, Some(0), "{err}");
    assert!(
        err.contains("warning: near field:") && err.contains("δt/τ = 1.11 (bound 0.1)"),
        "{err}"
    );
    assert!(
        err.contains("the standoff is 1.75 charge radii") && err.contains("closer than 10"),
        "{err}"
    );
    // A side typed in millimetres: 500 m, named with its unit.
    let (code, err, _) = run(
        "mm.toml",
        &near
            .replace("length_x = 0.5", "length_x = 500.0")
            .replace("length_y = 0.5", "length_y = 500.0")
            .replace("time_step = ", "time_step = 1e-3 #")
            .replace("duration = 1e-2", "duration = 1.0"),
    );
    assert_eq!(code, Some(0), "{err}");
    assert!(
        err.contains("structure.length_x = 500.0 m is a side longer than 20 m")
            && err.contains("a/h = 100000"),
        "{err}"
    );
    // The paper's Table 4 case 6 on its CFRP plate: no far-field warning.
    let tnt = example("cfrp_exponential.toml").replace(
        "kind = \"exponential\"\npeak_pressure = 1.5e6\ndecay_time = 1.3e-3",
        "kind = \"tnt\"\ncharge_mass = 586.94\nstandoff = 169.32",
    );
    let (code, err, _) = run("table4.toml", &tnt);
    assert_eq!(code, Some(0), "{err}");
    assert!(
        !err.contains("near field") && !err.contains("charge radii"),
        "{err}"
    );
}

/// Issue 41: `--stresses` is inside the work cap. 200 plies, 144 modes and 1e7 steps were
/// accepted with the stresses (about 2.3 h; 1.1 s without them); the estimate now counts the
/// whole-plate stresses of every step and names each part of a step's work. The large
/// deflection's refusal states the membrane's weight in its formula.
#[test]
fn the_work_cap_counts_the_stresses_and_the_membrane() {
    let dir = tempfile::tempdir().unwrap();
    let angles = ["0", "90"].repeat(50);
    let stack = [angles.clone(), angles.iter().rev().cloned().collect()]
        .concat()
        .join(", ");
    let text = example("cfrp_exponential.toml")
        .replace("ply_thickness = 0.288e-3", "ply_thickness = 0.0288e-3")
        .replace("scheme = \"nsfd\"", "scheme = \"exact\"")
        .replace("duration = 1e-3", "duration = 1.0")
        .replace("output_every = 10", "output_every = 100000");
    let start = text.find("angles_deg = [").unwrap();
    let end = start + text[start..].find(']').unwrap() + 1;
    let text = format!("{}angles_deg = [{stack}]{}", &text[..start], &text[end..]);
    let path = write(dir.path(), "plies.toml", &text);
    let o = bin()
        .arg("simulate")
        .arg(&path)
        .arg("--stresses")
        .output()
        .unwrap();
    let err = stderr(&o);
    assert_eq!(o.status.code(), Some(2), "{err}");
    assert!(
        err.contains("10000000 steps")
            && err.contains("144 modes + ")
            && err.contains("for the stresses over the plate"),
        "{err}"
    );
    // Without --stresses the same run is inside the cap.
    let o = bin()
        .arg("simulate")
        .arg(&path)
        .arg("--out")
        .arg(dir.path().join("w.csv"))
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    // Large deflection: the formula's product is the estimate.
    let large =
        example("thin_steel_large_deflection.toml").replace("duration = ", "duration = 100 #");
    let path = write(dir.path(), "large.toml", &large);
    let o = bin().arg("simulate").arg(&path).output().unwrap();
    let err = stderr(&o);
    assert_eq!(o.status.code(), Some(2), "{err}");
    let number = |key: &str| -> f64 {
        err.split(key)
            .nth(1)
            .and_then(|r| r.split(' ').next())
            .unwrap()
            .parse()
            .unwrap()
    };
    let (total, steps, per_step) = (
        number("this run needs "),
        number("mode-steps ("),
        number("solver.time_step, × "),
    );
    assert!((steps * per_step / total - 1.0).abs() < 1e-3, "{err}");
    assert!(
        err.contains("36 modes + ") && err.contains("for the membrane's force evaluation"),
        "{err}"
    );
}

/// Issue 41: a file the user replaces in an output folder while a run swaps it (`rm notes.md;
/// echo v2 > notes.md` at the pause after the exchange) left the earlier copy in the staging
/// folder for good, warned about on every run, and after the user deleted `notes.md` the next
/// run put v1 back. The earlier copy is dropped in the same run, and never comes back (`sweep`
/// and `validate`).
#[cfg(unix)]
#[test]
fn a_file_replaced_during_the_swap_leaves_no_stale_copy_behind() {
    use std::io::{BufRead, BufReader, Read};
    let dir = tempfile::tempdir().unwrap();
    let scenario = write(dir.path(), "sweep.toml", crate::LIGHT_SWEEP);
    let commands: [(&str, Vec<std::ffi::OsString>); 2] = [
        ("sweep", vec!["sweep".into(), scenario.clone().into()]),
        (
            "validate",
            vec!["validate".into(), "--case".into(), LIGHT_CASE.into()],
        ),
    ];
    for (name, args) in commands {
        let out = dir.path().join(format!("out_{name}"));
        let run = |pause: bool| {
            let mut c = bin();
            c.args(&args).arg("--out").arg(&out);
            if pause {
                c.env("UNDEX_DAA_TEST_PAUSE_AT", "swapped")
                    .env("UNDEX_DAA_TEST_PAUSE_MS", "20000")
                    .env("UNDEX_DAA_TEST_RESUME_FILE", dir.path().join("resume"));
            }
            c
        };
        assert_written(&run(false).output().unwrap());
        write(&out, "notes.md", "v1\n");
        let _ = std::fs::remove_file(dir.path().join("resume"));
        let mut child = run(true).stderr(Stdio::piped()).spawn().unwrap();
        let mut err = BufReader::new(child.stderr.take().unwrap());
        let mut line = String::new();
        while line.trim_end() != "paused at swapped" {
            line.clear();
            assert!(
                err.read_line(&mut line).unwrap() > 0,
                "{name}: never paused"
            );
        }
        std::fs::remove_file(out.join("notes.md")).unwrap();
        write(&out, "notes.md", "v2\n");
        write(dir.path(), "resume", "");
        let mut rest = String::new();
        err.read_to_string(&mut rest).unwrap();
        let code = child.wait().unwrap().code();
        assert!(matches!(code, Some(0) | Some(1)), "{name}: {rest}");
        assert_eq!(
            std::fs::read_to_string(out.join("notes.md")).unwrap(),
            "v2\n"
        );
        let staging: Vec<String> = std::fs::read_dir(dir.path())
            .unwrap()
            .map(|e| e.unwrap().file_name().to_string_lossy().to_string())
            .filter(|n| n.contains("staging"))
            .collect();
        assert!(staging.is_empty(), "{name}: {staging:?} left: {rest}");
        // The next run has nothing to warn about; after the user deletes notes.md, it stays
        // deleted.
        let again = run(false).output().unwrap();
        assert!(
            !stderr(&again).contains("left in place"),
            "{}",
            stderr(&again)
        );
        std::fs::remove_file(out.join("notes.md")).unwrap();
        let again = run(false).output().unwrap();
        assert!(!stderr(&again).contains("given back"), "{}", stderr(&again));
        assert!(!out.join("notes.md").exists(), "{name}: v1 came back");
    }
}
