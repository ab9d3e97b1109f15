//! JSON-lines front end to the generator, for driving it from other languages and checking
//! it against other implementations (see `tools/check_cli.py`).
//!
//! Reads one input object per line on stdin and writes one output object per line on
//! stdout, in the same order. Empty lines are skipped. A line that cannot be used (bad
//! JSON, missing fields, wrong array lengths, an unsupported option, or an input the
//! generator rejects) gets `{"status":"error","error":"..."}`; the program never stops on
//! a bad line.
//!
//! ```text
//! cargo run --release --example cli -- [--sample K] [--timing R] [--extrema] \
//!     [--precision f64|f32] < inputs.jsonl
//! ```
//!
//! `--precision f32` solves with the single-precision generator (`Otg<N, f32>`): every
//! number of the input is read as f64 and rounded to the nearest f32, and every number of
//! the output is printed in the shortest form that reads back to the same f32 (its range:
//! `otg::Float::MAX_MAGNITUDE` and its siblings for f32). The default is f64.
//!
//! Input (optional fields may be absent or `null`; `cycle_time` defaults to 0.001 s):
//!
//! ```text
//! {"dofs":N, "current_position":[..], "current_velocity":[..], "current_acceleration":[..],
//!  "target_position":[..], "target_velocity":[..], "target_acceleration":[..],
//!  "max_velocity":[..], "max_acceleration":[x|"inf", ..], "max_jerk":[x|"inf", ..],
//!  "min_velocity":[..]?, "min_acceleration":[x|"-inf", ..]?,
//!  "min_position":[x|null, ..]?, "max_position":[x|null, ..]? (null: no limit on that DOF),
//!  "synchronization":"time"|"phase"|"none"|"time_if_necessary"?,
//!  "per_dof_synchronization":["time"|"phase"|"none"|"time_if_necessary", ..]?,
//!  "control_interface":"position"|"velocity"|["position"|"velocity", ..]?,
//!  "discretization":"continuous"|"discrete"?, "cycle_time":s?, "minimum_duration":s?,
//!  "enabled":[bool..]?}
//! ```
//!
//! Output:
//!
//! ```text
//! {"status":"working"|"finished"|"error", "error":"..."?, "duration":s, "dof_durations":[..],
//!  "min_durations":[..], "limiting_dof":i|null, "phase_synchronized":bool,
//!  "profiles":[{"intermediate":[names], "main":"name"}, ..],
//!  "new_position":[..], "new_velocity":[..], "new_acceleration":[..], "new_jerk":[..],
//!  "samples":{"t":[..], "position":[[..]..], "velocity":.., "acceleration":.., "jerk":..}?,
//!  "position_extrema":[{"min":x, "t_min":s, "max":x, "t_max":s}, ..]?,
//!  "velocity_extrema":[..]?, "acceleration_extrema":[..]?, "calc_ns":ns?}
//! ```
//!
//! `max_jerk` `"inf"` asks for the second order (acceleration-limited), with
//! `max_acceleration` `"inf"` too for the first (velocity-limited); JSON has no infinity
//! and serde_json rejects `1e999` as out of range, so the infinite limits are the strings
//! `"inf"` (and `"-inf"` for `min_acceleration`).
//! `synchronization` defaults to `"time"`, `discretization` to `"continuous"`;
//! `per_dof_synchronization`, where given, holds every DOF's mode in its place
//! ([`otg::Input::per_dof_synchronization`]). `control_interface` defaults to
//! `"position"`; one name sets [`otg::Input::control_interface`], an array of names
//! [`otg::Input::per_dof_control_interface`]. A DOF under velocity control ignores its
//! `target_position` (which may be left out where every DOF is under velocity control).
//! `status` and `new_*` come from one [`otg::Otg::step`] on a fresh generator (the state one
//! cycle later); `duration`, `dof_durations` and `profiles` from its trajectory;
//! `min_durations` from [`otg::Otg::min_durations`] (every DOF's).
//! `--sample K` adds K+1 samples of [`otg::Trajectory::at_time`] evenly spaced from 0 to the
//! duration (`position[i][k]` is DOF `i` at `t[k]`; the jerk is that of the segment starting
//! at `t[k]`). `--extrema` adds each DOF's extrema of position, velocity and acceleration
//! on the trajectory, with their first times ([`otg::Trajectory::position_extrema`] and
//! its siblings). `--timing R` adds `calc_ns`, the fastest of R full calculations
//! ([`otg::Otg::calculate`], no cache) in nanoseconds. `dofs` may be 1 to 16.
//!
//! Numbers are read correctly rounded and written in the shortest form that reads back to
//! the same `f64`. Unknown fields are an error, so that a misspelt
//! optional field is not silently ignored.

