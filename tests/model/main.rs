//! The model and the time schemes against exact solutions and by property tests.
mod added_mass;
mod auto_step;
mod large_deflection;
mod properties;
mod retarded;
mod sweep;
mod verification;
