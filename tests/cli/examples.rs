//! `simulate` through the real binary: every example scenario reproduces its paper case as built
//! directly from the library's paper inputs, the CSV is deterministic and well-formed.
use std::path::Path;
use std::process::Command;
use undex_daa::model::daa1::ModalSystem;
use undex_daa::model::fluid::Fluid;
use undex_daa::model::fluid::added_mass::AddedMassModel;
use undex_daa::model::readings::CfrpStacking;
use undex_daa::paper::{self, Paper};
use undex_daa::schemes::Scheme;
use undex_daa::simulate::Solver;
use undex_daa::simulate::simulate;

fn run_cli(file: &str) -> String {
    let path = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("examples/scenarios")
        .join(file);
    let out = Command::new(env!("CARGO_BIN_EXE_undex-daa"))
        .arg("simulate")
        .arg(&path)
        .output()
        .unwrap();
    crate::support::assert_success(&out);
    String::from_utf8(out.stdout).unwrap()
}

fn parse(csv: &str) -> Vec<[f64; 5]> {
    let mut lines = csv.lines();
    assert_eq!(
        lines.next(),
        Some("t_s,w_m,v_m_per_s,a_m_per_s2,p_total_pa")
    );
    lines
        .map(|l| {
            let v: Vec<f64> = l
                .split(',')
                .map(|x| x.parse().expect("numeric cell"))
                .collect();
            [v[0], v[1], v[2], v[3], v[4]]
        })
        .collect()
}

fn compare(file: &str, system: ModalSystem, solver: Solver) {
    let csv = run_cli(file);
    assert_eq!(csv, run_cli(file), "{file}: output is not deterministic");
    let rows = parse(&csv);
    let h = simulate(&system, &solver, &[]).unwrap();
    // The exporter's bytes (streamed by the binary, whole in the library) are the plain format:
    // ten significant digits joined by commas, `\n` line ends, nothing quoted.
    let plain: String = std::iter::once(undex_daa::simulate::CSV_HEADER.to_string() + "\n")
        .chain(h.samples.iter().map(|s| {
            let cells: Vec<String> = [s.t_s, s.w_m, s.v_m_per_s, s.a_m_per_s2, s.p_total_pa]
                .into_iter()
                .map(undex_daa::numfmt::sig10)
                .collect();
            cells.join(",") + "\n"
        }))
        .collect();
    assert!(
        csv == plain,
        "{file}: the binary's CSV is not the plain format"
    );
    assert!(
        undex_daa::simulate::to_csv(&h) == plain,
        "{file}: the library's CSV is not the plain format"
    );
    assert_eq!(rows.len(), h.samples.len(), "{file}");
    assert_eq!(rows[0][0], 0.0);
    let scale = h.samples.iter().map(|s| s.w_m.abs()).fold(0.0, f64::max);
    for (r, s) in rows.iter().zip(&h.samples) {
        // 10 significant digits in the CSV.
        assert!((r[1] - s.w_m).abs() <= 1e-9 * scale, "{file} t = {}", s.t_s);
        assert!(
            (r[0] - s.t_s).abs() <= 1e-9 * s.t_s.max(1e-12),
            "{file}: CSV t = {} vs {}",
            r[0],
            s.t_s
        );
    }
}

fn solver(dt: f64, duration: f64, cavitation: bool) -> Solver {
    Solver {
        scheme: Scheme::Nsfd,
        time_step_s: dt,
        duration_s: duration,
        cavitation,
        output_every: 10,
        exact_output_interval: true,
        tolerance: undex_daa::simulate::accuracy::DEFAULT_TOLERANCE,
        time_step_auto: false,
    }
}

#[test]
fn rigid_plate_example_reproduces_sec_3_1() {
    // The gated reading of the springs (the rigid_plate case): four springs of 4.5 MN/m.
    let system = paper::rigid_plate_system(paper::rigid_plate_spring_readings()[0].1);
    compare("rigid_plate.toml", system, solver(1e-7, 4e-3, true));
}

#[test]
fn steel_step_example_reproduces_sec_3_2() {
    let system = ModalSystem::plate(
        Fluid::SEA_WATER,
        paper::steel_step_wave(),
        &Paper::bundled().unwrap().steel_plate(paper::THICK_SIDE_M),
        6,
        AddedMassModel::Greenspon,
    );
    compare("steel_step.toml", system, solver(1e-7, 1e-3, false));
}

