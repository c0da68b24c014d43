//! Fuzz the reference-CSV parser and its cell accessors: never a panic.
#![no_main]
use libfuzzer_sys::fuzz_target;
use std::path::Path;

fuzz_target!(|data: &[u8]| {
    if let Ok(text) = std::str::from_utf8(data) {
        if let Ok(t) = undex_daa::reference::ReferenceTable::parse(Path::new("fuzz.csv"), text) {
            for i in 0..t.rows.len() {
                for c in t.header.clone() {
                    let _ = t.printed(i, &c);
                    let _ = t.number(i, &c);
                    let _ = t.find(&c, "x");
                }
            }
        }
    }
});
