//! Shared helpers of the paper-case tests: run a case on the bundled reference data, assert that
//! every check met its declared outcome, and compare the case's small summary with its golden
//! snapshot in `golden/`.
#![allow(dead_code)]

use undex_daa::cases::{self, CaseOutput};
use undex_daa::reference::ReferenceStore;

pub fn run_case(name: &str) -> CaseOutput {
    let case = cases::find(name).expect("registered case");
    (case.run)(&ReferenceStore::new(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/reference"
    )))
    .expect("case runs")
}

/// Every check as declared, then the golden summary.
pub fn assert_case_and_snapshot(output: &CaseOutput) {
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
        "checks not as expected:\n{}",
        unexpected.join("\n")
    );
    insta::with_settings!({snapshot_path => "../../golden", prepend_module_to_snapshot => false, omit_expression => true}, {
        insta::assert_snapshot!(output.name.clone(), output.golden_summary());
    });
}
