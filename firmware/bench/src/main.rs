//! The on-target benchmark of `otg` (issue 20), for QEMU's `mps2-an386` (Cortex-M4F, `f64` in
//! software) and `mps2-an500` (Cortex-M7 with its double-precision FPU, built with
//! `-C target-cpu=cortex-m7`), run by `tools/qemu_bench.sh` with `-icount shift=0`.
//!
//! With `-icount shift=0` QEMU advances its virtual clock by 1 ns per instruction, and the
//! SysTick, clocked from the core's 25 MHz clock, counts one tick per 40 ns: 40
//! instructions. The image checks that against a loop of known length (the calibration
//! line) and subtracts the cost of reading the timer. Every calculation is repeated
//! `REPS` times (from copies of the same state) so a count resolves to 40 / `REPS`
//! instructions.
//!
//! For 1, 3, 6 and 7 DOFs, over the set of `firmware/bench-inputs`: instructions per full
//! calculation (`calculate_into`, no cache), per cached `step` along the trajectories of
//! the first `STEP_INPUTS` inputs, and the stack high-water mark of a full `step` (the
//! stack painted with a pattern before, scanned after). One line per DOF count on the
//! semihosting console, then a semihosting exit.
#![no_std]
#![no_main]

use core::arch::asm;
use core::fmt::Write as _;
use core::hint::black_box;
use core::panic::PanicInfo;

use cortex_m::peripheral::{SYST, syst::SystClkSource};
use cortex_m_rt::entry;
use cortex_m_semihosting::{debug, hprintln};
use otg::{DurationDiscretization, Status};

/// The precision measured: `f64`, or `f32` with the bench's feature `f32` (the inputs,
/// stored as f64, rounded to f32; an input outside f32's range is skipped and counted).
#[cfg(not(feature = "f32"))]
type F = f64;
#[cfg(feature = "f32")]
type F = f32;
type Input<const N: usize> = otg::Input<N, F>;
type Otg<const N: usize> = otg::Otg<N, F>;
type Trajectory<const N: usize> = otg::Trajectory<N, F>;

/// Repetitions of each measured call.
const REPS: usize = 4;
/// Instructions per SysTick tick: QEMU's 1 ns per instruction at `-icount shift=0` over
/// the 40 ns period of the mps2 boards' 25 MHz core clock (checked by `calibrate`).
const INSTRUCTIONS_PER_TICK: u32 = 40;
/// Inputs of each set whose trajectories are stepped through for the cached steps.
const STEP_INPUTS: usize = 8;
/// Steps at most along one trajectory.
const MAX_STEPS: usize = 2000;
/// The cycle time of `step` and of `Discrete` durations.
const CYCLE: F = 0.001;
/// The first inputs of each set, from the fixed set of `examples/common/inputs.rs` (the
/// rest are the manifold sets: `FIXED` in firmware/bench-inputs).
const FIXED_INPUTS: usize = 80;
/// Inputs per DOF count at most.
const MAX_INPUTS: usize = 256;
/// Bytes of stack painted below the measuring frame.
const PAINT: usize = 48 * 1024;
const PATTERN: u32 = 0xC0FF_EE55;

static INPUTS_1: &[u8] = include_bytes!(concat!(env!("OTG_BENCH_INPUTS"), "/inputs_1.bin"));
static INPUTS_3: &[u8] = include_bytes!(concat!(env!("OTG_BENCH_INPUTS"), "/inputs_3.bin"));
static INPUTS_6: &[u8] = include_bytes!(concat!(env!("OTG_BENCH_INPUTS"), "/inputs_6.bin"));
static INPUTS_7: &[u8] = include_bytes!(concat!(env!("OTG_BENCH_INPUTS"), "/inputs_7.bin"));

#[panic_handler]
fn panic(_: &PanicInfo) -> ! {
    hprintln!("panic");
    debug::exit(debug::EXIT_FAILURE);
    loop {
        cortex_m::asm::bkpt();
    }
}

/// The SysTick's current value (it counts down from 2^24 - 1).
#[inline(always)]
fn now() -> u32 {
    SYST::get_current()
}

/// Ticks from `t0` to `t1` of the down-counting 24-bit SysTick.
#[inline(always)]
fn ticks(t0: u32, t1: u32) -> u32 {
    t0.wrapping_sub(t1) & 0x00FF_FFFF
}

/// A loop of exactly 2 `k` instructions (`subs`, `bne`), plus the few to enter it.
#[inline(never)]
fn counted_loop(k: u32) {
    unsafe {
        asm!("2:", "subs {0}, #1", "bne 2b", inout(reg) k => _, options(nomem, nostack));
    }
}

