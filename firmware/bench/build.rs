//! Puts `memory.x` (the QEMU boards' map) where the linker script of `cortex-m-rt` looks for it,
//! and tells the image where the input set is (`OTG_BENCH_INPUTS`, written by
//! `firmware/bench-inputs`).
use std::{env, fs, path::PathBuf};

fn main() {
    let out = PathBuf::from(env::var_os("OUT_DIR").expect("OUT_DIR"));
    fs::copy("memory.x", out.join("memory.x")).expect("copy memory.x");
    println!("cargo:rustc-link-search={}", out.display());
    println!("cargo:rerun-if-changed=memory.x");
    println!("cargo:rerun-if-env-changed=OTG_BENCH_INPUTS");
    if env::var_os("OTG_BENCH_INPUTS").is_none() {
        panic!(
            "set OTG_BENCH_INPUTS to the directory firmware/bench-inputs wrote (tools/qemu_bench.sh does)"
        );
    }
}
