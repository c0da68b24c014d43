//! `solver.approach` through the real binary: the two-step approach of Appendix C run by
//! `simulate`, measured against (C1)–(C2) evaluated here from the wet frequencies `modes`
//! prints, and `by_region`'s choice in each region of Sec. 5.2.2, on Table 4's thick CFRP plate
//! under Table 4's printed loads.
use std::f64::consts::PI;
use std::path::Path;
use std::process::Command;

fn bin() -> Command {
    Command::new(env!("CARGO_BIN_EXE_undex-daa"))
}

/// Table 4's thick CFRP plate (Sec. 3.3 and Table 2, as `examples/scenarios/cfrp_sweep.toml`),
/// 12 × 12 modes, Greenspon's added mass (Appendix C's).
const THICK_CFRP: &str = r#"
[structure]
kind = "plate"
length_x = 0.1
length_y = 0.1
density = 1548.0
modes = 12
added_mass = "greenspon"
shear_correction = 0.8333333333333334

[structure.material]
kind = "laminate"
e1 = 138e9
e2 = 8.98e9
nu12 = 0.281
g12 = 3.66e9
g13 = 3.66e9
g23 = 3.24e9
ply_thickness = 0.288e-3
angles_deg = [45, 0, 0, 0, -45, 0, 0, 0, 90, 90, 90, 90, 0, 0, 0, -45, 0, 0, 0, 45]
"#;

/// Table 4, columns P0 \[MPa\] and τ \[ms\] of its six cases, with τ/T0 for the paper's
/// T0 = 86 µs (Sec. 3.3).
const CASES: [(&str, f64, f64, f64); 6] = [
    ("1", 2.3, 0.024, 0.279),
    ("2", 1.939, 0.051, 0.593),
    ("3", 1.632, 0.192, 2.23),
    ("4", 1.55, 0.450, 5.24),
    ("5", 1.514, 0.901, 10.5),
    ("6", 1.5, 1.300, 15.1),
];

const TIME_STEP_S: f64 = 1e-7;
const DURATION_S: f64 = 2e-3;

fn scenario(dir: &Path, case: &str, approach: &str, extra: &str) -> std::path::PathBuf {
    let (_, p0, tau, _) = CASES.iter().find(|c| c.0 == case).unwrap();
    let text = format!(
        "{THICK_CFRP}{extra}\n[load]\nkind = \"exponential\"\npeak_pressure = {p0}e6\ndecay_time = {tau}e-3\n\n[solver]\nscheme = \"exact\"\ntime_step = {TIME_STEP_S}\nduration = {DURATION_S}\noutput_every = 100\napproach = \"{approach}\"\n"
    );
    let p = dir.join(format!("case_{case}_{approach}.toml"));
    std::fs::write(&p, text).unwrap();
    p
}

/// `simulate`'s summary: (peak |w| as printed, the whole stderr).
fn simulate(path: &Path) -> (String, String) {
    let out = bin().arg("simulate").arg(path).output().unwrap();
    let err = String::from_utf8_lossy(&out.stderr).to_string();
    assert_eq!(out.status.code(), Some(0), "{err}");
    let peak = err
        .lines()
        .find_map(|l| l.strip_prefix("peak |w| = "))
        .and_then(|l| l.split(' ').next())
        .unwrap_or_else(|| panic!("no peak in: {err}"))
        .to_string();
    (peak, err)
}