use std::hint::black_box;
use std::io::{self, BufRead, BufReader, BufWriter, Write};
use std::process::ExitCode;
use std::time::Instant;

use otg::{
    ControlInterface, DurationDiscretization, Extrema, Input, Otg, Status, Synchronization,
    Trajectory,
};
use serde::{Deserialize, Serialize};

/// Control cycle when the input gives none, in seconds.
const DEFAULT_CYCLE_TIME: f64 = 0.001;

/// Largest number of DOFs the CLI dispatches to.
const MAX_DOFS: usize = 16;

/// One input line, before its arrays are checked against `dofs`. Absent and `null`
/// optional fields are `None`; unknown fields are an error. serde_json reads numbers
/// correctly rounded (its `float_roundtrip` feature), so a state given exactly on a limit
/// stays on it.
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct Request {
    dofs: usize,
    current_position: Vec<f64>,
    current_velocity: Vec<f64>,
    current_acceleration: Vec<f64>,
    #[serde(default)]
    target_position: Vec<f64>,
    target_velocity: Vec<f64>,
    target_acceleration: Vec<f64>,
    max_velocity: Vec<f64>,
    #[serde(deserialize_with = "limits")]
    max_acceleration: Vec<f64>,
    #[serde(deserialize_with = "limits")]
    max_jerk: Vec<f64>,
    min_velocity: Option<Vec<f64>>,
    #[serde(default, deserialize_with = "optional_limits")]
    min_acceleration: Option<Vec<f64>>,
    min_position: Option<Vec<Option<f64>>>,
    max_position: Option<Vec<Option<f64>>>,
    synchronization: Option<String>,
    per_dof_synchronization: Option<Vec<String>>,
    control_interface: Option<ControlInterfaces>,
    discretization: Option<String>,
    cycle_time: Option<f64>,
    minimum_duration: Option<f64>,
    enabled: Option<Vec<bool>>,
}

/// A limit: a number, or the string `"inf"` or `"-inf"` (JSON has no infinity, and
/// serde_json rejects `1e999` as out of range).
#[derive(Deserialize)]
#[serde(untagged)]
enum Limit {
    Number(f64),
    Name(String),
}

impl Limit {
    fn value(self) -> Result<f64, String> {
        match self {
            Limit::Number(x) => Ok(x),
            Limit::Name(s) => match s.as_str() {
                "inf" | "+inf" | "infinity" => Ok(f64::INFINITY),
                "-inf" | "-infinity" => Ok(f64::NEG_INFINITY),
                other => Err(format!(
                    "unknown limit {other:?} (expected a number, \"inf\" or \"-inf\")"
                )),
            },
        }
    }
}

/// An array of [`Limit`]s (`max_acceleration`, `max_jerk`).
fn limits<'de, D: serde::Deserializer<'de>>(d: D) -> Result<Vec<f64>, D::Error> {
    Vec::<Limit>::deserialize(d)?
        .into_iter()
        .map(Limit::value)
        .collect::<Result<_, _>>()
        .map_err(serde::de::Error::custom)
}

/// An optional array of [`Limit`]s (`min_acceleration`).
fn optional_limits<'de, D: serde::Deserializer<'de>>(d: D) -> Result<Option<Vec<f64>>, D::Error> {
    Option::<Vec<Limit>>::deserialize(d)?
        .map(|v| v.into_iter().map(Limit::value).collect::<Result<_, _>>())
        .transpose()
        .map_err(serde::de::Error::custom)
}

/// The input's `control_interface`: one name for every DOF, or one per DOF.
#[derive(Deserialize)]
#[serde(untagged)]
enum ControlInterfaces {
    All(String),
    PerDof(Vec<String>),
}

