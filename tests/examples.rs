//! The examples as programs: the command lines of the measuring examples (`worst_case`,
//! `instructions`) and of the plotting ones (`paper_fig3`, `hybrid_switching`): `--help`
//! prints the usage on standard output and exits 0; an unknown flag prints it on standard
//! error and exits 2; neither panics.
//!
//! The examples are run from the target directory of the test
//! (`target/<profile>/examples/`), after a `cargo build --example` of each.

mod common;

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

#[test]
fn plotting_examples_usage() {
    check("paper_fig3");
    check("hybrid_switching");
}

/// The plotting examples write their figures where `--out` says, and `hybrid_switching`
/// reports every DOF on target at the same cycle (it exits non-zero otherwise).
#[test]
fn plotting_examples_draw() {
    let dir = std::env::temp_dir().join(format!("otg-plots-{}", std::process::id()));
    for (name, figures) in [
        ("paper_fig3", &["fig3.svg"][..]),
        ("hybrid_switching", &["fig4.svg", "fig5.svg"]),
    ] {
        let out = Command::new(example(name))
            .arg("--out")
            .arg(&dir)
            .output()
            .expect("the example runs");
        let stdout = String::from_utf8_lossy(&out.stdout);
        assert!(
            out.status.success(),
            "{name}: {stdout}{}",
            String::from_utf8_lossy(&out.stderr)
        );
        for f in figures {
            let svg = std::fs::read_to_string(dir.join(f)).expect("the figure");
            assert!(svg.starts_with("<svg") && svg.contains("</svg>"), "{f}");
        }
        if name == "hybrid_switching" {
            assert!(
                stdout.contains("every DOF on target at the same cycle"),
                "{stdout}"
            );
        }
    }
    let _ = std::fs::remove_dir_all(&dir);
}

/// `paper_example` prints the intermediate pieces and segment counts the calculation gives,
/// and its documentation names the same pieces (it once announced "four intermediate
/// segments (NegLin, NegLin, PosLinHld)", three names).
#[test]
fn paper_example_names_its_pieces() {
    let mut input = otg::Input::<1>::new([300.0], [300.0], [900.0]);
    input.current_position = [-100.0];
    input.current_velocity = [-270.0];
    input.current_acceleration = [-450.0];
    input.target_position = [300.0];
    input.target_velocity = [-100.0];
    let traj = otg::Otg::<1>::new(0.001)
        .calculate(&input)
        .expect("a trajectory");
    let prof = &traj.profiles()[0];
    let names: Vec<&str> = prof.intermediate().iter().map(|p| p.as_str()).collect();
    let n: usize = prof
        .intermediate()
        .iter()
        .map(|&p| common::piece_len(p))
        .sum();
    let out = Command::new(example("paper_example"))
        .output()
        .expect("paper_example runs");
    assert!(out.status.success());
    let stdout = String::from_utf8_lossy(&out.stdout);
    let line = format!(
        "intermediate: {} pieces of {n} segments: {}",
        names.len(),
        names.join(" → ")
    );
    assert!(stdout.contains(&line), "{line:?} not in\n{stdout}");
    let main = format!(
        "main profile: {}, {} segments",
        prof.kind(),
        prof.segments().len() - n
    );
    assert!(stdout.contains(&main), "{main:?} not in\n{stdout}");
    let source = include_str!("../examples/paper_example.rs");
    let said = match names.as_slice() {
        [a, b, c] => format!(
            "three pieces, {a}, {b} and {c}, of {} segments",
            ["zero", "one", "two", "three", "four", "five"][n]
        ),
        _ => panic!("the paper's example has three pieces, not {names:?}"),
    };
    let doc: String = source
        .lines()
        .take_while(|l| l.starts_with("//!"))
        .map(|l| l.trim_start_matches("//!").trim())
        .collect::<Vec<_>>()
        .join(" ");
    assert!(
        doc.contains(&said),
        "{said:?} not in the documentation: {doc}"
    );
}

/// `firmware_loop` runs to its end: it asserts itself that every commanded state follows
/// from the one before within the jerk limit, also in the cycles that reject the corrupted
/// setpoint (where it once commanded the last position again while reporting a velocity
/// of 0.2 m/s), and its table shows the axes moving on in those cycles.
#[test]
fn firmware_loop_moves_on_through_rejected_setpoints() {
    let out = Command::new(example("firmware_loop"))
        .output()
        .expect("firmware_loop runs");
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(
        out.status.success(),
        "{stdout}{}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert!(stdout.contains("5 cycles rejected"), "{stdout}");
    // The x positions of the rejected cycles' rows: all different.
    let mut xs: Vec<&str> = stdout
        .lines()
        .filter(|l| l.ends_with("corrupted setpoint"))
        .filter_map(|l| l.split_whitespace().nth(2))
        .collect();
    assert_eq!(xs.len(), 5, "{stdout}");
    xs.dedup();
    assert_eq!(
        xs.len(),
        5,
        "the axes stand still while rejecting:\n{stdout}"
    );
}

/// `worst_case --dump` writes the inputs it times, whole: solved by `cli`, every dumped
/// line gives the duration `instructions` reports for the same input of the same set
/// (the sets with minimum durations, `Discrete`, phase and per-DOF modes, disabled DOFs,
/// velocity control, position limits and infinite limits among them).
#[test]
fn worst_case_dumps_the_timed_inputs() {
    let count = 3;
    let dir = std::env::temp_dir().join(format!("otg-dump-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("a temporary directory");
    let (cli, instructions) = (example("cli"), example("instructions"));
    for set in [
        "fixed",
        "stretch",
        "replan_slow",
        "velocity_mixed",
        "position_limits",
        "lower_orders",
    ] {
        let file = dir.join(format!("{set}.jsonl"));
        let out = Command::new(example("worst_case"))
            .args(["--count", &count.to_string(), "--reps", "1", "--set", set])
            .arg("--dump")
            .arg(&file)
            .output()
            .expect("worst_case runs");
        assert!(out.status.success(), "worst_case --set {set}");
        let lines = std::fs::read_to_string(&file).expect("the dump");
        let lines: Vec<&str> = lines.lines().collect();
        assert_eq!(lines.len(), 4 * count, "{set}");
        for (k, line) in lines.iter().enumerate() {
            let (dofs, index) = ([1, 3, 6, 7][k / count], k % count);
            let mut run = Command::new(&cli)
                .stdin(std::process::Stdio::piped())
                .stdout(std::process::Stdio::piped())
                .spawn()
                .expect("cli runs");
            std::io::Write::write_all(
                &mut run.stdin.take().expect("cli's input"),
                format!("{line}\n").as_bytes(),
            )
            .expect("cli reads");
            let solved = run.wait_with_output().expect("cli ends");
            let solved = String::from_utf8_lossy(&solved.stdout);
            let counted = Command::new(&instructions)
                .args(["--set", set, "--dofs", &dofs.to_string()])
                .args(["--index", &index.to_string()])
                .output()
                .expect("instructions runs");
            let counted = String::from_utf8_lossy(&counted.stdout);
            let expected = if counted.contains(": error") {
                "\"status\":\"error\"".to_string()
            } else {
                let t = counted
                    .split("duration ")
                    .nth(1)
                    .and_then(|s| s.split(' ').next())
                    .unwrap_or_else(|| panic!("instructions prints the duration: {counted}"));
                format!("\"duration\":{t},")
            };
            assert!(
                solved.contains(&expected),
                "{set} {dofs} DOFs input {index}: instructions {counted}, cli {solved}"
            );
        }
    }
    let _ = std::fs::remove_dir_all(&dir);
}
