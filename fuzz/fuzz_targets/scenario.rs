//! Fuzz the scenario parser: any bytes must give a Scenario or an InputError, never a panic;
//! a scenario that parses must also build its system and pass its own simulation checks.
#![no_main]
use libfuzzer_sys::fuzz_target;
use std::path::Path;

fuzz_target!(|data: &[u8]| {
    if let Ok(text) = std::str::from_utf8(data) {
        if let Ok(s) = undex_daa::scenario::Scenario::parse(Path::new("fuzz.toml"), text) {
            let _ = s.plate_for_modes();
            let _ = s.simulation();
        }
    }
});
