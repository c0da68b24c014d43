//! The command-line tool through the real binary: commands and exit codes, the examples'
//! reproduction of the paper cases, the bad-input corpus, and the file-safety rules.
#[path = "../support/mod.rs"]
mod support;

mod approach;
mod auto_step;
mod bad_input;
mod commands;
mod examples;
mod safety;
mod verdicts;

/// A light sweep scenario (a 0.1 m steel plate, 4 modes, 3 × 4 points), shared by the sweep
/// tests.
pub const LIGHT_SWEEP: &str = r#"
[load]
kind = "tnt"
charge_mass = 10.0
standoff = 20.0

[structure]
kind = "plate"
length_x = 0.1
length_y = 0.1
density = 7800
modes = 2
added_mass = "greenspon"
material = { kind = "isotropic", youngs_modulus = 200e9, poisson_ratio = 0.3, thickness = 5.76e-3 }

[solver]
scheme = "exact"
time_step = 1e-7
duration = 1e-3
output_every = 50

[sweep]
charge_mass = { from = 1.0, to = 100.0, points = 3 }
standoff = { from = 10.0, to = 100.0, points = 4, spacing = "linear" }
"#;