/// The input's control interface name (absent: position).
fn control_interface(name: &str) -> Result<ControlInterface, String> {
    match name {
        "position" => Ok(ControlInterface::Position),
        "velocity" => Ok(ControlInterface::Velocity),
        other => Err(format!(
            "unknown control_interface {other:?} (expected \"position\" or \"velocity\")"
        )),
    }
}

/// The request on one input line.
fn request(line: &[u8]) -> Result<Request, String> {
    serde_json::from_slice(line).map_err(|e| e.to_string())
}

#[derive(Serialize)]
struct ProfileOut {
    intermediate: Vec<&'static str>,
    main: &'static str,
}

#[derive(Serialize)]
struct Samples<F> {
    t: Vec<F>,
    position: Vec<Vec<F>>,
    velocity: Vec<Vec<F>>,
    acceleration: Vec<Vec<F>>,
    jerk: Vec<Vec<F>>,
}

/// One successful output line.
#[derive(Serialize)]
struct Response<F> {
    status: &'static str,
    duration: F,
    dof_durations: Vec<F>,
    min_durations: Vec<F>,
    limiting_dof: Option<usize>,
    phase_synchronized: bool,
    profiles: Vec<ProfileOut>,
    new_position: Vec<F>,
    new_velocity: Vec<F>,
    new_acceleration: Vec<F>,
    new_jerk: Vec<F>,
    #[serde(skip_serializing_if = "Option::is_none")]
    samples: Option<Samples<F>>,
    #[serde(skip_serializing_if = "Option::is_none")]
    position_extrema: Option<Vec<ExtremaOut<F>>>,
    #[serde(skip_serializing_if = "Option::is_none")]
    velocity_extrema: Option<Vec<ExtremaOut<F>>>,
    #[serde(skip_serializing_if = "Option::is_none")]
    acceleration_extrema: Option<Vec<ExtremaOut<F>>>,
    #[serde(skip_serializing_if = "Option::is_none")]
    calc_ns: Option<u64>,
}

/// One DOF's extrema of one quantity.
#[derive(Serialize)]
struct ExtremaOut<F> {
    min: F,
    t_min: F,
    max: F,
    t_max: F,
}

impl<F: Real> From<Extrema<F>> for ExtremaOut<F> {
    fn from(e: Extrema<F>) -> Self {
        Self {
            min: e.min,
            t_min: e.t_min,
            max: e.max,
            t_max: e.t_max,
        }
    }
}

/// An output line for an input that could not be used.
#[derive(Serialize)]
struct ErrorResponse<'a> {
    status: &'static str,
    error: &'a str,
}

/// Command-line options.
#[derive(Clone, Copy, Default)]
struct Options {
    /// Number of sample intervals (`--sample K`).
    sample: Option<usize>,
    /// Repetitions of the timed calculation (`--timing R`).
    timing: Option<u32>,
    /// Whether to add the extrema (`--extrema`).
    extrema: bool,
    /// Whether to solve in single precision (`--precision f32`).
    single: bool,
}

/// The precision the generator computes in: `f64`, or `f32` with `--precision f32` (the
/// input's numbers, read as f64, rounded to f32; the output printed in f32's shortest form).
trait Real:
    otg::Float + Serialize + std::ops::Mul<Output = Self> + std::ops::Div<Output = Self>
{
    /// The nearest value.
    fn of(x: f64) -> Self;
    /// Negative and positive infinity.
    const INFINITIES: (Self, Self);
}

impl Real for f64 {
    fn of(x: f64) -> Self {
        x
    }
    const INFINITIES: (Self, Self) = (f64::NEG_INFINITY, f64::INFINITY);
}

impl Real for f32 {
    fn of(x: f64) -> Self {
        x as f32
    }
    const INFINITIES: (Self, Self) = (f32::NEG_INFINITY, f32::INFINITY);
}

const USAGE: &str = "usage: cli [--sample K] [--timing R] [--extrema] [--precision f64|f32] < inputs.jsonl > outputs.jsonl";

