//! Paper case `timing` (see `src/cases/timing.rs`): machine-independent conclusions only.
mod common;

#[test]
fn timing() {
    let out = common::run_case("timing");
    common::assert_case_and_snapshot(&out);
}
