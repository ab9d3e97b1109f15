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
//! cargo run --release --example cli -- [--sample K] [--timing R] < inputs.jsonl
//! ```
//!
//! Input (optional fields may be absent or `null`; `cycle_time` defaults to 0.001 s):
//!
//! ```text
//! {"dofs":N, "current_position":[..], "current_velocity":[..], "current_acceleration":[..],
//!  "target_position":[..], "target_velocity":[..], "target_acceleration":[..],
//!  "max_velocity":[..], "max_acceleration":[..], "max_jerk":[..],
//!  "min_velocity":[..]?, "min_acceleration":[..]?, "synchronization":"time"|"phase"|"none"?,
//!  "cycle_time":s?, "minimum_duration":s?, "enabled":[bool..]?}
//! ```
//!
//! Output:
//!
//! ```text
//! {"status":"working"|"finished"|"error", "error":"..."?, "duration":s, "dof_durations":[..],
//!  "profiles":[{"intermediate":[names], "main":"name"}, ..],
//!  "new_position":[..], "new_velocity":[..], "new_acceleration":[..], "new_jerk":[..],
//!  "samples":{"t":[..], "position":[[..]..], "velocity":.., "acceleration":.., "jerk":..}?,
//!  "calc_ns":ns?}
//! ```
//!
//! `status` and `new_*` come from one [`otg::Otg::step`] on a fresh generator (the state one
//! cycle later); `duration`, `dof_durations` and `profiles` from its trajectory.
//! `--sample K` adds K+1 samples of [`otg::Trajectory::at_time`] evenly spaced from 0 to the
//! duration (`position[i][k]` is DOF `i` at `t[k]`; the jerk is that of the segment starting
//! at `t[k]`). `--timing R` adds `calc_ns`, the fastest of R full calculations
//! ([`otg::Otg::calculate`], no cache) in nanoseconds. `dofs` may be 1 to 16.
//!
//! Numbers are read exactly (correctly rounded, see [`Json`]) and written in the shortest
//! form that reads back to the same `f64`. Unknown fields are an error, so that a misspelt
//! optional field is not silently ignored.

use std::hint::black_box;
use std::io::{self, BufRead, BufReader, BufWriter, Write};
use std::process::ExitCode;
use std::time::Instant;

use otg::{Input, Otg, Status, Synchronization, Trajectory};
use serde::Serialize;

/// Control cycle when the input gives none, in seconds.
const DEFAULT_CYCLE_TIME: f64 = 0.001;

/// Largest number of DOFs the CLI dispatches to.
const MAX_DOFS: usize = 16;

/// One input line, before its arrays are checked against `dofs`.
struct Request {
    dofs: usize,
    current_position: Vec<f64>,
    current_velocity: Vec<f64>,
    current_acceleration: Vec<f64>,
    target_position: Vec<f64>,
    target_velocity: Vec<f64>,
    target_acceleration: Vec<f64>,
    max_velocity: Vec<f64>,
    max_acceleration: Vec<f64>,
    max_jerk: Vec<f64>,
    min_velocity: Option<Vec<f64>>,
    min_acceleration: Option<Vec<f64>>,
    synchronization: Option<String>,
    cycle_time: Option<f64>,
    minimum_duration: Option<f64>,
    enabled: Option<Vec<bool>>,
}

/// A JSON value. Input lines are parsed by this small parser rather than by serde_json,
/// whose default number parser is not correctly rounded (about 5 % of 17-digit numbers come
/// out one ulp off, enough to move a state that lies exactly on a limit across it); its
/// exact mode needs a Cargo feature the crate does not enable. Numbers here go through
/// `str::parse::<f64>`, which is correctly rounded.
enum Json {
    Null,
    Bool(bool),
    /// The value, and the integer it spells if the literal is a plain non-negative integer.
    Num(f64, Option<u64>),
    Str(String),
    Arr(Vec<Json>),
    Obj(Vec<(String, Json)>),
}