fn parse_args() -> Result<Options, String> {
    let mut opts = Options::default();
    let mut args = std::env::args().skip(1);
    while let Some(arg) = args.next() {
        let mut count = |name: &str| -> Result<usize, String> {
            let v = args.next().ok_or_else(|| format!("{name} needs a value"))?;
            match v.parse::<usize>() {
                Ok(n) if n >= 1 => Ok(n),
                _ => Err(format!("{name}: expected a positive integer, got {v:?}")),
            }
        };
        match arg.as_str() {
            "--sample" => opts.sample = Some(count("--sample")?),
            "--extrema" => opts.extrema = true,
            "--precision" => match args.next().as_deref() {
                Some("f64") => opts.single = false,
                Some("f32") => opts.single = true,
                v => return Err(format!("--precision: expected f64 or f32, got {v:?}")),
            },
            "--timing" => {
                let r = count("--timing")?;
                opts.timing =
                    Some(u32::try_from(r).map_err(|_| "--timing: too large".to_string())?);
            }
            "-h" | "--help" => {
                println!("{USAGE}");
                std::process::exit(0);
            }
            _ => return Err(format!("unknown argument {arg:?}")),
        }
    }
    Ok(opts)
}

/// The one place that maps the input's `synchronization` onto the library's (absent:
/// the library's default, time synchronization).
fn synchronization(name: Option<&str>) -> Result<Synchronization, String> {
    match name {
        None | Some("time") => Ok(Synchronization::Time),
        Some("phase") => Ok(Synchronization::Phase),
        Some("none") => Ok(Synchronization::None),
        Some("time_if_necessary") => Ok(Synchronization::TimeIfNecessary),
        Some(other) => Err(format!(
            "unknown synchronization {other:?} (expected \"time\", \"phase\", \"none\" or \
             \"time_if_necessary\")"
        )),
    }
}

/// The input's `discretization` (absent: continuous).
fn discretization(name: Option<&str>) -> Result<DurationDiscretization, String> {
    match name {
        None | Some("continuous") => Ok(DurationDiscretization::Continuous),
        Some("discrete") => Ok(DurationDiscretization::Discrete),
        Some(other) => Err(format!(
            "unknown discretization {other:?} (expected \"continuous\" or \"discrete\")"
        )),
    }
}

fn array<const N: usize, F: Real>(field: &str, v: &[f64]) -> Result<[F; N], String> {
    let v: [f64; N] = v
        .try_into()
        .map_err(|_| format!("{field} has length {}, expected dofs = {N}", v.len()))?;
    Ok(v.map(F::of))
}

