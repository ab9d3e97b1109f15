//! Kröger's Fig. 3 ("On-line trajectory generation: nonconstant motion constraints",
//! ICRA 2012): the one-DOF Type IV trajectory of eq. (13), from a state beyond both its
//! velocity and acceleration limits, drawn as `fig3.svg`: position, velocity, acceleration
//! and jerk over time, dashed lines at the bounds of the 11 segments, dotted lines at the
//! limits, the brake's intermediate pieces shaded and named. Run with
//! `cargo run --example paper_fig3 -- --out DIR` (default `target/plots/`).

#[path = "common/plot.rs"]
mod plot;
#[path = "common/usage.rs"]
mod usage;

use otg::{Input, Intermediate, Otg};
use plot::{COLORS, Figure, Legend, Line, Panel, Series, Span};
use std::process::ExitCode;

/// The number of segments of an intermediate piece (see [`Intermediate`]: a ramp, a hold).
fn segments_of(piece: Intermediate) -> usize {
    match piece {
        Intermediate::NegLin | Intermediate::PosLin => 1,
        Intermediate::PosLinNegLin | Intermediate::PosLinHld => 2,
        // PosLinHldNegLin, and any piece a later version adds (at most ramp, hold, ramp).
        _ => 3,
    }
}

/// Samples of the curve drawn over the whole duration.
const SAMPLES: usize = 700;

fn main() -> ExitCode {
    let about = "Writes fig3.svg: Kröger's Fig. 3, the Type IV example of eq. (13).";
    let dir = match plot::options_or_exit("paper_fig3", about, None) {
        Ok(opts) => opts.out,
        Err(code) => return code,
    };
    // Units: mm, mm/s, mm/s², mm/s³.
    let (vmax, amax, jmax) = (300.0, 300.0, 900.0);
    let mut input = Input::<1>::new([vmax], [amax], [jmax]);
    input.current_position = [-100.0];
    input.current_velocity = [-270.0];
    input.current_acceleration = [-450.0];
    input.target_position = [300.0];
    input.target_velocity = [-100.0];
    input.target_acceleration = [0.0];
    let traj = match Otg::<1>::new(0.001).calculate(&input) {
        Ok(traj) => traj,
        Err(e) => {
            eprintln!("paper_fig3: {e}");
            return ExitCode::FAILURE;
        }
    };
    let [prof] = traj.profiles();
    let duration = traj.duration();

    // Segment bounds, and the spans of the intermediate pieces.
    let mut bounds = vec![0.0];
    for s in prof.segments() {
        bounds.push(bounds[bounds.len() - 1] + s.duration);
    }
    let mut spans = Vec::new();
    let mut k = 0;
    for &piece in prof.intermediate() {
        let n = segments_of(piece);
        spans.push(Span {
            from: bounds[k],
            to: bounds[k + n],
            label: piece.as_str().to_owned(),
        });
        k += n;
    }

    // The samples, with every bound among them (the corners of the curves).
    let mut times: Vec<f64> = (0..=SAMPLES)
        .map(|i| duration * i as f64 / SAMPLES as f64)
        .chain(bounds.iter().copied())
        .collect();
    times.sort_by(f64::total_cmp);
    times.dedup();
    let states: Vec<_> = times.iter().map(|&t| (t, prof.at_time(t))).collect();
    let curve = |label: &str, f: &dyn Fn(&otg::DofState) -> f64| Series {
        label: label.to_owned(),
        color: COLORS[0],
        points: states.iter().map(|(t, s)| (*t, f(s))).collect(),
        ends: false,
    };
    // The jerk is constant on each segment: a step at each bound.
    let jerk: Vec<(f64, f64)> = prof
        .segments()
        .iter()
        .zip(bounds.windows(2))
        .flat_map(|(s, w)| [(w[0], s.jerk), (w[1], s.jerk)])
        .collect();
    let limits = |name: &str, x: f64, unit: &str| {
        vec![
            Line::Limit(x, format!("+{name} = {x} {unit}")),
            Line::Limit(-x, format!("−{name}")),
        ]
    };
    let names: Vec<&str> = prof.intermediate().iter().map(|p| p.as_str()).collect();
    let fig = Figure {
        title: "Kröger 2012, Fig. 3: the Type IV example of eq. (13)".to_owned(),
        subtitle: format!(
            "brake {} (shaded), then {}; {} segments, {duration:.3} s",
            names.join(" → "),
            prof.kind(),
            prof.segments().len()
        ),
        x_label: "time [s]".to_owned(),
        size: (800, 1000),
        lines: bounds.iter().map(|&t| Line::Bound(t)).collect(),
        spans,
        key: true,
        row: false,
        panels: vec![
            Panel {
                y_label: "position [mm]".to_owned(),
                series: vec![curve("position", &|s| s.position)],
                lines: vec![],
                legend: Legend::LowerRight,
            },
            Panel {
                y_label: "velocity [mm/s]".to_owned(),
                series: vec![curve("velocity", &|s| s.velocity)],
                lines: limits("Vmax", vmax, "mm/s"),
                legend: Legend::None,
            },
            Panel {
                y_label: "acceleration [mm/s²]".to_owned(),
                series: vec![curve("acceleration", &|s| s.acceleration)],
                lines: limits("Amax", amax, "mm/s²"),
                legend: Legend::None,
            },
            Panel {
                y_label: "jerk [mm/s³]".to_owned(),
                series: vec![Series {
                    label: "jerk".to_owned(),
                    color: COLORS[0],
                    points: jerk,
                    ends: false,
                }],
                lines: limits("Jmax", jmax, "mm/s³"),
                legend: Legend::None,
            },
        ],
    };
    let path = dir.join("fig3.svg");
    if let Err(e) = plot::draw(&path, &fig) {
        eprintln!("paper_fig3: {}: {e}", path.display());
        return ExitCode::FAILURE;
    }
    println!(
        "{}: {} segments, {duration:.6} s",
        path.display(),
        prof.segments().len()
    );
    ExitCode::SUCCESS
}
