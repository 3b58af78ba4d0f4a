#![no_main]
//! Fuzz target `curves`: see `fuzz/entry.rs` for what it calls.

#[path = "../entry.rs"]
mod entry;

libfuzzer_sys::fuzz_target!(|data: &[u8]| entry::curves(data));
