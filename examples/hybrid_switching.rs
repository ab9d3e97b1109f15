//! The six-DOF switching experiment of Kröger ("On-line trajectory generation:
//! nonconstant motion constraints", ICRA 2012, Figs. 4 and 5): a sensor-guided controller
//! moves six DOFs {x, y, z, φx, φy, φz} until the acceleration of one of them exceeds
//! Amax = 500 mm/s² (°/s²); at that cycle the loop switches to the generator, which
//! takes the state as it is (beyond its limits) and brings all six to a target pose at
//! rest (Type III), where they arrive at the same cycle.
//!
//! The sensor-guided phase is a stand-in for the paper's: a PID zero-force loop against a
//! simulated spring contact whose surface oscillates faster and faster (a chirp), the force
//! sensor noisy; deterministic for a seed. After the switch, `Otg::step` runs at 1 kHz
//! with its output fed back. Writes `fig4.svg` (position, velocity and acceleration over
//! time, the switch marked) and `fig5.svg` (the six trajectories in the
//! velocity–acceleration plane from the switch on), prints the switching and
//! synchronization times, and exits non-zero unless every DOF ended on target at the
//! same cycle. Run with `cargo run --example hybrid_switching -- --out DIR`.

#[path = "common/plot.rs"]
mod plot;
#[path = "common/rng.rs"]
mod rng;
#[path = "common/usage.rs"]
mod usage;

use otg::{DurationDiscretization, Input, Otg, Status};
use plot::{COLORS, Figure, Legend, Line, Panel, Series};
use std::process::ExitCode;

const DOFS: usize = 6;
const NAMES: [&str; DOFS] = ["x", "y", "z", "φx", "φy", "φz"];
const UNITS: [&str; DOFS] = ["mm", "mm", "mm", "°", "°", "°"];
/// The control cycle [s].
const CYCLE: f64 = 0.001;
/// The limits after the switch, per DOF [mm or °, /s, /s², /s³].
const VMAX: f64 = 200.0;
const AMAX: f64 = 500.0;
const JMAX: f64 = 1000.0;
/// The target pose, at rest.
const TARGET: [f64; DOFS] = [80.0, -40.0, 140.0, 20.0, -35.0, 60.0];
/// The sensor-guided phase ends by then at the latest [s], the whole run by `END` [s].
const SENSOR_END: f64 = 3.0;
const END: f64 = 10.0;
/// Cycles shown after the target is reached.
const TAIL: usize = 150;

/// One DOF of the simulated contact: a spring of stiffness `k` to a surface at
/// `c + amp·sin(θ(t))`, θ = ω0·t + chirp·t² (the frequency grows linearly in time).
struct Contact {
    k: f64,
    c: f64,
    amp: f64,
    omega0: f64,
    chirp: f64,
    phase: f64,
}

impl Contact {
    /// The surface's position, velocity and acceleration at `t`.
    fn surface(&self, t: f64) -> (f64, f64, f64) {
        let theta = self.phase + t * (self.omega0 + self.chirp * t);
        let (w, dw) = (self.omega0 + 2.0 * self.chirp * t, 2.0 * self.chirp);
        let (sin, cos) = (libm::sin(theta), libm::cos(theta));
        (
            self.c + self.amp * sin,
            self.amp * cos * w,
            self.amp * (cos * dw - sin * w * w),
        )
    }
}

/// The zero-force PID loop of one DOF: the acceleration command from the measured contact
/// force, low-pass filtered (time constant `tau`), its integral and its derivative.
struct Pid {
    kp: f64,
    ki: f64,
    kd: f64,
    tau: f64,
    filtered: f64,
    integral: f64,
}

impl Pid {
    fn command(&mut self, force: f64) -> f64 {
        let last = self.filtered;
        self.filtered += (force - last) * CYCLE / self.tau;
        self.integral += self.filtered * CYCLE;
        let derivative = (self.filtered - last) / CYCLE;
        self.kp * self.filtered + self.ki * self.integral + self.kd * derivative
    }
}

/// The state of every DOF at one cycle.
#[derive(Clone, Copy)]
struct Sample {
    t: f64,
    p: [f64; DOFS],
    v: [f64; DOFS],
    a: [f64; DOFS],
}

fn main() -> ExitCode {
    let about = "Writes fig4.svg and fig5.svg: Kröger's six-DOF switching experiment \
                 (Figs. 4 and 5), a simulated sensor-guided phase handing over to Otg::step.";
    let opts = match plot::options_or_exit("hybrid_switching", about, Some(2012)) {
        Ok(opts) => opts,
        Err(code) => return code,
    };
    match run(&opts) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("hybrid_switching: {e}");
            ExitCode::FAILURE
        }
    }
}

