use super::*;
use crate::commands::Recorded;

fn scenario(dir: &Path, name: &str, edit: &dyn Fn(String) -> String) -> std::path::PathBuf {
    let source = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/examples/scenarios/steel_step.toml"
    ))
    .unwrap();
    let path = dir.join(name);
    std::fs::write(
        &path,
        edit(source.replace("duration = 1e-3", "duration = 3e-4")),
    )
    .unwrap();
    path
}

fn with_yield(yield_stress_pa: &str) -> impl Fn(String) -> String + '_ {
    move |s: String| {
        s.replace(
            "thickness = 5.76e-3 }",
            &format!("thickness = 5.76e-3, yield_stress = {yield_stress_pa} }}"),
        )
    }
}

/// `--stresses` on the square steel plate: the four columns, σx = σy and τxy = 0 at the
/// centre (symmetry), von Mises from the three; the first yield is reported when the peak
/// passes yield_stress and not when it stays below; without a yield stress, no verdict.
#[test]
fn stresses_at_the_centre_of_a_square_plate_and_the_first_yield() {
    let dir = tempfile::tempdir().unwrap();
    let run = |path: &Path| {
        let (mut out, console) = (Vec::new(), Recorded::default());
        simulate(&mut out, path, None, true, &console).unwrap();
        (String::from_utf8(out).unwrap(), console.lines())
    };
    let (csv, said) = run(&scenario(dir.path(), "low.toml", &with_yield("240e6")));
    let mut lines = csv.lines();
    assert_eq!(lines.next(), Some(simulate::CSV_HEADER_WITH_STRESSES));
    let mut peak: f64 = 0.0;
    for line in lines {
        let v: Vec<f64> = line.split(',').map(|x| x.parse().unwrap()).collect();
        let (sx, sy, txy, vm) = (v[5], v[6], v[7], v[8]);
        assert!((sx - sy).abs() <= 1e-9 * sx.abs().max(1.0), "{line}");
        assert!(txy.abs() <= 1e-9 * sx.abs().max(1.0), "{line}");
        let expected = crate::model::stress::von_mises_pa(sx, sy, txy);
        assert!((vm - expected).abs() <= 1e-9 * expected.max(1.0), "{line}");
        peak = peak.max(vm);
    }
    assert!(
        peak > 240e6,
        "the 2.5 MPa step takes the 5.76 mm plate past 240 MPa: {peak}"
    );
    // The summary's peak over the whole plate is at least the centre's, which is the
    // CSV column's largest value (printed to 4 digits).
    let line = said
        .iter()
        .find(|l| l.starts_with("peak von Mises stress over the plate"))
        .expect("the whole-plate peak");
    let number_after = |key: &str| -> f64 {
        let rest = &line[line.find(key).unwrap() + key.len()..];
        rest.split_whitespace().next().unwrap().parse().unwrap()
    };
    let (plate, centre) = (number_after("of them) = "), number_after("columns) "));
    assert!(plate >= centre, "{line}");
    assert!(
        (centre / peak - 1.0).abs() < 5e-4,
        "{line}: CSV peak {peak}"
    );
    let yielded = said
        .iter()
        .find(|l| l.contains("first yield"))
        .expect("a first yield");
    assert!(yielded.starts_with("warning:"), "{yielded}");
    // Seen at a step, sound at the one before: Δt = 0.1 µs apart (whatever output_every).
    let time_after = |key: &str| -> f64 {
        let rest = &yielded[yielded.find(key).expect(key) + key.len()..];
        rest.split_whitespace().next().unwrap().parse().unwrap()
    };
    let (failed, sound) = (time_after(", t = "), time_after("step before (t = "));
    assert!((failed - sound - 1e-7).abs() < 1e-10, "{yielded}");
    // One layer: its faces, and no ply named; the rows counted are the CSV's.
    let rows = csv.lines().count() - 1;
    for l in said.iter().filter(|l| l.contains("over the plate")) {
        assert!(!l.contains("ply"), "an isotropic plate has no plies: {l}");
        assert!(l.contains(&format!("the CSV prints {rows} of them")), "{l}");
    }
    let (_, said) = run(&scenario(dir.path(), "high.toml", &with_yield("2e9")));
    assert!(
        said.iter()
            .any(|l| l.starts_with("no yield anywhere on the plate")),
        "{said:?}"
    );
    let (_, said) = run(&scenario(dir.path(), "none.toml", &|s| s));
    assert!(
        said.iter()
            .any(|l| l.contains("no structure.material.yield_stress")),
        "{said:?}"
    );
}

