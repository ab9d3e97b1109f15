//! Readers of the reference data (`tests/data/*.csv`, written by `tools/gen_reference.py`
//! and `tools/gen_reference_multi.py`) and the report that ends a campaign over it.

use otg::Input;

/// One row of a reference file written by `tools/gen_reference.py`.
#[derive(Clone, Debug)]
pub struct Case {
    pub id: usize,
    pub kind: String,
    pub input: Input<1>,
    /// Ruckig's duration, `None` where Ruckig failed.
    pub duration: Option<f64>,
    pub result: i64,
}

pub fn read_reference(path: &str) -> Vec<Case> {
    let text = std::fs::read_to_string(path).unwrap_or_else(|e| panic!("{path}: {e}"));
    let mut out = Vec::new();
    let mut header = true;
    for line in text.lines() {
        if line.starts_with('#') || line.trim().is_empty() {
            continue;
        }
        if header {
            header = false;
            continue;
        }
        let f: Vec<&str> = line.split(',').collect();
        assert_eq!(f.len(), 15, "bad line {line}");
        let x = |k: usize| -> f64 {
            f[k].parse()
                .unwrap_or_else(|_| panic!("bad float {}", f[k]))
        };
        let mut input = Input::new([x(8)], [x(10)], [x(12)]);
        input.current_position = [x(2)];
        input.current_velocity = [x(3)];
        input.current_acceleration = [x(4)];
        input.target_position = [x(5)];
        input.target_velocity = [x(6)];
        input.target_acceleration = [x(7)];
        input.min_velocity = Some([x(9)]);
        input.min_acceleration = Some([x(11)]);
        let result: i64 = f[13].parse().unwrap_or(-1);
        let d = x(14);
        out.push(Case {
            id: f[0].parse().unwrap_or(0),
            kind: f[1].to_string(),
            input,
            duration: if result >= 0 && d.is_finite() {
                Some(d)
            } else {
                None
            },
            result,
        });
    }
    out
}

/// Ends a campaign over reference cases: writes the failures to the file named by
/// `OTG_FAILURES_OUT` if set, prints the first `show`, and fails if there are any.
pub fn report(failures: &[String], cases: usize, show: usize) {
    if let Ok(path) = std::env::var("OTG_FAILURES_OUT") {
        let _ = std::fs::write(path, failures.join("\n"));
    }
    for f in failures.iter().take(show) {
        println!("{f}");
    }
    assert!(
        failures.is_empty(),
        "{} of {cases} cases failed",
        failures.len()
    );
}

/// One case of a multi-DOF reference file written by `tools/gen_reference_multi.py`.
#[derive(Clone, Debug)]
pub struct MultiCase<const N: usize> {
    pub id: usize,
    pub kind: String,
    pub input: Input<N>,
    /// Ruckig's synchronization time, `None` where Ruckig failed.
    pub duration: Option<f64>,
    pub result: i64,
}

pub fn read_reference_multi<const N: usize>(path: &str) -> Vec<MultiCase<N>> {
    let text = std::fs::read_to_string(path).unwrap_or_else(|e| panic!("{path}: {e}"));
    let mut out = Vec::new();
    for line in text.lines().filter(|l| !l.starts_with('#')).skip(1) {
        let f: Vec<&str> = line.split(',').collect();
        assert_eq!(f.len(), 4 + 11 * N, "bad line {line}");
        let x = |k: usize| -> f64 {
            f[k].parse()
                .unwrap_or_else(|_| panic!("bad float {}", f[k]))
        };
        let col = |field: usize| -> [f64; N] { std::array::from_fn(|i| x(4 + 11 * i + field)) };
        let input = input_of_columns(col);
        let result: i64 = f[2].parse().unwrap_or(-1);
        let d = x(3);
        out.push(MultiCase {
            id: f[0].parse().unwrap_or(0),
            kind: f[1].to_string(),
            input,
            duration: (result >= 0 && d.is_finite()).then_some(d),
            result,
        });
    }
    out
}

/// The input of a reference line whose per-DOF columns `col(field)` are, in this order,
/// p0, v0, a0, pf, vf, af, vmax, vmin, amax, amin, jmax (the layout of every generator in
/// `tools/`).
pub fn input_of_columns<const N: usize>(col: impl Fn(usize) -> [f64; N]) -> Input<N> {
    let mut input = Input::new(col(6), col(8), col(10));
    input.current_position = col(0);
    input.current_velocity = col(1);
    input.current_acceleration = col(2);
    input.target_position = col(3);
    input.target_velocity = col(4);
    input.target_acceleration = col(5);
    input.min_velocity = Some(col(7));
    input.min_acceleration = Some(col(9));
    input
}
