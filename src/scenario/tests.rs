use super::*;

const PLATE: &str = r#"
[structure]
kind = "plate"
length_x = 0.1
length_y = 0.1
density = 7800
modes = 2
added_mass = "improved"
material = { kind = "isotropic", youngs_modulus = 200e9, poisson_ratio = 0.3, thickness = 5.76e-3 }
"#;

#[test]
fn modes_file_without_load_or_solver_is_valid() {
    let s = Scenario::parse(Path::new("p.toml"), PLATE).unwrap();
    let (plate, m) = s.plate_for_modes().unwrap();
    assert_eq!(m, 2);
    crate::assert_abs!(plate.thickness_m(), 5.76e-3, 1e-15);
    assert_eq!(s.fluid, Fluid::SEA_WATER);
}

/// `added_mass` is needed by the DAA1 runs only: `modes` and the exact acoustics take a
/// plate without it (and the exact acoustics then has nothing to warn about), `simulate`
/// and `sweep` refuse it naming the field.
#[test]
fn added_mass_is_needed_by_the_daa1_runs_only() {
    let plate = PLATE.replace("added_mass = \"improved\"\n", "");
    assert_ne!(plate, PLATE);
    let s = Scenario::parse(Path::new("p.toml"), &plate).unwrap();
    assert!(s.plate_for_modes().is_ok());
    let run = "[load]\nkind = \"step\"\npeak_pressure = 2.5e6\n[solver]\nscheme = \"exact\"\ntime_step = 1e-7\nduration = 1e-4\n";
    let daa1 = Scenario::parse(Path::new("p.toml"), &format!("{plate}{run}")).unwrap();
    let e = daa1.simulation().unwrap_err().to_string();
    assert!(
        e.contains("p.toml") && e.contains("structure.added_mass") && e.contains("(missing)"),
        "{e}"
    );
    let sweep = format!(
        "{}{run}[sweep]\ncharge_mass = {{ from = 1.0, to = 10.0, points = 2 }}\nstandoff = {{ from = 10.0, to = 20.0, points = 2 }}\n",
        plate.replace(
            "[structure]",
            "[load]\nkind = \"tnt\"\ncharge_mass = 1.0\nstandoff = 10.0\n[structure]"
        )
    );
    let sweep = sweep.replace("[load]\nkind = \"step\"\npeak_pressure = 2.5e6\n", "");
    let e = Scenario::parse(Path::new("p.toml"), &sweep)
        .unwrap()
        .sweep_inputs()
        .map(|_| ())
        .expect_err("a sweep without the added mass is refused")
        .to_string();
    assert!(e.contains("structure.added_mass"), "{e}");
    let exact = format!(
        "[fluid]\nmodel = \"retarded\"\n{}{run}",
        plate.replace("modes = 2", "modes = 2\nbaffle = true")
    );
    let exact = Scenario::parse(Path::new("p.toml"), &exact).unwrap();
    assert!(exact.retarded().is_ok());
    assert!(
        exact.warnings().iter().all(|w| !w.contains("added_mass")),
        "{:?}",
        exact.warnings()
    );
}

/// `interlaminar_shear`: onto the strengths with the five in-plane ones, refused alone and
/// out of range naming the field.
#[test]
fn interlaminar_shear_is_a_strength_of_the_laminate() {
    let laminate = |extra: &str| {
        format!(
            "[structure]\nkind = \"plate\"\nlength_x = 0.1\nlength_y = 0.1\ndensity = 1548\nmodes = 2\nadded_mass = \"greenspon\"\nmaterial = {{ kind = \"laminate\", e1 = 138e9, e2 = 8.98e9, nu12 = 0.281, g12 = 3.66e9, g13 = 3.66e9, g23 = 3.24e9, ply_thickness = 1e-3, angles_deg = [0, 90, 0]{extra} }}\n"
        )
    };
    let five = ", xt = 1.5e9, xc = 1.2e9, yt = 5e7, yc = 2.5e8, s12 = 7e7";
    let s = Scenario::parse(
        Path::new("p.toml"),
        &laminate(&format!("{five}, interlaminar_shear = 8e7")),
    )
    .unwrap();
    match s.stress_verdict() {
        Some(crate::model::stress::field::Verdict::Lamina {
            strengths: Some(st),
            ..
        }) => assert_eq!(st.interlaminar_shear_pa, Some(8e7)),
        other => panic!("{other:?}"),
    }
    for (extra, field) in [
        (
            ", interlaminar_shear = 8e7".to_string(),
            "structure.material.xt",
        ),
        (
            format!("{five}, interlaminar_shear = -8e7"),
            "structure.material.interlaminar_shear",
        ),
    ] {
        let e = Scenario::parse(Path::new("p.toml"), &laminate(&extra))
            .unwrap_err()
            .to_string();
        assert!(e.contains("p.toml") && e.contains(field), "{extra}: {e}");
    }
}

