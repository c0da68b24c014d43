use super::*;

/// The timing statistics: median of odd and even counts, and the interquartile range of
/// definition 8 by hand (n = 4: h = 17/12 and 43/12, so Q1 = 1 + 5/12 and
/// Q3 = 3 + 7/12 on 1, 2, 3, 4).
#[test]
fn median_and_interquartile_range_by_hand() {
    assert_eq!(median(&[3.0, 1.0, 2.0]), 2.0);
    assert_eq!(median(&[4.0, 1.0, 3.0, 2.0]), 2.5);
    assert!(median(&[]).is_nan());
    let iqr = interquartile_range(&[4.0, 2.0, 1.0, 3.0]);
    assert!(
        (iqr - (3.0 + 7.0 / 12.0 - (1.0 + 5.0 / 12.0))).abs() < 1e-12,
        "{iqr}"
    );
    assert_eq!(interquartile_range(&[5.0; 6]), 0.0);
}

#[test]
fn the_timing_report_names_the_cpu_and_the_threads() {
    let b = BenchResults {
        table5: Vec::new(),
        work_precision: Vec::new(),
        added_mass: vec![PartTiming {
            what: "modal added-mass matrix",
            wall_s: 0.25,
        }],
        large_deflection: vec![PartTiming {
            what: "membrane restoring pressure",
            wall_s: 15e-6,
        }],
        cpu: "Test CPU @ 1 GHz".into(),
        clock_hz: None,
        workloads: Vec::new(),
    };
    let md = crate::report::timing::timing_markdown(&b);
    assert!(
        md.contains("CPU: Test CPU @ 1 GHz; threads used: 1."),
        "{md}"
    );
    assert!(md.contains("| modal added-mass matrix | 250 |"), "{md}");
    assert!(!cpu_name().is_empty(), "{}", cpu_name());
    #[cfg(target_arch = "x86_64")]
    assert!(effective_clock_hz().is_some_and(|hz| hz.is_finite() && hz > 0.0));
}