/// Deepest nesting accepted (the input format needs 2).
const MAX_DEPTH: usize = 64;

struct Parser<'a> {
    s: &'a [u8],
    i: usize,
    depth: usize,
}

impl Parser<'_> {
    fn parse(s: &[u8]) -> Result<Json, String> {
        let mut p = Parser { s, i: 0, depth: 0 };
        let v = p.value()?;
        p.ws();
        if p.i < p.s.len() {
            return Err(p.err("trailing characters"));
        }
        Ok(v)
    }

    fn err(&self, msg: &str) -> String {
        format!("{msg} at column {}", self.i + 1)
    }

    fn peek(&self) -> Option<u8> {
        self.s.get(self.i).copied()
    }

    fn next(&mut self) -> Option<u8> {
        let c = self.peek();
        self.i += usize::from(c.is_some());
        c
    }

    fn ws(&mut self) {
        while matches!(self.peek(), Some(b' ' | b'\t' | b'\n' | b'\r')) {
            self.i += 1;
        }
    }

    fn value(&mut self) -> Result<Json, String> {
        self.ws();
        match self.peek() {
            None => Err(self.err("unexpected end of input")),
            Some(b'{') => self.nested(Self::object),
            Some(b'[') => self.nested(Self::array),
            Some(b'"') => self.string().map(Json::Str),
            Some(b't') => self.literal("true", Json::Bool(true)),
            Some(b'f') => self.literal("false", Json::Bool(false)),
            Some(b'n') => self.literal("null", Json::Null),
            Some(b'-' | b'0'..=b'9') => self.number(),
            Some(_) => Err(self.err("expected a JSON value")),
        }
    }

    fn nested(&mut self, f: fn(&mut Self) -> Result<Json, String>) -> Result<Json, String> {
        if self.depth >= MAX_DEPTH {
            return Err(self.err("nested too deeply"));
        }
        self.depth += 1;
        let v = f(self);
        self.depth -= 1;
        v
    }

    fn literal(&mut self, word: &str, v: Json) -> Result<Json, String> {
        if self
            .s
            .get(self.i..)
            .is_some_and(|rest| rest.starts_with(word.as_bytes()))
        {
            self.i += word.len();
            Ok(v)
        } else {
            Err(self.err("expected a JSON value"))
        }
    }

    fn digits(&mut self) -> usize {
        let start = self.i;
        while matches!(self.peek(), Some(b'0'..=b'9')) {
            self.i += 1;
        }
        self.i - start
    }

    fn number(&mut self) -> Result<Json, String> {
        let start = self.i;
        let negative = self.peek() == Some(b'-');
        self.i += usize::from(negative);
        match self.peek() {
            Some(b'0') => self.i += 1,
            Some(b'1'..=b'9') => {
                self.digits();
            }
            _ => return Err(self.err("invalid number")),
        }
        let mut integer = !negative;
        if self.peek() == Some(b'.') {
            self.i += 1;
            integer = false;
            if self.digits() == 0 {
                return Err(self.err("invalid number"));
            }
        }
        if matches!(self.peek(), Some(b'e' | b'E')) {
            self.i += 1;
            integer = false;
            if matches!(self.peek(), Some(b'+' | b'-')) {
                self.i += 1;
            }
            if self.digits() == 0 {
                return Err(self.err("invalid number"));
            }
        }
        // The literal is ASCII by construction.
        let text = std::str::from_utf8(self.s.get(start..self.i).unwrap_or_default())
            .map_err(|_| self.err("invalid number"))?;
        let x: f64 = text.parse().map_err(|_| self.err("invalid number"))?;
        if !x.is_finite() {
            return Err(self.err("number out of range"));
        }
        let int = if integer { text.parse().ok() } else { None };
        Ok(Json::Num(x, int))
    }

    fn hex4(&mut self) -> Result<u32, String> {
        let mut x = 0;
        for _ in 0..4 {
            let d = self.next().and_then(|c| char::from(c).to_digit(16));
            x = x * 16 + d.ok_or_else(|| self.err("invalid \\u escape"))?;
        }
        Ok(x)
    }

    fn string(&mut self) -> Result<String, String> {
        self.i += 1; // the opening quote
        let mut out = Vec::new();
        loop {
            match self.next() {
                None => return Err(self.err("unterminated string")),
                Some(b'"') => break,
                Some(b'\\') => {
                    let c = match self.next() {
                        Some(b'"') => '"',
                        Some(b'\\') => '\\',
                        Some(b'/') => '/',
                        Some(b'b') => '\u{8}',
                        Some(b'f') => '\u{c}',
                        Some(b'n') => '\n',
                        Some(b'r') => '\r',
                        Some(b't') => '\t',
                        Some(b'u') => {
                            let hi = self.hex4()?;
                            let code = if (0xD800..0xDC00).contains(&hi) {
                                if self.next() != Some(b'\\') || self.next() != Some(b'u') {
                                    return Err(self.err("unpaired surrogate in string"));
                                }
                                let lo = self.hex4()?;
                                if !(0xDC00..0xE000).contains(&lo) {
                                    return Err(self.err("unpaired surrogate in string"));
                                }
                                0x10000 + ((hi - 0xD800) << 10) + (lo - 0xDC00)
                            } else {
                                hi
                            };
                            char::from_u32(code)
                                .ok_or_else(|| self.err("unpaired surrogate in string"))?
                        }
                        _ => return Err(self.err("invalid escape in string")),
                    };
                    let mut buf = [0; 4];
                    out.extend_from_slice(c.encode_utf8(&mut buf).as_bytes());
                }
                Some(c) if c < 0x20 => return Err(self.err("control character in string")),
                Some(c) => out.push(c),
            }
        }
        String::from_utf8(out).map_err(|_| self.err("invalid UTF-8 in string"))
    }

    fn array(&mut self) -> Result<Json, String> {
        self.i += 1; // '['
        let mut items = Vec::new();
        self.ws();
        if self.peek() == Some(b']') {
            self.i += 1;
            return Ok(Json::Arr(items));
        }
        loop {
            items.push(self.value()?);
            self.ws();
            match self.next() {
                Some(b',') => {}
                Some(b']') => return Ok(Json::Arr(items)),
                _ => return Err(self.err("expected ',' or ']'")),
            }
        }
    }

    fn object(&mut self) -> Result<Json, String> {
        self.i += 1; // '{'
        let mut fields: Vec<(String, Json)> = Vec::new();
        self.ws();
        if self.peek() == Some(b'}') {
            self.i += 1;
            return Ok(Json::Obj(fields));
        }
        loop {
            self.ws();
            if self.peek() != Some(b'"') {
                return Err(self.err("expected a field name"));
            }
            let key = self.string()?;
            if fields.iter().any(|(k, _)| *k == key) {
                return Err(self.err(&format!("duplicate field `{key}`")));
            }
            self.ws();
            if self.next() != Some(b':') {
                return Err(self.err("expected ':'"));
            }
            let v = self.value()?;
            fields.push((key, v));
            self.ws();
            match self.next() {
                Some(b',') => {}
                Some(b'}') => return Ok(Json::Obj(fields)),
                _ => return Err(self.err("expected ',' or '}'")),
            }
        }
    }
}