#[test]
fn a_runaway_stack_of_plies_is_refused() {
    let angles = vec!["0"; MAX_PLIES + 2].join(", ");
    let text = format!(
        "[structure]\nkind = \"plate\"\nlength_x = 0.1\nlength_y = 0.1\ndensity = 1548\nmodes = 2\nadded_mass = \"greenspon\"\nmaterial = {{ kind = \"laminate\", e1 = 138e9, e2 = 8.98e9, nu12 = 0.281, g12 = 3.66e9, g13 = 3.66e9, g23 = 3.24e9, ply_thickness = 1e-7, angles_deg = [{angles}] }}\n"
    );
    let e = Scenario::parse(Path::new("p.toml"), &text)
        .unwrap_err()
        .to_string();
    assert!(e.contains("at most 10000 plies"), "{e}");
}

#[test]
fn rotary_inertia_is_an_option_of_modes_and_simulate() {
    let text = PLATE.replace(
        "added_mass = \"improved\"",
        "added_mass = \"improved\"\nrotary_inertia = true",
    );
    let s = Scenario::parse(Path::new("p.toml"), &text).unwrap();
    let (plate, _) = s.plate_for_modes().unwrap();
    assert!(plate.rotary_inertia);
    let paper = Scenario::parse(Path::new("p.toml"), PLATE).unwrap();
    let (without, _) = paper.plate_for_modes().unwrap();
    assert!(!without.rotary_inertia, "the default is the paper's theory");
    let mode = crate::model::plate::Mode { m: 1, n: 1 };
    assert!(plate.frequency_in_air_hz(mode) < without.frequency_in_air_hz(mode));
    let run = format!(
        "{text}\n[load]\nkind = \"step\"\npeak_pressure = 1e6\n\n[solver]\nscheme = \"exact\"\ntime_step = 1e-7\nduration = 1e-4\n"
    );
    assert!(
        Scenario::parse(Path::new("p.toml"), &run)
            .unwrap()
            .simulation()
            .is_ok()
    );
    let bad = PLATE.replace(
        "added_mass = \"improved\"",
        "added_mass = \"improved\"\nrotary_inertia = \"yes\"",
    );
    let e = Scenario::parse(Path::new("p.toml"), &bad)
        .unwrap_err()
        .to_string();
    assert!(e.contains("rotary_inertia") || e.contains("bool"), "{e}");
}

/// `damping_ratio`: parsed onto the plate, 0 by default, refused out of [0, 0.99] naming
/// the field and the value, and refused with the exact acoustics.
#[test]
fn damping_ratio_is_an_option_of_the_plate() {
    let with = |line: &str| {
        PLATE.replace(
            "added_mass = \"improved\"",
            &format!("added_mass = \"improved\"\n{line}"),
        )
    };
    let s = Scenario::parse(Path::new("p.toml"), &with("damping_ratio = 0.02")).unwrap();
    assert_eq!(
        s.plate_for_modes().unwrap().0.structural_damping_ratio,
        0.02
    );
    let paper = Scenario::parse(Path::new("p.toml"), PLATE).unwrap();
    assert_eq!(
        paper.plate_for_modes().unwrap().0.structural_damping_ratio,
        0.0
    );
    for bad in ["-0.1", "1.5", "nan"] {
        let e = Scenario::parse(
            Path::new("p.toml"),
            &with(&format!("damping_ratio = {bad}")),
        )
        .unwrap_err()
        .to_string();
        assert!(
            e.contains("p.toml") && e.contains("structure.damping_ratio"),
            "{bad}: {e}"
        );
    }
    let retarded = format!(
        "[fluid]\nmodel = \"retarded\"\n{}[load]\nkind = \"step\"\npeak_pressure = 1e6\n[solver]\nscheme = \"exact\"\ntime_step = 1e-7\nduration = 1e-4\n",
        with("damping_ratio = 0.02").replace("modes = 2", "modes = 2\nbaffle = true")
    );
    let e = Scenario::parse(Path::new("p.toml"), &retarded)
        .unwrap()
        .retarded()
        .map(|_| ())
        .unwrap_err()
        .to_string();
    assert!(e.contains("structure.damping_ratio"), "{e}");
}

#[test]
fn misspelt_key_is_named() {
    let bad = PLATE.replace("length_y", "lenght_y");
    let e = Scenario::parse(Path::new("p.toml"), &bad)
        .unwrap_err()
        .to_string();
    assert!(e.starts_with("p.toml: "), "{e}");
    assert!(e.contains("lenght_y"), "{e}");
}

#[test]
fn negative_size_names_field_and_value() {
    let bad = PLATE.replace("length_x = 0.1", "length_x = -0.1");
    let e = Scenario::parse(Path::new("p.toml"), &bad)
        .unwrap_err()
        .to_string();
    assert_eq!(
        e,
        "p.toml: field `structure.length_x`: value `-0.1` is invalid: expected a number > 0"
    );
}