fn run(opts: &plot::Options) -> Result<(), Box<dyn std::error::Error>> {
    let mut rng = rng::Rng(opts.seed);
    let contacts: [Contact; DOFS] = core::array::from_fn(|i| Contact {
        k: 2.0,
        c: rng.uniform(-30.0, 30.0) + if i == 2 { 100.0 } else { 0.0 },
        amp: rng.uniform(3.0, 5.0),
        omega0: rng.uniform(4.0, 6.0),
        chirp: rng.uniform(3.0, 5.0),
        phase: rng.uniform(0.0, core::f64::consts::TAU),
    });
    // With the spring: natural frequency 2π·4 Hz, damping ratio 0.8.
    let wn = core::f64::consts::TAU * 4.0;
    let mut pids: [Pid; DOFS] = core::array::from_fn(|i| Pid {
        kp: wn * wn / contacts[i].k,
        ki: 0.2 * wn * wn / contacts[i].k,
        kd: 1.6 * wn / contacts[i].k,
        tau: 0.004,
        filtered: 0.0,
        integral: 0.0,
    });
    let noise = 0.004; // the force sensor's noise, uniform in ±noise

    // The sensor-guided phase: starts in contact, moving with the surface, the integral
    // term commanding the surface's acceleration.
    let start = contacts.each_ref().map(|c| c.surface(0.0));
    for (pid, q) in pids.iter_mut().zip(&start) {
        pid.integral = q.2 / pid.ki;
    }
    let mut s = Sample {
        t: 0.0,
        p: start.map(|q| q.0),
        v: start.map(|q| q.1),
        a: start.map(|q| q.2),
    };
    let mut samples = vec![s];
    let switched = loop {
        if s.a.iter().any(|a| a.abs() > AMAX) {
            break true;
        }
        if s.t > SENSOR_END {
            break false;
        }
        // The force measured now; the command acts over the next cycle.
        for i in 0..DOFS {
            let force = contacts[i].k * (contacts[i].surface(s.t).0 - s.p[i]) + noise * rng.sym();
            let a = pids[i].command(force);
            // The commanded acceleration, reached linearly over the cycle (constant jerk).
            let j = (a - s.a[i]) / CYCLE;
            s.p[i] += CYCLE * (s.v[i] + CYCLE * (s.a[i] / 2.0 + CYCLE * j / 6.0));
            s.v[i] += CYCLE * (s.a[i] + a) / 2.0;
            s.a[i] = a;
        }
        s.t = samples.len() as f64 * CYCLE;
        samples.push(s);
    };
    if !switched {
        return Err(format!("no DOF exceeded {AMAX} in {SENSOR_END} s").into());
    }
    let t_switch = s.t;
    let n_switch = samples.len() - 1;
    let beyond: Vec<&str> = (0..DOFS)
        .filter(|&i| s.a[i].abs() > AMAX)
        .map(|i| NAMES[i])
        .collect();

    // The generator, from the state at the switch, the output fed back.
    let mut input = Input::<DOFS>::new([VMAX; DOFS], [AMAX; DOFS], [JMAX; DOFS]);
    input.target_position = TARGET;
    input.duration_discretization = DurationDiscretization::Discrete;
    let mut otg = Otg::<DOFS>::new(CYCLE);
    let mut finished = None;
    let mut duration = 0.0;
    let mut cycle = 0_usize;
    while finished.is_none_or(|f| cycle < f + TAIL) {
        if s.t > END {
            return Err(format!("the target was not reached by {END} s").into());
        }
        input.current_position = s.p;
        input.current_velocity = s.v;
        input.current_acceleration = s.a;
        let out = otg.step(&input)?;
        if out.fallback.is_some() {
            return Err(format!("the safety layer ran at t = {} s", s.t).into());
        }
        cycle += 1;
        if cycle == 1 {
            duration = out.duration;
        }
        s = Sample {
            t: t_switch + cycle as f64 * CYCLE,
            p: out.new_position,
            v: out.new_velocity,
            a: out.new_acceleration,
        };
        samples.push(s);
        if out.status == Status::Finished && finished.is_none() {
            finished = Some(cycle);
        }
    }
    let finished = finished.unwrap_or(cycle);

    // The first cycle after the switch from which each DOF stays on target (at rest).
    let on_target = |q: &Sample, i: usize| {
        (q.p[i] - TARGET[i]).abs() <= 1e-9 * TARGET[i].abs().max(1.0)
            && q.v[i].abs() <= 1e-9
            && q.a[i].abs() <= 1e-9
    };
    let after = &samples[n_switch..];
    let arrival: Vec<usize> = (0..DOFS)
        .map(|i| {
            after
                .iter()
                .rposition(|q| !on_target(q, i))
                .map_or(0, |k| k + 1)
        })
        .collect();
    let t_sync = t_switch + finished as f64 * CYCLE;
    println!(
        "switching time:       {:.0} ms ({} beyond Amax = {AMAX})",
        1e3 * t_switch,
        beyond.join(", ")
    );
    println!(
        "synchronization time: {:.0} ms ({:.0} ms after the switch, {finished} cycles)",
        1e3 * t_sync,
        1e3 * duration
    );
    for i in 0..DOFS {
        let q = &samples[n_switch + arrival[i]];
        println!(
            "  {:<2} on target {:>8.3} {:<2} from cycle {} on (at rest: v = {:e}, a = {:e})",
            NAMES[i], q.p[i], UNITS[i], arrival[i], q.v[i], q.a[i]
        );
    }
    if arrival.iter().any(|&k| k != finished) {
        return Err(format!(
            "the DOFs reached their targets at cycles {arrival:?}, not all at cycle {finished}"
        )
        .into());
    }
    println!("every DOF on target at the same cycle ({finished} after the switch)");

    // Every third cycle drawn (a pixel is some 4 ms), and the switch and the arrival.
    let keep = |k: usize| k.is_multiple_of(3) || k == n_switch || k == n_switch + finished;
    let series = |f: &dyn Fn(&Sample, usize) -> f64, from: usize| -> Vec<Series> {
        (0..DOFS)
            .map(|i| Series {
                label: format!("{} [{}]", NAMES[i], UNITS[i]),
                color: COLORS[i],
                points: samples[from..]
                    .iter()
                    .enumerate()
                    .filter(|&(k, _)| keep(from + k))
                    .map(|(_, q)| (q.t, f(q, i)))
                    .collect(),
                ends: false,
            })
            .collect()
    };
    let pm = |x: f64, name: &str| {
        vec![
            Line::Limit(x, format!("+{name}")),
            Line::Limit(-x, format!("−{name}")),
        ]
    };
    let fig4 = Figure {
        title: "Kröger 2012, Fig. 4: six DOFs, sensor-guided, then Otg::step".to_owned(),
        subtitle: format!(
            "switch at {:.0} ms ({} beyond Amax = {AMAX} mm/s², °/s²), all on target at {:.0} ms",
            1e3 * t_switch,
            beyond.join(", "),
            1e3 * t_sync
        ),
        x_label: "time [s]".to_owned(),
        size: (800, 900),
        lines: vec![
            Line::Instant(t_switch, format!("switch, {:.0} ms", 1e3 * t_switch)),
            Line::Instant(t_sync, format!("on target, {:.0} ms", 1e3 * t_sync)),
        ],
        spans: vec![],
        key: false,
        row: true,
        panels: vec![
            Panel {
                y_label: "position [mm], [°]".to_owned(),
                series: series(&|q, i| q.p[i], 0),
                lines: vec![],
                legend: Legend::None,
            },
            Panel {
                y_label: "velocity [mm/s], [°/s]".to_owned(),
                series: series(&|q, i| q.v[i], 0),
                lines: pm(VMAX, "Vmax"),
                legend: Legend::None,
            },
            Panel {
                y_label: "acceleration [mm/s²], [°/s²]".to_owned(),
                series: series(&|q, i| q.a[i], 0),
                lines: pm(AMAX, "Amax"),
                legend: Legend::None,
            },
        ],
    };
    let fig5 = Figure {
        title: "Kröger 2012, Fig. 5: velocity–acceleration plane from the switch on".to_owned(),
        subtitle: format!(
            "from the state at {:.0} ms (dots) to the target at rest (crosses), {:.0} ms later",
            1e3 * t_switch,
            1e3 * duration
        ),
        x_label: "velocity [mm/s], [°/s]".to_owned(),
        size: (800, 660),
        lines: pm(VMAX, "Vmax"),
        spans: vec![],
        key: false,
        row: true,
        panels: vec![Panel {
            y_label: "acceleration [mm/s²], [°/s²]".to_owned(),
            series: (0..DOFS)
                .map(|i| Series {
                    label: format!("{} [{}]", NAMES[i], UNITS[i]),
                    color: COLORS[i],
                    points: samples[n_switch..=n_switch + finished]
                        .iter()
                        .enumerate()
                        .filter(|&(k, _)| keep(n_switch + k))
                        .map(|(_, q)| (q.v[i], q.a[i]))
                        .collect(),
                    ends: true,
                })
                .collect(),
            lines: pm(AMAX, "Amax"),
            legend: Legend::None,
        }],
    };
    for (name, fig) in [("fig4.svg", &fig4), ("fig5.svg", &fig5)] {
        let path = opts.out.join(name);
        plot::draw(&path, fig).map_err(|e| format!("{}: {e}", path.display()))?;
        println!("{}", path.display());
    }
    Ok(())
}