/// The library input for `N` DOFs.
fn input<const N: usize, F: Real>(r: &Request) -> Result<Input<N, F>, String> {
    let mut inp = Input::<N, F>::new(
        array("max_velocity", &r.max_velocity)?,
        array("max_acceleration", &r.max_acceleration)?,
        array("max_jerk", &r.max_jerk)?,
    );
    inp.current_position = array("current_position", &r.current_position)?;
    inp.current_velocity = array("current_velocity", &r.current_velocity)?;
    inp.current_acceleration = array("current_acceleration", &r.current_acceleration)?;
    // (Left out, zeros: allowed where every DOF is under velocity control, checked below.)
    if !r.target_position.is_empty() {
        inp.target_position = array("target_position", &r.target_position)?;
    }
    inp.target_velocity = array("target_velocity", &r.target_velocity)?;
    inp.target_acceleration = array("target_acceleration", &r.target_acceleration)?;
    inp.min_velocity = r
        .min_velocity
        .as_deref()
        .map(|v| array("min_velocity", v))
        .transpose()?;
    inp.min_acceleration = r
        .min_acceleration
        .as_deref()
        .map(|v| array("min_acceleration", v))
        .transpose()?;
    let bound = |field: &str, v: &[Option<f64>], none: F| -> Result<[F; N], String> {
        let v: Vec<F> = v.iter().map(|x| x.map_or(none, F::of)).collect();
        v.try_into()
            .map_err(|v: Vec<F>| format!("{field} has length {}, expected dofs = {N}", v.len()))
    };
    inp.min_position = r
        .min_position
        .as_deref()
        .map(|v| bound("min_position", v, F::INFINITIES.0))
        .transpose()?;
    inp.max_position = r
        .max_position
        .as_deref()
        .map(|v| bound("max_position", v, F::INFINITIES.1))
        .transpose()?;
    if let Some(enabled) = &r.enabled {
        inp.enabled = enabled
            .as_slice()
            .try_into()
            .map_err(|_| format!("enabled has length {}, expected dofs = {N}", enabled.len()))?;
    }
    inp.minimum_duration = r.minimum_duration.map(F::of);
    inp.duration_discretization = discretization(r.discretization.as_deref())?;
    inp.synchronization = synchronization(r.synchronization.as_deref())?;
    if let Some(modes) = &r.per_dof_synchronization {
        let modes = modes
            .iter()
            .map(|m| synchronization(Some(m)))
            .collect::<Result<Vec<_>, _>>()?;
        inp.per_dof_synchronization = Some(modes.as_slice().try_into().map_err(|_| {
            format!(
                "per_dof_synchronization has length {}, expected dofs = {N}",
                modes.len()
            )
        })?);
    }
    match &r.control_interface {
        None => {}
        Some(ControlInterfaces::All(name)) => inp.control_interface = control_interface(name)?,
        Some(ControlInterfaces::PerDof(names)) => {
            let names = names
                .iter()
                .map(|m| control_interface(m))
                .collect::<Result<Vec<_>, _>>()?;
            inp.per_dof_control_interface = Some(names.as_slice().try_into().map_err(|_| {
                format!(
                    "control_interface has length {}, expected dofs = {N}",
                    names.len()
                )
            })?);
        }
    }
    let velocity = |i: usize| {
        inp.per_dof_control_interface
            .map_or(inp.control_interface, |c| c[i])
            == ControlInterface::Velocity
    };
    if r.target_position.is_empty() && !(0..N).all(velocity) {
        return Err("target_position is missing (needed by the position DOFs)".into());
    }
    Ok(inp)
}

fn samples<const N: usize, F: Real>(traj: &Trajectory<N, F>, k: usize) -> Samples<F> {
    let d = traj.duration();
    let t: Vec<F> = (0..=k)
        .map(|i| {
            if i == k {
                d
            } else {
                d * F::of(i as f64) / F::of(k as f64)
            }
        })
        .collect();
    let empty = || vec![Vec::with_capacity(t.len()); N];
    let mut s = Samples {
        t: Vec::new(),
        position: empty(),
        velocity: empty(),
        acceleration: empty(),
        jerk: empty(),
    };
    for &ti in &t {
        let st = traj.at_time(ti);
        for i in 0..N {
            s.position[i].push(st.position[i]);
            s.velocity[i].push(st.velocity[i]);
            s.acceleration[i].push(st.acceleration[i]);
            s.jerk[i].push(st.jerk[i]);
        }
    }
    s.t = t;
    s
}

/// Every DOF's extrema of one quantity, with `--extrema`.
fn extrema<F: Real>(
    opts: Options,
    n: usize,
    query: impl Fn(usize) -> Option<Extrema<F>>,
) -> Option<Vec<ExtremaOut<F>>> {
    opts.extrema
        .then(|| (0..n).filter_map(&query).map(ExtremaOut::from).collect())
}

/// Fastest of `reps` full calculations, in nanoseconds: `Otg::calculate_into`, into a
/// trajectory kept across the repetitions (as Ruckig's `calculate` fills the trajectory it
/// is given).
fn time_calculation<const N: usize, F: Real>(otg: &Otg<N, F>, inp: &Input<N, F>, reps: u32) -> u64 {
    let mut best = u128::MAX;
    let mut traj = Trajectory::idle();
    for _ in 0..reps {
        let start = Instant::now();
        let r = black_box(otg).calculate_into(black_box(inp), black_box(&mut traj));
        let ns = start.elapsed().as_nanos();
        black_box(r).ok();
        best = best.min(ns);
    }
    u64::try_from(best).unwrap_or(u64::MAX)
}

