use super::*;

#[test]
fn axes_include_both_ends() {
    let log = SweepAxis {
        from: 0.5,
        to: 500.0,
        points: 4,
        spacing: Spacing::Log,
    };
    let v = log.values();
    assert_eq!(v.len(), 4);
    assert!((v[0] - 0.5).abs() < 1e-15 && (v[3] - 500.0).abs() < 1e-12);
    assert!((v[1] - 5.0).abs() < 1e-12 && (v[2] - 50.0).abs() < 1e-12);
    let lin = SweepAxis {
        spacing: Spacing::Linear,
        from: 5.0,
        to: 150.0,
        points: 3,
    };
    assert_eq!(lin.values(), vec![5.0, 77.5, 150.0]);
    let one = SweepAxis { points: 1, ..lin };
    assert_eq!(one.values(), vec![5.0]);
}

#[test]
fn invalid_reason_names_the_failed_bound() {
    let label = |r: Option<InvalidReason>| r.map(|r| r.label(false));
    assert_eq!(InvalidReason::of(0.5, 2.1), None);
    assert_eq!(
        label(InvalidReason::of(0.51, 2.1)).as_deref(),
        Some("large_deflection")
    );
    assert_eq!(
        label(InvalidReason::of(0.5, 2.09)).as_deref(),
        Some("cavitation")
    );
    assert_eq!(
        label(InvalidReason::of(3.0, 0.1)).as_deref(),
        Some("large_deflection+cavitation")
    );
    assert_eq!(
        InvalidReason::of(3.0, 0.1)
            .map(|r| r.label(true))
            .as_deref(),
        Some("large_rotation+cavitation")
    );
    // The far-field bounds join the others (10 kg at 0.2 m from a 0.5 m plate: both).
    let near = crate::model::load::far_field::FarField::of(
        &SimilitudeConstants::REID_1996,
        10.0,
        0.2,
        Some((0.5, 0.5)),
        1500.0,
    );
    assert_eq!(
        label(InvalidReason::with_far_field(None, &near)).as_deref(),
        Some("near_field+similitude_range")
    );
    assert_eq!(
        label(InvalidReason::with_far_field(
            InvalidReason::of(0.1, 1.0),
            &near
        ))
        .as_deref(),
        Some("cavitation+near_field+similitude_range")
    );
}