/// The large-deflection example is the thin steel plate of Sec. 5.1 with the von Kármán
/// membrane (immovable edges), run by the library; its summary names the model and the slope.
#[test]
fn thin_steel_large_deflection_example_is_the_library_run() {
    let plate = Paper::bundled().unwrap().steel_plate(paper::THIN_SIDE_M);
    let system = ModalSystem::plate(
        Fluid::SEA_WATER,
        undex_daa::model::load::incident::IncidentWave::Step {
            peak_pressure_pa: 1e5,
        },
        &plate,
        6,
        AddedMassModel::PAPER_IMPROVED,
    )
    .with_membrane(&plate, undex_daa::model::membrane::InplaneEdges::Immovable)
    .unwrap();
    let mut s = solver(1e-6, 0.01, false);
    s.scheme = Scheme::Exact;
    compare("thin_steel_large_deflection.toml", system, s);
    let path = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("examples/scenarios/thin_steel_large_deflection.toml");
    let out = Command::new(env!("CARGO_BIN_EXE_undex-daa"))
        .arg("simulate")
        .arg(&path)
        .output()
        .unwrap();
    let err = String::from_utf8(out.stderr).unwrap();
    // With --stresses the membrane's share is in the centre stresses (its forces are checked in
    // the library, tests/model/large_deflection.rs); here the columns, and σx = σy at every row
    // of the square plate.
    let stressed = Command::new(env!("CARGO_BIN_EXE_undex-daa"))
        .arg("simulate")
        .arg(&path)
        .arg("--stresses")
        .output()
        .unwrap();
    crate::support::assert_success(&stressed);
    let csv = String::from_utf8(stressed.stdout).unwrap();
    let mut lines = csv.lines();
    assert!(
        lines
            .next()
            .unwrap()
            .contains("sigma_x_pa,sigma_y_pa,tau_xy_pa,von_mises_pa")
    );
    for line in lines {
        let v: Vec<f64> = line.split(',').map(|x| x.parse().unwrap()).collect();
        let (sx, sy) = (v[5], v[6]);
        assert!(
            (sx - sy).abs() <= 1e-6 * sx.abs().max(1.0),
            "σx {sx} against σy {sy}"
        );
    }
    assert!(
        err.contains("large deflection (von Kármán membrane, immovable in-plane edges)")
            && err.contains("largest slope")
            && !err.contains("limit of the linear small-deflection theory"),
        "{err}"
    );
}

#[test]
fn cfrp_example_reproduces_sec_3_3() {
    let system = ModalSystem::plate(
        Fluid::SEA_WATER,
        paper::cfrp_exponential_wave(),
        &Paper::bundled()
            .unwrap()
            .cfrp_plate(paper::THICK_SIDE_M, CfrpStacking::default()),
        12,
        AddedMassModel::Greenspon,
    );
    compare("cfrp_exponential.toml", system, solver(1e-7, 1e-3, false));
}

#[test]
fn simulate_writes_out_file_and_rejects_plate_cavitation() {
    let dir = tempfile::tempdir().unwrap();
    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("examples/scenarios/steel_step.toml");
    let out_file = dir.path().join("steel.csv");
    let out = Command::new(env!("CARGO_BIN_EXE_undex-daa"))
        .args([
            "simulate",
            src.to_str().unwrap(),
            "--out",
            out_file.to_str().unwrap(),
        ])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(0));
    let written = std::fs::read_to_string(&out_file).unwrap();
    assert!(
        written.starts_with("t_s,w_m,"),
        "{}",
        &written[..written.len().min(80)]
    );
    let text = std::fs::read_to_string(&src)
        .unwrap()
        .replace("cavitation = false", "cavitation = true");
    let bad = dir.path().join("cav.toml");
    std::fs::write(&bad, text).unwrap();
    let out = Command::new(env!("CARGO_BIN_EXE_undex-daa"))
        .args(["simulate", bad.to_str().unwrap()])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("cav.toml") && err.contains("solver.cavitation"),
        "{err}"
    );
}

#[test]
fn thin_cfrp_table5_example_is_the_table5_workload() {
    let paper = Paper::bundled().unwrap();
    let system = paper.table5_system(paper.table5_workload("thin_cfrp").unwrap());
    let solver = Solver {
        scheme: Scheme::Exact,
        output_every: 100,
        ..solver(1e-7, 8e-3, false)
    };
    compare("thin_cfrp_table5.toml", system, solver);
}