fn run<const N: usize, F: Real>(r: &Request, opts: Options) -> Result<Response<F>, String> {
    let inp = input::<N, F>(r)?;
    let mut otg = Otg::<N, F>::new(F::of(r.cycle_time.unwrap_or(DEFAULT_CYCLE_TIME)));
    let out = otg.step(&inp).map_err(|e| e.to_string())?;
    // A solver failure is reported as such, not hidden by the safety layer of `step`.
    if let Some(f) = out.fallback {
        return Err(f.error.to_string());
    }
    let traj = *otg
        .trajectory()
        .ok_or("no trajectory after a successful step")?;
    let calc_ns = opts.timing.map(|reps| time_calculation(&otg, &inp, reps));
    Ok(Response {
        status: match out.status {
            Status::Working => "working",
            Status::Finished => "finished",
        },
        duration: traj.duration(),
        dof_durations: traj.profiles().iter().map(|p| p.duration()).collect(),
        min_durations: otg.min_durations(&inp).map_err(|e| e.to_string())?.to_vec(),
        limiting_dof: traj.limiting_dof(),
        phase_synchronized: traj.phase_synchronized(),
        profiles: traj
            .profiles()
            .iter()
            .map(|p| ProfileOut {
                intermediate: p.intermediate().iter().map(|x| x.as_str()).collect(),
                main: p.kind().as_str(),
            })
            .collect(),
        new_position: out.new_position.to_vec(),
        new_velocity: out.new_velocity.to_vec(),
        new_acceleration: out.new_acceleration.to_vec(),
        new_jerk: out.new_jerk.to_vec(),
        samples: opts.sample.map(|k| samples(&traj, k)),
        position_extrema: extrema(opts, N, |i| traj.position_extrema(i)),
        velocity_extrema: extrema(opts, N, |i| traj.velocity_extrema(i)),
        acceleration_extrema: extrema(opts, N, |i| traj.acceleration_extrema(i)),
        calc_ns,
    })
}

/// Calls `run::<N, F>` for the request's `dofs`, N in 1..=16, and serializes its response.
macro_rules! dispatch {
    ($r:expr, $opts:expr, $f:ty; $($n:literal)*) => {
        match $r.dofs {
            $($n => run::<$n, $f>($r, $opts).map(|resp| serde_json::to_vec(&resp)),)*
            d => Err(format!("dofs must be 1 to {MAX_DOFS}, got {d}")),
        }
    };
}

/// The output line (without newline) for one input line.
fn handle(line: &[u8], opts: Options) -> Vec<u8> {
    let result = request(line)
        .map_err(|e| format!("bad input: {e}"))
        .and_then(|r| {
            if opts.single {
                dispatch!(&r, opts, f32; 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16)
            } else {
                dispatch!(&r, opts, f64; 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16)
            }
        });
    let json = match result {
        Ok(json) => json,
        Err(e) => serde_json::to_vec(&ErrorResponse {
            status: "error",
            error: &e,
        }),
    };
    json.unwrap_or_else(|e| {
        format!("{{\"status\":\"error\",\"error\":\"cannot serialize: {e}\"}}").into_bytes()
    })
}

fn process(opts: Options) -> io::Result<()> {
    let mut reader = BufReader::with_capacity(1 << 16, io::stdin().lock());
    let mut writer = BufWriter::with_capacity(1 << 16, io::stdout().lock());
    let mut line = Vec::new();
    loop {
        // Flush whenever the next read may block: a batch through a pipe is written in large
        // chunks, an interactive caller gets each answer as soon as it is computed.
        if reader.buffer().is_empty() {
            writer.flush()?;
        }
        line.clear();
        if reader.read_until(b'\n', &mut line)? == 0 {
            break;
        }
        if line.trim_ascii().is_empty() {
            continue;
        }
        writer.write_all(&handle(line.trim_ascii(), opts))?;
        writer.write_all(b"\n")?;
    }
    writer.flush()
}

fn main() -> ExitCode {
    let opts = match parse_args() {
        Ok(o) => o,
        Err(e) => {
            eprintln!("cli: {e}\n{USAGE}");
            return ExitCode::from(2);
        }
    };
    match process(opts) {
        Ok(()) => ExitCode::SUCCESS,
        // The reader went away: nothing left to do.
        Err(e) if e.kind() == io::ErrorKind::BrokenPipe => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("cli: {e}");
            ExitCode::FAILURE
        }
    }
}