/// Issue 41: the stress verdict is the step grid's whatever `output_every`. It once read
/// "no yield anywhere … 0.00 % of yield_stress" with one output row (the peak 4.825e8 Pa and
/// the first yield at 100 µs with every row) and "72.79 % … no yield" every 5000 steps.
#[test]
fn the_stress_verdict_does_not_depend_on_the_output_interval() {
    let dir = tempfile::tempdir().unwrap();
    let verdict = |every: u64| {
        let edit = |s: String| {
            with_yield("240e6")(s)
                .replace("output_every = 10", &format!("output_every = {every}"))
                .replace("scheme = \"nsfd\"", "scheme = \"exact\"")
        };
        let path = scenario(dir.path(), &format!("every{every}.toml"), &edit);
        let (mut out, console) = (Vec::new(), Recorded::default());
        simulate(&mut out, &path, None, true, &console).unwrap();
        let lines = console.lines();
        let find = |start: &str| {
            let line = lines
                .iter()
                .find(|l| l.starts_with(start))
                .unwrap_or_else(|| panic!("no `{start}` in {lines:?}"))
                .clone();
            // The whole plate's part, without the CSV's own (which follows the rows).
            line.split("; at the centre")
                .next()
                .unwrap()
                .to_string()
                .replace(&format!("the CSV prints {} of them", out_rows(&out)), "")
        };
        (
            find("peak von Mises stress over the plate"),
            find("warning: first yield"),
        )
    };
    let dense = verdict(1);
    assert!(dense.0.contains("= 4.836e8 Pa"), "{dense:?}");
    assert!(dense.1.contains("t = 9.390e-5 s"), "{dense:?}");
    for every in [5000, 1_000_000] {
        assert_eq!(verdict(every), dense, "output_every = {every}");
    }
}

fn out_rows(csv: &[u8]) -> usize {
    String::from_utf8_lossy(csv).lines().count() - 1
}

/// `--stresses` refuses what it cannot compute, naming the field.
#[test]
fn stresses_are_refused_for_a_rigid_plate_and_rotary_inertia() {
    let dir = tempfile::tempdir().unwrap();
    let examples = concat!(env!("CARGO_MANIFEST_DIR"), "/examples/scenarios/");
    let refused = |path: &Path| {
        let (mut out, console) = (Vec::new(), Recorded::default());
        simulate(&mut out, path, None, true, &console)
            .expect_err("refused")
            .to_string()
    };
    let rigid = refused(&Path::new(examples).join("rigid_plate.toml"));
    assert!(rigid.contains("structure.kind"), "{rigid}");
    let rotary = scenario(dir.path(), "rotary.toml", &|s| {
        s.replace("modes = 6", "modes = 6\nrotary_inertia = true")
            .replace("scheme = \"nsfd\"", "scheme = \"exact\"")
    });
    let rotary = refused(&rotary);
    assert!(rotary.contains("structure.rotary_inertia"), "{rotary}");
}