/// (C1)–(C2) at the plate centre, peak over the run's Δt grid, from `modes`' wet frequencies.
fn closed_form_peak_m(dir: &Path, p0_pa: f64, tau_s: f64) -> f64 {
    let p = dir.join("modes.toml");
    std::fs::write(&p, THICK_CFRP).unwrap();
    let out = bin().arg("modes").arg(&p).output().unwrap();
    assert_eq!(out.status.code(), Some(0));
    let text = String::from_utf8(out.stdout).unwrap();
    let header: Vec<&str> = text.lines().next().unwrap().split(',').collect();
    let column = header
        .iter()
        .position(|h| *h == "f_water_greenspon_hz")
        .unwrap();
    // ms = ρ h, ψ = ρw cw τ/ms, vi = 2 P0 τ/ms ψ^(−ψ/(ψ−1)) (C1).
    let ms = 1548.0 * 20.0 * 0.288e-3;
    let psi = 1025.0 * 1500.0 * tau_s / ms;
    let vi = 2.0 * p0_pa * tau_s / ms * psi.powf(-psi / (psi - 1.0));
    let modes: Vec<(f64, f64)> = text
        .lines()
        .skip(1)
        .map(|l| {
            let f: Vec<f64> = l.split(',').map(|x| x.parse().unwrap()).collect();
            let (m, n) = (f[0], f[1]);
            let omega = 2.0 * PI * f[column];
            // W_mn = 16/(mnπ²) vi sin(ωt)/ω (C2), φ_mn(a/2, b/2) = sin(mπ/2) sin(nπ/2).
            let phi = (m * PI / 2.0).sin() * (n * PI / 2.0).sin();
            (omega, phi * 16.0 / (m * n * PI * PI) * vi / omega)
        })
        .collect();
    let steps = (DURATION_S / TIME_STEP_S).round() as usize;
    (0..=steps)
        .map(|i| {
            let t = i as f64 * TIME_STEP_S;
            modes.iter().map(|(w, a)| a * (w * t).sin()).sum::<f64>()
        })
        .fold(0.0, f64::max)
}

/// The done-when of the two-step: `approach = "two_step"` gives the peak of (C1)–(C2)
/// evaluated independently from the wet frequencies `modes` prints, within 0.3 % (the
/// summary prints 4 digits: ±0.05 % at these values; the frequencies 10), for Table 4's six loads;
/// the summary names the model and τc.
#[test]
fn two_step_is_c1_c2_from_the_wet_frequencies_modes_prints() {
    let dir = tempfile::tempdir().unwrap();
    for (case, p0, tau, _) in CASES {
        let (peak, err) = simulate(&scenario(dir.path(), case, "two_step", ""));
        let peak: f64 = peak.parse().unwrap();
        let closed = closed_form_peak_m(dir.path(), p0 * 1e6, tau * 1e-3);
        assert!(
            ((peak - closed) / closed).abs() < 3e-3,
            "case {case}: simulate {peak} m, (C1)–(C2) {closed} m"
        );
        for needle in ["answered by the two-step approach", "τc = ", "Eq. (C2)"] {
            assert!(err.contains(needle), "`{needle}` not in: {err}");
        }
    }
}

/// `by_region` answers with the two-step at τ/T0 = 0.279, DAA1 at 5.24, and the larger of the
/// two at 0.593 (and DAA1 at the other cases' 2.23 to 15.1), with the spread said; the same
/// peaks as each approach run alone.
#[test]
fn by_region_answers_with_the_model_of_the_region() {
    let dir = tempfile::tempdir().unwrap();
    for (case, _, _, tau_over_t0) in CASES {
        let (daa1, _) = simulate(&scenario(dir.path(), case, "daa1", ""));
        let (two, _) = simulate(&scenario(dir.path(), case, "two_step", ""));
        let (by_region, err) = simulate(&scenario(dir.path(), case, "by_region", ""));
        let (d, t): (f64, f64) = (daa1.parse().unwrap(), two.parse().unwrap());
        let expected = if tau_over_t0 < 0.57 {
            &two
        } else if tau_over_t0 >= 2.1 {
            &daa1
        } else {
            assert!(err.contains("band: peak |w| = "), "{err}");
            assert!(err.contains("model spread"), "{err}");
            if t > d { &two } else { &daa1 }
        };
        assert_eq!(&by_region, expected, "case {case}: {err}");
        assert!(
            err.contains("approach = \"by_region\": answered by"),
            "{err}"
        );
        assert!(
            !err.contains("is below 2.1"),
            "by_region does not warn of DAA1's bound when DAA1 does not answer alone, or holds: {err}"
        );
    }
}

