//! Links the `spektral` executable at a fixed address instead of position-independent: the
//! dynamic loader then has none of its ~5,700 internal pointers to relocate at every start
//! (~250 k instructions and a few dozen copied pages, of a small scene's ~2 M instructions
//! and ~300 page faults for `spektral info`). The library, tests, benches and the Python
//! module are linked as before; the code itself is unchanged (still baseline x86-64).

fn main() {
    println!("cargo:rerun-if-changed=build.rs");
    let var = |k: &str| std::env::var(k).unwrap_or_default();
    if var("CARGO_CFG_TARGET_OS") == "linux" && var("CARGO_CFG_TARGET_ENV") == "gnu" {
        println!("cargo:rustc-link-arg-bins=-no-pie");
    }
}
