use super::*;

fn check(computed: f64, reference: f64, relation: Relation, expected: Expected) -> Status {
    evaluate(Check {
        case: "c".into(),
        id: "g/n".into(),
        kind: Kind::Verification,
        name: "n".into(),
        source: "s".into(),
        computed,
        reference,
        unit: "Hz".into(),
        relation,
        tolerance: Tolerance::new(0.5, 0.01, "test"),
        expected,
        claim: None,
    })
    .status
}

#[test]
fn near_uses_abs_plus_rel_allowance() {
    // allowance = 0.5 + 0.01·100 = 1.5
    assert_eq!(
        check(101.5, 100.0, Relation::Near, Expected::Pass),
        Status::Pass
    );
    assert_eq!(
        check(101.6, 100.0, Relation::Near, Expected::Pass),
        Status::Fail
    );
    assert_eq!(
        check(0.4, 0.0, Relation::Near, Expected::Pass),
        Status::Pass
    );
}

#[test]
fn one_sided_relations() {
    assert_eq!(
        check(50.0, 100.0, Relation::AtMost, Expected::Pass),
        Status::Pass
    );
    assert_eq!(
        check(102.0, 100.0, Relation::AtMost, Expected::Pass),
        Status::Fail
    );
    assert_eq!(
        check(150.0, 100.0, Relation::AtLeast, Expected::Pass),
        Status::Pass
    );
    assert_eq!(
        check(98.0, 100.0, Relation::AtLeast, Expected::Pass),
        Status::Fail
    );
}

#[test]
fn known_discrepancy_that_passes_is_flagged() {
    let kd = || Expected::KnownDiscrepancy {
        cause: "x".into(),
        band: Band::relative(0.5, 1.5, "test"),
    };
    assert_eq!(
        check(200.0, 100.0, Relation::Near, kd()),
        Status::KnownDiscrepancy
    );
    assert_eq!(
        check(100.0, 100.0, Relation::Near, kd()),
        Status::UnexpectedPass
    );
    assert!(
        !Status::UnexpectedPass.as_expected(),
        "an unexpected pass is not as expected"
    );
    // Outside its band [+50 %, +150 %] the cause no longer explains the gap: a FAIL, on
    // either side, and for a non-finite value.
    for computed in [140.0, 260.0, 1e15, f64::NAN] {
        assert_eq!(
            check(computed, 100.0, Relation::Near, kd()),
            Status::Fail,
            "{computed}"
        );
    }
    let r = evaluate(Check {
        computed: 200.0,
        reference: 100.0,
        tolerance: Tolerance::absolute(1.0, "t"),
        expected: kd(),
        ..Check::default()
    });
    assert_eq!(r.band_measure, Some((1.0, 0.5)));
    assert!(!r.outside_band());
}

#[test]
fn nan_never_passes() {
    assert_eq!(
        check(f64::NAN, 1.0, Relation::Near, Expected::Pass),
        Status::Fail
    );
    assert_eq!(
        check(f64::NAN, 1.0, Relation::AtMost, Expected::Pass),
        Status::Fail
    );
}

#[test]
fn ids_must_be_well_formed_and_unique() {
    assert!(id_is_well_formed("whitney_pagano/a_h_10"));
    assert!(id_is_well_formed("table3/row_1.f1-hz"));
    for bad in ["", "a//b", "/a", "a/", "Mode 1", "a/B"] {
        assert!(!id_is_well_formed(bad), "{bad:?}");
    }
    let mut list = CheckList::new("c");
    let c = || Check {
        name: "n".into(),
        computed: 1.0,
        reference: 1.0,
        ..Check::default()
    };
    list.add(Kind::Reproduction, "g/a", c());
    list.add(Kind::Reproduction, "g/b", c());
    assert!(id_faults(&list.records).is_empty());
    list.add(Kind::Verification, "g/a", c());
    list.add(Kind::Verification, "G a", c());
    assert_eq!(
        id_faults(&list.records),
        ["n: repeated id \"g/a\"", "n: malformed id \"G a\""]
    );
    assert_eq!(list.records[0].check.group(), "g");
    assert_eq!(slug("0.100 m × 0.100 m plate"), "0.100_m_0.100_m_plate");
    assert_eq!(
        slug("DAA1 (exact added-mass matrix)"),
        "daa1_exact_added_mass_matrix"
    );
    assert_eq!(list.records[2].check.kind, Kind::Verification);
}
