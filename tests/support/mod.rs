//! Shared helpers of the test binaries: run a case on the bundled reference data, assert that
//! every check met its declared outcome, and compare the case's small summary with its golden
//! snapshot in `golden/`.
#![allow(dead_code)]

use undex_daa::harness::{self, CaseOutput};
use undex_daa::reference::ReferenceStore;

/// The bundled reference folder of the crate.
pub fn bundled_store() -> ReferenceStore {
    ReferenceStore::new(concat!(env!("CARGO_MANIFEST_DIR"), "/reference"))
}

/// The output of the registered case `name` on the bundled reference data, run once per test
/// binary: the case's own test, its extra assertions and the figure test share it (a second
/// caller waits for the first run instead of repeating it).
pub fn run_case(name: &str) -> &'static CaseOutput {
    static RUNS: std::sync::OnceLock<Vec<(&'static str, std::sync::OnceLock<CaseOutput>)>> =
        std::sync::OnceLock::new();
    let runs = RUNS.get_or_init(|| {
        harness::registry()
            .iter()
            .map(|c| (c.name, std::sync::OnceLock::new()))
            .collect()
    });
    let (_, slot) = runs
        .iter()
        .find(|(n, _)| *n == name)
        .unwrap_or_else(|| panic!("`{name}` is not a registered case"));
    slot.get_or_init(|| {
        let case = harness::find(name).expect("registered case");
        (case.run)(&bundled_store())
            .unwrap_or_else(|e| panic!("case `{name}` failed to run: {e:#}"))
    })
}

/// The golden summary first — so that after a model change every moved quantity shows up as a
/// snapshot diff (`cargo insta test --review`, or `INSTA_UPDATE=always cargo test`) even when
/// checks fail — then every check as declared, each failure with its values.
pub fn assert_case_and_snapshot(output: &CaseOutput) {
    insta::with_settings!({snapshot_path => concat!(env!("CARGO_MANIFEST_DIR"), "/golden"), prepend_module_to_snapshot => false, omit_expression => true}, {
        insta::assert_snapshot!(output.name.clone(), output.golden_summary());
    });
    let faults = undex_daa::harness::compare::id_faults(&output.checks);
    assert!(
        faults.is_empty(),
        "check ids of `{}` (tests select checks by them):\n{}",
        output.name,
        faults.join("\n")
    );
    let unexpected: Vec<String> = output
        .checks
        .iter()
        .filter(|r| !r.status.as_expected())
        .map(|r| {
            format!(
                "{}: computed {} vs reference {} {} (allowance {}): {}",
                r.check.name,
                r.check.computed,
                r.check.reference,
                r.check.unit,
                r.allowance,
                r.status
            )
        })
        .collect();
    assert!(
        unexpected.is_empty(),
        "checks of `{}` not as expected (reproduce: `undex-daa run {}` or `cargo test {}`):\n{}",
        output.name,
        output.name,
        output.name,
        unexpected.join("\n")
    );
}

/// A temporary copy of the bundled `reference/` folder: (the temporary folder, the copy's root).
pub fn reference_copy() -> (tempfile::TempDir, std::path::PathBuf) {
    fn copy_dir(from: &std::path::Path, to: &std::path::Path) {
        std::fs::create_dir_all(to).unwrap();
        for e in std::fs::read_dir(from).unwrap() {
            let e = e.unwrap();
            let target = to.join(e.file_name());
            if e.path().is_dir() {
                copy_dir(&e.path(), &target);
            } else {
                std::fs::copy(e.path(), target).unwrap();
            }
        }
    }
    let dir = tempfile::tempdir().unwrap();
    let root = dir.path().join("reference");
    copy_dir(
        &std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("reference"),
        &root,
    );
    (dir, root)
}

/// Assert that a run of the binary exited with 0, showing its standard error if not.
#[track_caller]
pub fn assert_success(out: &std::process::Output) {
    assert_eq!(
        out.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
}
