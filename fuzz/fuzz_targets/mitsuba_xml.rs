#![no_main]
//! Fuzz target `mitsuba_xml`: see `fuzz/entry.rs` for what it calls.

#[path = "../entry.rs"]
mod entry;

libfuzzer_sys::fuzz_target!(|data: &[u8]| entry::mitsuba_xml(data));