/// The fields of the input object, taken out one by one; what is left is unknown.
struct Fields(Vec<(String, Json)>);

impl Fields {
    /// The field's value; `None` if it is absent or `null`.
    fn take(&mut self, name: &str) -> Option<Json> {
        let i = self.0.iter().position(|(k, _)| k == name)?;
        match self.0.swap_remove(i).1 {
            Json::Null => None,
            v => Some(v),
        }
    }

    fn required(&mut self, name: &str) -> Result<Json, String> {
        self.take(name)
            .ok_or_else(|| format!("missing field `{name}`"))
    }

    fn numbers(v: Json, name: &str) -> Result<Vec<f64>, String> {
        let bad = || format!("`{name}` must be an array of numbers");
        let Json::Arr(items) = v else {
            return Err(bad());
        };
        items
            .into_iter()
            .map(|x| {
                if let Json::Num(x, _) = x {
                    Ok(x)
                } else {
                    Err(bad())
                }
            })
            .collect()
    }

    fn array(&mut self, name: &str) -> Result<Vec<f64>, String> {
        Self::numbers(self.required(name)?, name)
    }

    fn opt_array(&mut self, name: &str) -> Result<Option<Vec<f64>>, String> {
        self.take(name).map(|v| Self::numbers(v, name)).transpose()
    }

