#![no_main]
//! Fuzz target `text`: see `fuzz/entry.rs` for what it calls.

#[path = "../entry.rs"]
mod entry;

libfuzzer_sys::fuzz_target!(|data: &[u8]| entry::text_file(data));
