//! Paper cases: each declares its inputs, its reference values with provenance and the
//! tolerance of each, in one module named after its source, and returns a
//! [`CaseOutput`](super::CaseOutput).

pub mod cfrp_exponential;
pub mod daa1_accuracy;
pub mod impulse_sweep;
pub mod large_deflection;
pub mod literature;
pub mod psi_sweep;
pub mod rigid_plate;
pub mod steel_step;
pub mod step_sweep;
pub mod stresses;
pub mod table3;
pub mod table4;
pub mod timing;
pub mod two_step_path;