    fn opt_number(&mut self, name: &str) -> Result<Option<f64>, String> {
        match self.take(name) {
            None => Ok(None),
            Some(Json::Num(x, _)) => Ok(Some(x)),
            Some(_) => Err(format!("`{name}` must be a number")),
        }
    }
}

/// The request on one input line.
fn request(line: &[u8]) -> Result<Request, String> {
    let Json::Obj(fields) = Parser::parse(line)? else {
        return Err("expected a JSON object".to_string());
    };
    let mut f = Fields(fields);
    let dofs = match f.required("dofs")? {
        Json::Num(_, Some(n)) => usize::try_from(n).unwrap_or(usize::MAX),
        _ => return Err(format!("`dofs` must be an integer from 1 to {MAX_DOFS}")),
    };
    let r = Request {
        dofs,
        current_position: f.array("current_position")?,
        current_velocity: f.array("current_velocity")?,
        current_acceleration: f.array("current_acceleration")?,
        target_position: f.array("target_position")?,
        target_velocity: f.array("target_velocity")?,
        target_acceleration: f.array("target_acceleration")?,
        max_velocity: f.array("max_velocity")?,
        max_acceleration: f.array("max_acceleration")?,
        max_jerk: f.array("max_jerk")?,
        min_velocity: f.opt_array("min_velocity")?,
        min_acceleration: f.opt_array("min_acceleration")?,
        synchronization: match f.take("synchronization") {
            None => None,
            Some(Json::Str(s)) => Some(s),
            Some(_) => return Err("`synchronization` must be a string".to_string()),
        },
        cycle_time: f.opt_number("cycle_time")?,
        minimum_duration: f.opt_number("minimum_duration")?,
        enabled: match f.take("enabled") {
            None => None,
            Some(Json::Arr(items)) => Some(
                items
                    .into_iter()
                    .map(|x| {
                        if let Json::Bool(b) = x {
                            Ok(b)
                        } else {
                            Err(())
                        }
                    })
                    .collect::<Result<_, _>>()
                    .map_err(|()| "`enabled` must be an array of booleans".to_string())?,
            ),
            Some(_) => return Err("`enabled` must be an array of booleans".to_string()),
        },
    };
    if let Some((k, _)) = f.0.first() {
        return Err(format!("unknown field `{k}`"));
    }
    Ok(r)
}

#[derive(Serialize)]
struct ProfileOut {
    intermediate: Vec<&'static str>,
    main: &'static str,
}

#[derive(Serialize)]
struct Samples {
    t: Vec<f64>,
    position: Vec<Vec<f64>>,
    velocity: Vec<Vec<f64>>,
    acceleration: Vec<Vec<f64>>,
    jerk: Vec<Vec<f64>>,
}

/// One successful output line.
#[derive(Serialize)]
struct Response {
    status: &'static str,
    duration: f64,
    dof_durations: Vec<f64>,
    profiles: Vec<ProfileOut>,
    new_position: Vec<f64>,
    new_velocity: Vec<f64>,
    new_acceleration: Vec<f64>,
    new_jerk: Vec<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    samples: Option<Samples>,
    #[serde(skip_serializing_if = "Option::is_none")]
    calc_ns: Option<u64>,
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
}