/// What the two-step cannot carry is refused before any row, exit 2, naming the field.
#[test]
fn two_step_refuses_what_it_does_not_carry() {
    let dir = tempfile::tempdir().unwrap();
    let step = format!(
        "{THICK_CFRP}\n[load]\nkind = \"step\"\npeak_pressure = 1e6\n\n[solver]\ntime_step = 1e-7\nduration = 1e-4\napproach = \"two_step\"\n"
    );
    let base = std::fs::read_to_string(scenario(dir.path(), "1", "two_step", "")).unwrap();
    let cases: Vec<(String, &str)> = vec![
        (step, "load.kind"),
        (
            base.replace("scheme = \"exact\"", "scheme = \"nsfd\""),
            "solver.scheme",
        ),
        (
            base.replace("\"greenspon\"", "\"rayleigh_coupled\""),
            "structure.added_mass",
        ),
        (
            base.replace("modes = 12", "modes = 12\nbaffle = true"),
            "structure.baffle",
        ),
        (
            base.replace("modes = 12", "modes = 12\nrotary_inertia = true"),
            "structure.rotary_inertia",
        ),
        (
            base.replace("modes = 12", "modes = 12\nlarge_deflection = true"),
            "structure.large_deflection",
        ),
        (
            base.replace("approach = \"two_step\"", "approach = \"twostep\""),
            "solver.approach",
        ),
    ];
    for (text, field) in cases {
        let p = dir.path().join("bad.toml");
        std::fs::write(&p, &text).unwrap();
        let out = bin().arg("simulate").arg(&p).output().unwrap();
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{field}: {err}");
        assert!(out.stdout.is_empty(), "{field}: no row is written");
        for needle in ["bad.toml", field] {
            assert!(err.contains(needle), "`{needle}` not in: {err}");
        }
    }
}

/// The README's row for the two-step on its steel panel (`examples/scenarios/my_panel.toml`,
/// τ/T0 = 0.10) is what `simulate` prints for it, with `two_step` and `by_region` alike.
#[test]
fn the_readme_two_step_row_is_the_panels_run() {
    let dir = tempfile::tempdir().unwrap();
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let panel = std::fs::read_to_string(root.join("examples/scenarios/my_panel.toml")).unwrap();
    let readme = std::fs::read_to_string(root.join("README.md")).unwrap();
    let mut peaks = Vec::new();
    for approach in ["two_step", "by_region"] {
        let p = dir.path().join(format!("{approach}.toml"));
        std::fs::write(
            &p,
            panel.replace(
                "output_every = 10",
                &format!("output_every = 10\napproach = \"{approach}\""),
            ),
        )
        .unwrap();
        let (peak, err) = simulate(&p);
        assert!(err.contains("τ/T0 = 0.101"), "{err}");
        peaks.push(peak.parse::<f64>().unwrap());
    }
    assert_eq!(
        peaks[0], peaks[1],
        "by_region answers with the two-step here"
    );
    let row = format!(
        "| `approach = \"two_step\"` (or `\"by_region\"`) in `[solver]` | {:.1} mm |",
        peaks[0] * 1e3
    );
    assert!(readme.contains(&row), "README should have: {row}");
}

/// The two-step carries structural damping and `--stresses` as DAA1 does: on Table 4 case 1,
/// damping lowers the peak, and the stress output judges the plate from t = 0.
#[test]
fn two_step_carries_damping_and_stresses() {
    let dir = tempfile::tempdir().unwrap();
    let (undamped, _) = simulate(&scenario(dir.path(), "1", "two_step", ""));
    let damped_path = scenario(dir.path(), "1", "two_step", "");
    let text = std::fs::read_to_string(&damped_path)
        .unwrap()
        .replace("modes = 12", "modes = 12\ndamping_ratio = 0.05");
    std::fs::write(&damped_path, text).unwrap();
    let (damped, _) = simulate(&damped_path);
    assert!(
        damped.parse::<f64>().unwrap() < undamped.parse::<f64>().unwrap(),
        "damped {damped} m against undamped {undamped} m"
    );
    let p = scenario(dir.path(), "1", "two_step", "");
    let out = bin()
        .arg("simulate")
        .arg(&p)
        .arg("--stresses")
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(0), "{err}");
    let csv = String::from_utf8(out.stdout).unwrap();
    let header = csv.lines().next().unwrap();
    assert!(
        header.contains("failure_index") || header.contains("sigma_1_pa"),
        "{header}"
    );
    assert!(err.contains("answered by the two-step approach"), "{err}");
}
