//! The examples as programs: the command lines of the measuring examples (`worst_case`,
//! `instructions`): `--help` prints the usage on standard output and exits 0; an unknown
//! flag prints it on standard error and exits 2; neither panics.
//!
//! The examples are run from the target directory of the test
//! (`target/<profile>/examples/`), after a `cargo build --example` of each.

use std::path::PathBuf;
use std::process::{Command, Output};

/// The path of example `name` in the target directory of this test.
fn example(name: &str) -> PathBuf {
    let exe = std::env::current_exe().expect("the test's own path");
    // target/<profile>/deps/<test> → target/<profile>/examples/<name>
    let dir = exe
        .parent()
        .and_then(|deps| deps.parent())
        .expect("target/<profile>")
        .join("examples");
    // Built (a moment where `cargo test` has built it already), so that a run of this test
    // alone does not run a stale binary.
    let mut build = Command::new(env!("CARGO"));
    build.args(["build", "--quiet", "--example", name]);
    if !cfg!(debug_assertions) {
        build.arg("--release");
    }
    let status = build.status().expect("cargo build");
    assert!(status.success(), "cargo build --example {name} failed");
    dir.join(format!("{name}{}", std::env::consts::EXE_SUFFIX))
}

fn check(name: &str) {
    let path = example(name);
    let run = |args: &[&str]| -> Output {
        Command::new(&path)
            .args(args)
            .output()
            .unwrap_or_else(|e| panic!("{name}: {e}"))
    };
    let text = |b: &[u8]| String::from_utf8_lossy(b).into_owned();
    for help in ["--help", "-h"] {
        let out = run(&[help]);
        let (stdout, stderr) = (text(&out.stdout), text(&out.stderr));
        assert_eq!(out.status.code(), Some(0), "{name} {help}: {stderr}");
        assert!(
            stdout.starts_with(&format!("usage: {name}")),
            "{name} {help}: {stdout}"
        );
        assert!(!stderr.contains("panicked"), "{name} {help}: {stderr}");
    }
    for bad in [&["--no-such-flag"][..], &["--seed"], &["--seed", "x"]] {
        let out = run(bad);
        let (stdout, stderr) = (text(&out.stdout), text(&out.stderr));
        assert_eq!(out.status.code(), Some(2), "{name} {bad:?}: {stderr}");
        assert!(
            stderr.contains(&format!("usage: {name}")),
            "{name} {bad:?}: {stderr}"
        );
        assert!(!stderr.contains("panicked"), "{name} {bad:?}: {stderr}");
        assert!(stdout.is_empty(), "{name} {bad:?}: {stdout}");
    }
}

#[test]
fn worst_case_usage() {
    check("worst_case");
}

#[test]
fn instructions_usage() {
    check("instructions");
}