const USAGE: &str = "usage: cli [--sample K] [--timing R] < inputs.jsonl > outputs.jsonl";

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

/// The one place that maps the input's `synchronization` onto the library's. An absent
/// field means [`Synchronization::None`] for now (the only mode the library has).
fn synchronization(name: Option<&str>) -> Result<Synchronization, String> {
    match name {
        None | Some("none") => Ok(Synchronization::None),
        Some(mode @ ("time" | "phase")) => {
            Err(format!("synchronization \"{mode}\" is not supported yet"))
        }
        Some(other) => Err(format!(
            "unknown synchronization {other:?} (expected \"time\", \"phase\" or \"none\")"
        )),
    }
}

fn array<const N: usize>(field: &str, v: &[f64]) -> Result<[f64; N], String> {
    v.try_into()
        .map_err(|_| format!("{field} has length {}, expected dofs = {N}", v.len()))
}

/// The library input for `N` DOFs, with the options the library does not have yet refused.
fn input<const N: usize>(r: &Request) -> Result<Input<N>, String> {
    let mut inp = Input::<N>::new(
        array("max_velocity", &r.max_velocity)?,
        array("max_acceleration", &r.max_acceleration)?,
        array("max_jerk", &r.max_jerk)?,
    );
    inp.current_position = array("current_position", &r.current_position)?;
    inp.current_velocity = array("current_velocity", &r.current_velocity)?;
    inp.current_acceleration = array("current_acceleration", &r.current_acceleration)?;
    inp.target_position = array("target_position", &r.target_position)?;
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
    if let Some(enabled) = &r.enabled {
        if enabled.len() != N {
            return Err(format!(
                "enabled has length {}, expected dofs = {N}",
                enabled.len()
            ));
        }
        if let Some(i) = enabled.iter().position(|e| !e) {
            return Err(format!("enabled = false (dof {i}) is not supported yet"));
        }
    }
    if r.minimum_duration.is_some() {
        return Err("minimum_duration is not supported yet".to_string());
    }
    inp.synchronization = synchronization(r.synchronization.as_deref())?;
    Ok(inp)
}

fn samples<const N: usize>(traj: &Trajectory<N>, k: usize) -> Samples {
    let d = traj.duration();
    let t: Vec<f64> = (0..=k)
        .map(|i| {
            if i == k {
                d
            } else {
                d * (i as f64) / (k as f64)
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

/// Fastest of `reps` full calculations, in nanoseconds.
fn time_calculation<const N: usize>(otg: &Otg<N>, inp: &Input<N>, reps: u32) -> u64 {
    let mut best = u128::MAX;
    for _ in 0..reps {
        let start = Instant::now();
        let r = black_box(otg).calculate(black_box(inp));
        let ns = start.elapsed().as_nanos();
        black_box(r).ok();
        best = best.min(ns);
    }
    u64::try_from(best).unwrap_or(u64::MAX)
}

fn run<const N: usize>(r: &Request, opts: Options) -> Result<Response, String> {
    let inp = input::<N>(r)?;
    let mut otg = Otg::<N>::new(r.cycle_time.unwrap_or(DEFAULT_CYCLE_TIME));
    let out = otg.step(&inp).map_err(|e| e.to_string())?;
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
        calc_ns,
    })
}

/// Calls `run::<N>` for the request's `dofs`, N in 1..=16.
macro_rules! dispatch {
    ($r:expr, $opts:expr; $($n:literal)*) => {
        match $r.dofs {
            $($n => run::<$n>($r, $opts),)*
            d => Err(format!("dofs must be 1 to {MAX_DOFS}, got {d}")),
        }
    };
}

/// The output line (without newline) for one input line.
fn handle(line: &[u8], opts: Options) -> Vec<u8> {
    let result = request(line)
        .map_err(|e| format!("bad input: {e}"))
        .and_then(|r| dispatch!(&r, opts; 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16));
    let json = match result {
        Ok(resp) => serde_json::to_vec(&resp),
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