/// Measures 2·10⁶ instructions of `counted_loop` and the empty timer read: prints the
/// instructions per tick found and returns the ticks of the empty read.
fn calibrate() -> u32 {
    let t0 = now();
    let t1 = now();
    let empty = ticks(t0, t1);
    let t0 = now();
    counted_loop(1_000_000);
    let t1 = now();
    let long = ticks(t0, t1);
    let t0 = now();
    counted_loop(2_000_000);
    let t1 = now();
    let longer = ticks(t0, t1);
    // (2·10⁶ more instructions) / (their ticks), in thousandths.
    let per_tick_milli = 2_000_000_u64 * 1000 / u64::from(longer - long);
    hprintln!(
        "calibration: 2e6 instructions = {} ticks, {}.{:03} instructions per tick (assumed {}); empty read {} ticks",
        longer - long,
        per_tick_milli / 1000,
        per_tick_milli % 1000,
        INSTRUCTIONS_PER_TICK,
        empty
    );
    empty
}

/// Instructions of one call from the ticks of `REPS` calls.
fn per_call(t: u32, empty: u32) -> u32 {
    t.saturating_sub(empty) * INSTRUCTIONS_PER_TICK / REPS as u32
}

fn f64_at(bytes: &[u8], k: usize) -> f64 {
    let mut b = [0_u8; 8];
    b.copy_from_slice(&bytes[8 * k..8 * k + 8]);
    f64::from_le_bytes(b)
}

/// The inputs of one blob (see firmware/bench-inputs for the record).
fn input<const N: usize>(bytes: &[u8], k: usize) -> Input<N> {
    let base = k * (2 + 9 * N);
    let mut input = Input::<N>::new([1.0; N], [1.0; N], [1.0; N]);
    let md = f64_at(bytes, base);
    input.minimum_duration = (md >= 0.0).then_some(md as F);
    if f64_at(bytes, base + 1) != 0.0 {
        input.duration_discretization = DurationDiscretization::Discrete;
    }
    for i in 0..N {
        let d = |j: usize| f64_at(bytes, base + 2 + 9 * i + j) as F;
        input.current_position[i] = d(0);
        input.current_velocity[i] = d(1);
        input.current_acceleration[i] = d(2);
        input.target_position[i] = d(3);
        input.target_velocity[i] = d(4);
        input.target_acceleration[i] = d(5);
        input.max_velocity[i] = d(6);
        input.max_acceleration[i] = d(7);
        input.max_jerk[i] = d(8);
    }
    input
}

/// Mean, p99 and max of `xs` (sorted in place).
fn stats(xs: &mut [u32]) -> (u32, u32, u32) {
    if xs.is_empty() {
        return (0, 0, 0);
    }
    xs.sort_unstable();
    let sum: u64 = xs.iter().map(|&x| u64::from(x)).sum();
    let p99 = xs[(xs.len() * 99).div_ceil(100) - 1];
    ((sum / xs.len() as u64) as u32, p99, xs[xs.len() - 1])
}

#[inline(always)]
fn sp() -> usize {
    let sp: usize;
    unsafe { asm!("mov {}, sp", out(reg) sp, options(nomem, nostack)) };
    sp
}

/// Paints `PAINT` bytes below this function's frame.
#[inline(never)]
fn paint() {
    let top = (sp() - 64) & !3;
    let mut a = top - PAINT;
    while a < top {
        unsafe { core::ptr::write_volatile(a as *mut u32, PATTERN) };
        a += 4;
    }
}

/// The lowest painted word overwritten since `paint` (scanning up from the bottom).
#[inline(never)]
fn lowest_touched() -> usize {
    let top = (sp() - 64) & !3;
    let mut a = top - PAINT;
    while a < top {
        if unsafe { core::ptr::read_volatile(a as *const u32) } != PATTERN {
            return a;
        }
        a += 4;
    }
    top
}

/// FNV-1a's offset basis: the start of [`fold`].
const DIGEST_SEED: u64 = 0xcbf2_9ce4_8422_2325;

/// Folds every bit of a trajectory (durations and segments) into `h` (FNV-1a over 64-bit
/// words), so that two builds can be shown to compute the same trajectories bit for bit
/// (the M7 image with the FPU's square root against the M4F's software one).
#[inline(never)]
fn fold<const N: usize>(mut h: u64, t: &Trajectory<N>) -> u64 {
    let mut eat = |x: F| h = (h ^ f64::from(x).to_bits()).wrapping_mul(0x0100_0000_01b3);
    eat(t.duration());
    for p in t.profiles() {
        for s in p.segments() {
            for x in [s.duration, s.jerk, s.position, s.velocity, s.acceleration] {
                eat(x);
            }
        }
    }
    h
}

#[inline(never)]
fn full_step<const N: usize>(otg: &mut Otg<N>, input: &Input<N>) -> bool {
    black_box(otg.step(black_box(input))).is_ok()
}

