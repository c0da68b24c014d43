//! `solver.time_step = "auto"` through the real binary (issue 46): the step chosen and said,
//! the CSV on the output interval, `--stresses` and `sweep` with it, and every field it cannot
//! go with refused by name (exit 2).
use std::path::Path;
use std::process::Command;

fn bin() -> Command {
    Command::new(env!("CARGO_BIN_EXE_undex-daa"))
}

fn example(name: &str) -> String {
    std::fs::read_to_string(
        Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("examples/scenarios")
            .join(name),
    )
    .unwrap()
}

/// `examples/scenarios/thin_steel_large_deflection.toml` (36 modes, the step load, 10 ms at
/// 1 µs, output every 10 steps) with `time_step = "auto"` and the output interval of 10 µs.
fn thin_steel_auto() -> String {
    example("thin_steel_large_deflection.toml")
        .replace(
            "time_step = 1e-6",
            "time_step = \"auto\"\noutput_interval = 1e-5",
        )
        .replace("output_every = 10\n", "")
}

#[test]
fn simulate_chooses_the_step_and_writes_the_output_interval() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("auto.toml");
    std::fs::write(&path, thin_steel_auto()).unwrap();
    let csv = dir.path().join("w.csv");
    let o = bin()
        .arg("simulate")
        .arg(&path)
        .arg("--out")
        .arg(&csv)
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&o.stderr).to_string();
    assert_eq!(o.status.code(), Some(0), "{err}");
    let line = err
        .lines()
        .find(|l| l.starts_with("time step (solver.time_step = \"auto\"): "))
        .unwrap_or_else(|| panic!("{err}"));
    assert!(line.contains("within solver.tolerance = 1.00 %"), "{line}");
    // The chosen step divides the output interval: the rows are every 10 µs, t = 0 to 10 ms.
    let text = std::fs::read_to_string(&csv).unwrap();
    let times: Vec<f64> = text
        .lines()
        .skip(1)
        .map(|l| l.split(',').next().unwrap().parse().unwrap())
        .collect();
    assert_eq!(times.len(), 1001, "{err}");
    for (k, t) in times.iter().enumerate() {
        assert!((t - k as f64 * 1e-5).abs() < 1e-12, "row {k}: {t}");
    }
    // The peak of the numeric 1 µs run (the example) agrees within the tolerance.
    let numeric = dir.path().join("numeric.toml");
    std::fs::write(&numeric, example("thin_steel_large_deflection.toml")).unwrap();
    let o = bin()
        .arg("simulate")
        .arg(&numeric)
        .arg("--out")
        .arg(dir.path().join("n.csv"))
        .output()
        .unwrap();
    let numeric_err = String::from_utf8_lossy(&o.stderr).to_string();
    let peak = |text: &str| -> f64 {
        text.lines()
            .find_map(|l| l.strip_prefix("peak |w| = "))
            .and_then(|r| r.split(' ').next())
            .unwrap()
            .parse()
            .unwrap()
    };
    assert!(
        (peak(&err) / peak(&numeric_err) - 1.0).abs() < 0.01,
        "{err}\n{numeric_err}"
    );
    // A numeric step in large deflection says its splitting error is not estimated.
    assert!(
        numeric_err.contains("the membrane's splitting (Strang, second order in Δt) is not"),
        "{numeric_err}"
    );
}

#[test]
fn stresses_and_sweep_take_the_chosen_step() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("auto.toml");
    let text = thin_steel_auto()
        .replace("duration = 0.01", "duration = 0.006")
        .replace("modes = 6", "modes = 3")
        .replace(
            "thickness = 5.76e-3 }",
            "thickness = 5.76e-3, yield_stress = 240e6 }",
        );
    std::fs::write(&path, &text).unwrap();
    let o = bin()
        .arg("simulate")
        .arg(&path)
        .arg("--stresses")
        .arg("--out")
        .arg(dir.path().join("s.csv"))
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&o.stderr).to_string();
    assert_eq!(o.status.code(), Some(0), "{err}");
    assert!(
        err.contains("time step (solver.time_step = \"auto\"): "),
        "{err}"
    );
    assert!(err.contains("von Mises"), "{err}");
    let sweep = format!(
        "{}\n[sweep]\ncharge_mass = {{ from = 1.0, to = 10.0, points = 2 }}\nstandoff = {{ from = 5.0, to = 10.0, points = 2 }}\n",
        text.replace(
            "[load]\nkind = \"step\"\npeak_pressure = 1e5",
            "[load]\nkind = \"tnt\"\ncharge_mass = 1.0\nstandoff = 5.0"
        )
    );
    let path = dir.path().join("sweep.toml");
    std::fs::write(&path, sweep).unwrap();
    let out = dir.path().join("map");
    let o = bin()
        .arg("sweep")
        .arg(&path)
        .arg("--out")
        .arg(&out)
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&o.stderr).to_string();
    assert_eq!(o.status.code(), Some(0), "{err}");
    let csv = std::fs::read_to_string(out.join("sweep.csv")).unwrap();
    assert_eq!(csv.lines().count(), 5, "{csv}");
    // Each point's chosen step, a halving of the output interval of 10 µs.
    let header: Vec<&str> = csv.lines().next().unwrap().split(',').collect();
    let column = header
        .iter()
        .position(|h| *h == "time_step_s")
        .expect("time_step_s");
    for row in csv.lines().skip(1) {
        let dt: f64 = row.split(',').nth(column).unwrap().parse().unwrap();
        let halvings = (1e-5 / dt).log2();
        assert!(
            (halvings - halvings.round()).abs() < 1e-9 && halvings >= 2.0,
            "{row}"
        );
    }
}

#[test]
fn what_auto_cannot_go_with_is_refused_by_field() {
    let dir = tempfile::tempdir().unwrap();
    let base = thin_steel_auto();
    for (name, text, field) in [
        (
            "nsfd",
            base.replace("scheme = \"exact\"", "scheme = \"nsfd\""),
            "solver.scheme",
        ),
        (
            "every",
            base.replace("output_interval = 1e-5", "output_every = 10"),
            "solver.output_every",
        ),
        (
            "interval",
            example("thin_steel_large_deflection.toml")
                .replace("output_every = 10", "output_interval = 1e-5"),
            "solver.output_interval",
        ),
        (
            "word",
            base.replace("time_step = \"auto\"", "time_step = \"fast\""),
            "solver.time_step",
        ),
        (
            "long",
            base.replace("output_interval = 1e-5", "output_interval = 1.0"),
            "solver.output_interval",
        ),
    ] {
        let path = dir.path().join(format!("{name}.toml"));
        std::fs::write(&path, text).unwrap();
        let o = bin().arg("simulate").arg(&path).output().unwrap();
        let err = String::from_utf8_lossy(&o.stderr).to_string();
        assert_eq!(o.status.code(), Some(2), "{name}: {err}");
        assert!(err.contains(field), "{name}: {err}");
        assert!(!err.contains("panicked"), "{name}: {err}");
    }
}