/// The paper's CFRP laminate (20 plies) with `--stresses`, 0.3 ms of the Sec. 3.3 load on
/// 3 × 3 modes: without strengths, the outer ply's stresses on the air-backed face and no
/// verdict; with strengths, the critical ply face of every row (its failure index the
/// largest, checked against every face by the criterion itself on the last row's ply), a
/// first failure when the strengths are low and none when they are high; Hashin without s23
/// is refused when the file is read.
#[test]
fn ply_stresses_and_the_first_failure_of_a_laminate() {
    let dir = tempfile::tempdir().unwrap();
    let source = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/examples/scenarios/cfrp_exponential.toml"
    ))
    .unwrap()
    .replace("modes = 12", "modes = 3")
    .replace("duration = 1e-3", "duration = 3e-4");
    let write = |name: &str, strengths: &str| {
        let path = dir.path().join(name);
        std::fs::write(
            &path,
            source.replace("angles_deg = [", &format!("{strengths}angles_deg = [")),
        )
        .unwrap();
        path
    };
    let run = |path: &Path| {
        let (mut out, console) = (Vec::new(), Recorded::default());
        simulate(&mut out, path, None, true, &console)
            .map(|()| (String::from_utf8(out).unwrap(), console.lines()))
    };
    let (csv, said) = run(&write("plain.toml", "")).unwrap();
    let mut lines = csv.lines();
    assert_eq!(lines.next(), Some(simulate::CSV_HEADER_WITH_PLY_STRESSES));
    let h = 20.0 * 0.288e-3;
    for line in lines {
        let v: Vec<f64> = line.split(',').map(|x| x.parse().unwrap()).collect();
        assert_eq!(v[8], 20.0, "{line}");
        assert_eq!(
            line.split(',').nth(8),
            Some("20"),
            "the ply as an integer: {line}"
        );
        assert!((v[9] - h / 2.0).abs() < 1e-12, "{line}");
    }
    assert!(
        said.iter().any(|l| l.contains("no failure verdict")),
        "{said:?}"
    );

    let strengths = |scale: f64| {
        format!(
            "xt = {}\nxc = {}\nyt = {}\nyc = {}\ns12 = {}\ns23 = {}\n",
            1500e6 * scale,
            1200e6 * scale,
            50e6 * scale,
            250e6 * scale,
            70e6 * scale,
            40e6 * scale
        )
    };
    for criterion in ["max_stress", "tsai_wu", "tsai_hill", "hashin"] {
        let low = format!("{}failure_criterion = \"{criterion}\"\n", strengths(0.1));
        let (csv, said) = run(&write("low.toml", &low)).unwrap();
        let mut lines = csv.lines();
        assert_eq!(lines.next(), Some(simulate::CSV_HEADER_WITH_FAILURE));
        let mut peak: f64 = 0.0;
        for line in lines {
            let v: Vec<f64> = line.split(',').map(|x| x.parse().unwrap()).collect();
            assert!(v[8] >= 0.0 && (1.0..=20.0).contains(&v[9]), "{line}");
            peak = peak.max(v[8]);
        }
        assert!(
            peak >= 1.0,
            "{criterion}: the weakened laminate fails: {peak}"
        );
        let failed = said
            .iter()
            .find(|l| l.contains("first ply failure"))
            .expect("a failure");
        assert!(
            failed.starts_with("warning:")
                && failed.contains("at (x, y) = (")
                && failed.contains(", ply "),
            "{failed}"
        );
        let high = format!("{}failure_criterion = \"{criterion}\"\n", strengths(50.0));
        let (_, said) = run(&write("high.toml", &high)).unwrap();
        assert!(
            said.iter()
                .any(|l| l.starts_with("no ply failure anywhere on the plate")),
            "{criterion}: {said:?}"
        );
    }
    // Delamination: with in-plane strengths no ply reaches, an interlaminar shear strength
    // half the run's largest transverse shear fails by delamination at index 2 (the same
    // shear, judged), and one twice it leaves the plate intact.
    let high = strengths(50.0);
    let (_, said) = run(&write("shear.toml", &high)).unwrap();
    let largest_shear_pa: f64 = said
        .iter()
        .find(|l| l.starts_with("largest transverse shear stress"))
        .and_then(|l| l.split(" = ").nth(1))
        .and_then(|rest| rest.split(" Pa").next())
        .expect("the transverse shear line")
        .parse()
        .unwrap();
    let with_interlaminar = |strength: f64| {
        let text = format!("{high}interlaminar_shear = {strength}\n");
        run(&write("delamination.toml", &text)).unwrap().1
    };
    let said = with_interlaminar(largest_shear_pa / 2.0);
    let failed = said
        .iter()
        .find(|l| l.contains("first ply failure"))
        .expect("a delamination");
    assert!(
        failed.contains("delamination (interlaminar shear)")
            && failed.contains("delamination index"),
        "{failed}"
    );
    let peak = said
        .iter()
        .find(|l| l.starts_with("peak failure index"))
        .expect("the peak line");
    assert!(
        peak.contains("= 2.000 at") && peak.contains("delamination (interlaminar shear)"),
        "{peak}"
    );
    let said = with_interlaminar(2.0 * largest_shear_pa);
    assert!(
        said.iter()
            .any(|l| l.starts_with("no ply failure anywhere on the plate")),
        "{said:?}"
    );
    assert!(
        said.iter()
            .any(|l| l.contains("its delamination index against interlaminar_shear")),
        "{said:?}"
    );
    let alone = run(&write("alone.toml", "interlaminar_shear = 6e7\n"))
        .expect_err("refused")
        .to_string();
    assert!(alone.contains("structure.material.xt"), "{alone}");
    let hashin_without_s23 = strengths(1.0).replace("s23 = 40000000\n", "");
    assert_ne!(hashin_without_s23, strengths(1.0));
    let e = run(&write(
        "hashin.toml",
        &format!("{hashin_without_s23}failure_criterion = \"hashin\"\n"),
    ))
    .expect_err("refused")
    .to_string();
    assert!(e.contains("structure.material.s23"), "{e}");
    let partial = run(&write("partial.toml", "xt = 1.5e9\n"))
        .expect_err("refused")
        .to_string();
    assert!(partial.contains("structure.material.xc"), "{partial}");
}