fn run<const N: usize>(bytes: &[u8], empty: u32) {
    let count = (bytes.len() / 8 / (2 + 9 * N)).min(MAX_INPUTS);
    let mut calc = [0_u32; MAX_INPUTS];
    let mut failed = 0;
    let mut ok_each = [true; MAX_INPUTS];
    let mut traj = [Trajectory::<N>::default(); REPS];
    let mut digest = DIGEST_SEED;
    // Inputs outside the precision's range (f32's is narrower): skipped, and counted.
    let mut valid = [0_usize; MAX_INPUTS];
    let mut n_valid = 0;
    for k in 0..count {
        if input::<N>(bytes, k).validate().is_ok() {
            valid[n_valid] = k;
            n_valid += 1;
        }
    }
    let rejected = count - n_valid;
    let count = n_valid;
    for (n, calc_k) in calc.iter_mut().enumerate().take(count) {
        let input = black_box(input::<N>(bytes, valid[n]));
        let otg = Otg::<N>::new(CYCLE);
        let t0 = now();
        let mut ok = true;
        for t in traj.iter_mut() {
            ok &= otg.calculate_into(black_box(&input), t).is_ok();
        }
        let t1 = now();
        black_box(&traj);
        if let Some(t) = traj.first() {
            digest = fold(digest, t);
        }
        failed += usize::from(!ok);
        ok_each[n] = ok;
        *calc_k = per_call(ticks(t0, t1), empty);
    }
    // Every count, 20 a line (a failed calculation negative), for the side-by-side table.
    for (chunk, oks) in calc[..count].chunks(20).zip(ok_each[..count].chunks(20)) {
        let mut text: heapless::String<256> = heapless::String::new();
        for (c, ok) in chunk.iter().zip(oks) {
            let _ = write!(text, " {}{c}", if *ok { "" } else { "-" });
        }
        hprintln!("each {}{}", N, text);
    }
    let (f_mean, _, f_max) = stats(&mut calc[..count.min(FIXED_INPUTS)]);
    let (c_mean, c_p99, c_max) = stats(&mut calc[..count]);

    // Cached steps along the first trajectories: `REPS` copies of the same state each.
    let mut step = [0_u32; STEP_INPUTS * MAX_STEPS];
    let mut steps = 0;
    for k in 0..count.min(STEP_INPUTS) {
        let mut cur = input::<N>(bytes, valid[k]);
        let mut otg = Otg::<N>::new(CYCLE);
        let Ok(out) = otg.step(&cur) else { continue };
        cur.current_position = out.new_position;
        cur.current_velocity = out.new_velocity;
        cur.current_acceleration = out.new_acceleration;
        for _ in 0..MAX_STEPS {
            let mut copies = [otg; REPS];
            let mut last = None;
            let t0 = now();
            for c in copies.iter_mut() {
                last = Some(c.step(black_box(&cur)));
            }
            let t1 = now();
            otg = copies[0];
            let Some(Ok(out)) = last else { break };
            if out.new_calculation {
                break;
            }
            step[steps] = per_call(ticks(t0, t1), empty);
            steps += 1;
            cur.current_position = out.new_position;
            cur.current_velocity = out.new_velocity;
            cur.current_acceleration = out.new_acceleration;
            if out.status == Status::Finished {
                break;
            }
        }
    }
    let (s_mean, s_p99, s_max) = stats(&mut step[..steps]);

    // The stack high-water mark of a full step (a calculation), over every input.
    let mut stack = 0;
    for &k in &valid[..count] {
        let input = input::<N>(bytes, k);
        let mut otg = Otg::<N>::new(CYCLE);
        paint();
        let top = sp();
        full_step(&mut otg, &input);
        stack = stack.max(top.saturating_sub(lowest_touched()));
    }

    hprintln!(
        "dofs {} inputs {} rejected {} failed {} calc_mean {} calc_p99 {} calc_max {} fixed_mean {} fixed_max {} steps {} step_mean {} step_p99 {} step_max {} stack {} digest {:016x}",
        N,
        count,
        rejected,
        failed,
        c_mean,
        c_p99,
        c_max,
        f_mean,
        f_max,
        steps,
        s_mean,
        s_p99,
        s_max,
        stack,
        digest
    );
}

#[entry]
fn main() -> ! {
    let mut cp = cortex_m::Peripherals::take().unwrap();
    // MVFR0 bits 11:8: 2 where the FPU does double precision.
    let mvfr0 = unsafe { core::ptr::read_volatile(0xE000_EF40 as *const u32) };
    hprintln!(
        "fpu: MVFR0 {:#010x}, double precision {}",
        mvfr0,
        (mvfr0 >> 8) & 0xF == 2
    );
    cp.SYST.set_clock_source(SystClkSource::Core);
    cp.SYST.set_reload(0x00FF_FFFF);
    cp.SYST.clear_current();
    cp.SYST.enable_counter();
    let empty = calibrate();
    run::<1>(INPUTS_1, empty);
    run::<3>(INPUTS_3, empty);
    run::<6>(INPUTS_6, empty);
    run::<7>(INPUTS_7, empty);
    debug::exit(debug::EXIT_SUCCESS);
    loop {
        cortex_m::asm::bkpt();
    }
}
