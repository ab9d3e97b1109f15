//! The C ABI called as C calls it: error codes, null pointers, `dofs` out of range,
//! uninitialized storage, and runs compared bit for bit with `otg::Otg<N>`.
//! Every pointer passed is to a live local of the type named (the SAFETY contract of each
//! call), so the calls' `unsafe` blocks carry no comment each.
//! `OTG_PROPTEST_CASES` sets the number of property cases (default 24 per DOF count).
#![allow(
    clippy::undocumented_unsafe_blocks,
    clippy::multiple_unsafe_ops_per_block
)]

use super::*;
use crate::common::{Dof, input_of as input_of_dofs, proptest_config, strategies};
use otg::Fallback;
use proptest::prelude::*;
use std::collections::HashSet;

/// The C code of a synchronization mode.
fn sync_code(s: Synchronization) -> u32 {
    match s {
        Synchronization::Time => OTG_SYNCHRONIZATION_TIME,
        Synchronization::Phase => OTG_SYNCHRONIZATION_PHASE,
        Synchronization::None => OTG_SYNCHRONIZATION_NONE,
        _ => OTG_SYNCHRONIZATION_TIME_IF_NECESSARY,
    }
}

/// The C code of a control interface.
fn control_code(c: ControlInterface) -> u32 {
    match c {
        ControlInterface::Position => OTG_CONTROL_POSITION,
        _ => OTG_CONTROL_VELOCITY,
    }
}

/// The C input of `input` (an `otg::Input<M>`, M ≤ 8).
fn c_input<const M: usize>(input: &Input<M>) -> OtgInput {
    // SAFETY: plain numbers, flags and a few `u32`s: all zero is an `OtgInput`.
    let mut c: OtgInput = unsafe { core::mem::zeroed() };
    assert_eq!(unsafe { otg_input_init(&mut c, M as u32) }, OTG_OK);
    // Garbage in the unused entries must not matter.
    for a in [
        &mut c.current_position,
        &mut c.current_velocity,
        &mut c.max_jerk,
        &mut c.min_velocity,
        &mut c.min_position,
        &mut c.max_position,
    ] {
        a.fill(f64::NAN);
    }
    c.per_dof_synchronization.fill(77);
    c.per_dof_control_interface.fill(u32::MAX);
    c.enabled.fill(1);
    c.current_position[..M].copy_from_slice(&input.current_position);
    c.current_velocity[..M].copy_from_slice(&input.current_velocity);
    c.current_acceleration[..M].copy_from_slice(&input.current_acceleration);
    c.target_position[..M].copy_from_slice(&input.target_position);
    c.target_velocity[..M].copy_from_slice(&input.target_velocity);
    c.target_acceleration[..M].copy_from_slice(&input.target_acceleration);
    c.max_velocity[..M].copy_from_slice(&input.max_velocity);
    c.max_acceleration[..M].copy_from_slice(&input.max_acceleration);
    c.max_jerk[..M].copy_from_slice(&input.max_jerk);
    if let Some(m) = input.min_velocity {
        c.has_min_velocity = 1;
        c.min_velocity[..M].copy_from_slice(&m);
    }
    if let Some(m) = input.min_acceleration {
        c.has_min_acceleration = 1;
        c.min_acceleration[..M].copy_from_slice(&m);
    }
    if let Some(m) = input.min_position {
        c.has_min_position = 1;
        c.min_position[..M].copy_from_slice(&m);
    }
    if let Some(m) = input.max_position {
        c.has_max_position = 1;
        c.max_position[..M].copy_from_slice(&m);
    }
    for (e, &on) in c.enabled.iter_mut().zip(&input.enabled) {
        *e = u8::from(on);
    }
    c.synchronization = sync_code(input.synchronization);
    c.control_interface = control_code(input.control_interface);
    if let Some(m) = input.per_dof_synchronization {
        c.has_per_dof_synchronization = 1;
        for (c, &s) in c.per_dof_synchronization.iter_mut().zip(&m) {
            *c = sync_code(s);
        }
    }
    if let Some(m) = input.per_dof_control_interface {
        c.has_per_dof_control_interface = 1;
        for (c, &s) in c.per_dof_control_interface.iter_mut().zip(&m) {
            *c = control_code(s);
        }
    }
    c.duration_discretization = match input.duration_discretization {
        DurationDiscretization::Continuous => OTG_DISCRETIZATION_CONTINUOUS,
        _ => OTG_DISCRETIZATION_DISCRETE,
    };
    if let Some(t) = input.minimum_duration {
        c.has_minimum_duration = 1;
        c.minimum_duration = t;
    }
    c
}

/// Storage as a C caller has it before setting it up: zeroed.
fn zeroed_generator() -> Box<OtgGenerator> {
    Box::new(OtgGenerator {
        opaque: [0; OTG_GENERATOR_WORDS],
    })
}

fn zeroed_trajectory() -> Box<OtgTrajectory> {
    Box::new(OtgTrajectory {
        opaque: [0; OTG_TRAJECTORY_WORDS],
    })
}

fn zeroed_output() -> OtgOutput {
    let mut out = output_of(&Otg::<OTG_MAX_DOFS>::new(1.0).step(&rest_input()).unwrap());
    out.new_position = [0.0; OTG_MAX_DOFS];
    out
}

fn rest_input() -> Input<OTG_MAX_DOFS> {
    Input::new(
        [1.0; OTG_MAX_DOFS],
        [1.0; OTG_MAX_DOFS],
        [1.0; OTG_MAX_DOFS],
    )
}

fn message(code: OtgStatus) -> String {
    message_of(code as i32)
}

fn message_of(code: i32) -> String {
    let p = otg_error_message(code);
    assert!(!p.is_null());
    unsafe { CStr::from_ptr(p) }.to_str().unwrap().into()
}

/// Bit-for-bit equality of the C output with `otg::Output<M>` (the unused entries 0).
fn same_output<const M: usize>(c: &OtgOutput, r: &Output<M>) -> Result<(), String> {
    let arr = |a: &[f64; OTG_MAX_DOFS], b: &[f64; M], what: &str| -> Result<(), String> {
        let bits = |x: &[f64]| x.iter().map(|v| v.to_bits()).collect::<Vec<_>>();
        if bits(&a[..M]) != bits(b) || a[M..].iter().any(|&x| x.to_bits() != 0) {
            return Err(format!("{what}: {a:?} vs {b:?}"));
        }
        Ok(())
    };
    arr(&c.new_position, &r.new_position, "position")?;
    arr(&c.new_velocity, &r.new_velocity, "velocity")?;
    arr(&c.new_acceleration, &r.new_acceleration, "acceleration")?;
    arr(&c.new_jerk, &r.new_jerk, "jerk")?;
    let mins: [f64; M] = r.min_durations.map(|t| t.unwrap_or(0.0));
    arr(&c.min_durations, &mins, "min_durations")?;
    let known: Vec<u8> = r
        .min_durations
        .iter()
        .map(|t| u8::from(t.is_some()))
        .collect();
    let stopped: Vec<u8> = r
        .fallback
        .map_or([false; M], |f: Fallback<M>| f.stopped)
        .iter()
        .map(|&s| u8::from(s))
        .collect();
    let lim = r.limiting_dof.map_or(-1, |d| d as i32);
    let scalars = (
        c.duration.to_bits(),
        c.time.to_bits(),
        &c.min_duration_known[..M],
        &c.fallback_stopped[..M],
        c.limiting_dof,
        c.new_calculation,
        c.phase_synchronized,
        c.fallback,
        c.fallback_error,
    );
    let expected = (
        r.duration.to_bits(),
        r.time.to_bits(),
        &known[..],
        &stopped[..],
        lim,
        u8::from(r.new_calculation),
        u8::from(r.phase_synchronized),
        u8::from(r.fallback.is_some()),
        r.fallback.map_or(OTG_OK, |f| error_code(f.error)),
    );
    if scalars != expected {
        return Err(format!("{scalars:?} vs {expected:?}"));
    }
    Ok(())
}

#[test]
fn storage_sizes_fit_with_little_slack() {
    // The header's sizes hold the Rust types (the const assertions) without wasting more
    // than a few words of a firmware's RAM.
    let words = |bytes: usize| bytes.div_ceil(8);
    assert!(
        OTG_GENERATOR_WORDS - words(size_of::<Generator>()) <= 8,
        "{}",
        size_of::<Generator>()
    );
    assert!(
        OTG_TRAJECTORY_WORDS - words(size_of::<Calculated>()) <= 8,
        "{}",
        size_of::<Calculated>()
    );
}

#[test]
fn every_error_has_a_distinct_code_and_a_message() {
    let errors = [
        Error::NonFinite {
            dof: 1,
            field: "max_jerk",
        },
        Error::InvalidCycleTime,
        Error::NonPositiveLimit {
            dof: 1,
            field: "max_jerk",
        },
        Error::NonNegativeMinLimit {
            dof: 1,
            field: "min_velocity",
        },
        Error::MagnitudeOutOfRange {
            dof: 1,
            field: "current_position",
        },
        Error::TargetBeyondLimits {
            dof: 1,
            field: "target_velocity",
        },
        Error::TargetUnreachable { dof: 1 },
        Error::InvalidMinimumDuration,
        Error::NoProfile { dof: 1 },
        Error::BeyondPrecision { dof: 1 },
        Error::PositionOutsideLimits {
            dof: 1,
            field: "target_position",
        },
        Error::InvalidPositionLimits { dof: 1 },
        Error::PositionLimits { dof: 1 },
        Error::InfiniteLimit {
            dof: 1,
            field: "max_velocity",
        },
    ];
    let own = [
        OTG_ERROR_NULL_POINTER,
        OTG_ERROR_INVALID_DOFS,
        OTG_ERROR_NOT_INITIALIZED,
        OTG_ERROR_INVALID_OPTION,
        OTG_ERROR_UNKNOWN,
    ];
    let codes: Vec<OtgStatus> = errors.iter().map(|&e| error_code(e)).chain(own).collect();
    let distinct: HashSet<OtgStatus> = codes.iter().copied().collect();
    assert_eq!(distinct.len(), codes.len(), "{codes:?}");
    assert!(codes.iter().all(|&c| (c as i32) < 0));
    let mut messages: HashSet<String> = codes.iter().map(|&c| message(c)).collect();
    assert_eq!(messages.len(), codes.len());
    messages.insert(message(OTG_OK));
    messages.insert(message(OTG_FINISHED));
    messages.insert(message_of(12345));
    assert_eq!(message_of(-5), message_of(12345));
    // Every status has its own message.
    assert_eq!(
        STATUSES
            .iter()
            .map(|&s| message(s))
            .collect::<HashSet<_>>()
            .len(),
        STATUSES.len()
    );
    assert_eq!(messages.len(), codes.len() + 3);
    for e in errors {
        let (dof, field) = error_detail(e);
        let named = !matches!(e, Error::InvalidCycleTime | Error::InvalidMinimumDuration);
        assert_eq!(dof == 1, named, "{e:?}");
        if field.is_null() {
            continue;
        }
        let field = unsafe { CStr::from_ptr(field) }.to_str().unwrap();
        assert!(format!("{e}").contains(field), "{e:?}");
    }
}

#[test]
fn null_pointers_are_an_error_code() {
    let mut g = zeroed_generator();
    let mut t = zeroed_trajectory();
    let mut out = zeroed_output();
    let mut state = state_of(&Trajectory::<OTG_MAX_DOFS>::idle().at_time(0.0));
    let mut d = 0.0;
    let input = c_input(&Input::<2>::new([1.0; 2], [1.0; 2], [1.0; 2]));
    let null = OTG_ERROR_NULL_POINTER;
    unsafe {
        assert_eq!(otg_input_init(ptr::null_mut(), 2), null);
        assert_eq!(otg_init(ptr::null_mut(), 2, 0.001), null);
        assert_eq!(otg_init(&mut *g, 2, 0.001), OTG_OK);
        assert_eq!(otg_reset(ptr::null_mut()), null);
        assert_eq!(otg_step(ptr::null_mut(), &input, &mut out), null);
        assert_eq!(otg_step(&mut *g, ptr::null(), &mut out), null);
        assert_eq!(otg_step(&mut *g, &input, ptr::null_mut()), null);
        assert_eq!(otg_calculate(ptr::null(), &input, &mut *t), null);
        assert_eq!(otg_calculate(&*g, ptr::null(), &mut *t), null);
        assert_eq!(otg_calculate(&*g, &input, ptr::null_mut()), null);
        assert_eq!(otg_calculate(&*g, &input, &mut *t), OTG_OK);
        assert_eq!(otg_at_time(ptr::null(), 0.0, &mut state), null);
        assert_eq!(otg_at_time(&*t, 0.0, ptr::null_mut()), null);
        assert_eq!(otg_trajectory_duration(ptr::null(), &mut d), null);
        assert_eq!(otg_trajectory_duration(&*t, ptr::null_mut()), null);
        assert_eq!(otg_at_time(&*t, 0.0, &mut state), OTG_OK);
    }
}

#[test]
fn misaligned_pointers_are_an_error_code() {
    let mut g = zeroed_generator();
    let mut t = zeroed_trajectory();
    let input = c_input(&Input::<2>::new([1.0; 2], [1.0; 2], [1.0; 2]));
    let mut out = zeroed_output();
    let mut bytes = vec![0u64; 2 * size_of::<OtgGenerator>() / 8];
    let odd = bytes.as_mut_ptr().cast::<u8>().wrapping_add(4);
    let bad = OTG_ERROR_NULL_POINTER;
    unsafe {
        assert_eq!(otg_init(odd.cast(), 2, 0.001), bad);
        assert_eq!(otg_input_init(odd.cast(), 2), bad);
        assert_eq!(otg_init(&mut *g, 2, 0.001), OTG_OK);
        assert_eq!(otg_step(&mut *g, odd.cast(), &mut out), bad);
        assert_eq!(otg_step(&mut *g, &input, odd.cast()), bad);
        assert_eq!(otg_calculate(&*g, &input, odd.cast()), bad);
        assert_eq!(otg_calculate(&*g, &input, &mut *t), OTG_OK);
        assert_eq!(otg_at_time(&*t, 0.0, odd.cast()), bad);
        assert_eq!(otg_trajectory_duration(&*t, odd.cast()), bad);
        assert_eq!(otg_at_time(odd.cast(), 0.0, ptr::null_mut()), bad);
    }
}

#[test]
fn dofs_out_of_range_uninitialized_storage_and_bad_options() {
    let mut g = zeroed_generator();
    let mut t = zeroed_trajectory();
    let mut out = zeroed_output();
    let mut state = state_of(&Trajectory::<OTG_MAX_DOFS>::idle().at_time(0.0));
    let mut d = 0.0;
    let mut input = c_input(&Input::<3>::new([1.0; 3], [1.0; 3], [1.0; 3]));
    unsafe {
        // Zeroed storage is not a generator or a trajectory.
        assert_eq!(
            otg_step(&mut *g, &input, &mut out),
            OTG_ERROR_NOT_INITIALIZED
        );
        assert_eq!(otg_reset(&mut *g), OTG_ERROR_NOT_INITIALIZED);
        assert_eq!(
            otg_calculate(&*g, &input, &mut *t),
            OTG_ERROR_NOT_INITIALIZED
        );
        assert_eq!(otg_at_time(&*t, 0.0, &mut state), OTG_ERROR_NOT_INITIALIZED);
        assert_eq!(
            otg_trajectory_duration(&*t, &mut d),
            OTG_ERROR_NOT_INITIALIZED
        );
        for dofs in [0, 9, 100, u32::MAX] {
            assert_eq!(otg_init(&mut *g, dofs, 0.001), OTG_ERROR_INVALID_DOFS);
            assert_eq!(otg_input_init(&mut input, dofs), OTG_ERROR_INVALID_DOFS);
        }
        assert_eq!(
            otg_step(&mut *g, &input, &mut out),
            OTG_ERROR_NOT_INITIALIZED
        );
        assert_eq!(otg_init(&mut *g, 3, 0.001), OTG_OK);
        // The input's dofs must be the generator's.
        for dofs in [0, 2, 4, 8, 9] {
            let mut other = input;
            other.dofs = dofs;
            assert_eq!(otg_step(&mut *g, &other, &mut out), OTG_ERROR_INVALID_DOFS);
            assert_eq!(otg_calculate(&*g, &other, &mut *t), OTG_ERROR_INVALID_DOFS);
        }
        for (sync, disc, control) in [
            (4, 0, 0),
            (u32::MAX, 0, 0),
            (0, 2, 0),
            (0, u32::MAX, 0),
            (0, 0, 2),
            (0, 0, u32::MAX),
        ] {
            let mut other = input;
            other.synchronization = sync;
            other.duration_discretization = disc;
            other.control_interface = control;
            assert_eq!(
                otg_step(&mut *g, &other, &mut out),
                OTG_ERROR_INVALID_OPTION
            );
            assert_eq!(out.error_dof, -1);
            let field = CStr::from_ptr(out.error_field).to_str().unwrap();
            let expected = if sync != 0 {
                "synchronization"
            } else if control != 0 {
                "control_interface"
            } else {
                "duration_discretization"
            };
            assert_eq!(field, expected);
            assert_eq!(
                otg_calculate(&*g, &other, &mut *t),
                OTG_ERROR_INVALID_OPTION
            );
        }
        // A per-DOF entry is checked where its array is used, for the first `dofs` DOFs.
        let mut other = input;
        other.per_dof_synchronization = [0, 3, 4, 9, 9, 9, 9, 9];
        other.per_dof_control_interface = [1, 0, 2, 9, 9, 9, 9, 9];
        assert!(otg_step(&mut *g, &other, &mut out) as i32 >= 0);
        otg_reset(&mut *g);
        for (sync, control, field) in [
            (1, 0, "per_dof_synchronization"),
            (0, 1, "per_dof_control_interface"),
        ] {
            let mut bad = other;
            bad.has_per_dof_synchronization = sync;
            bad.has_per_dof_control_interface = control;
            assert_eq!(otg_step(&mut *g, &bad, &mut out), OTG_ERROR_INVALID_OPTION);
            assert_eq!(out.error_dof, 2);
            assert_eq!(CStr::from_ptr(out.error_field).to_str(), Ok(field));
            bad.per_dof_synchronization[2] = 2;
            bad.per_dof_control_interface[2] = 1;
            assert!(otg_step(&mut *g, &bad, &mut out) as i32 >= 0, "{field}");
            otg_reset(&mut *g);
        }
        assert_eq!(otg_at_time(&*t, 0.0, &mut state), OTG_ERROR_NOT_INITIALIZED);
        // An error of otg names the DOF and field, and a rejected calculation leaves the
        // trajectory as it was.
        input.target_position = [0.5, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0];
        assert_eq!(otg_calculate(&*g, &input, &mut *t), OTG_OK);
        assert_eq!(otg_trajectory_duration(&*t, &mut d), OTG_OK);
        let mut bad = input;
        bad.max_velocity[2] = -1.0;
        assert_eq!(
            otg_step(&mut *g, &bad, &mut out),
            OTG_ERROR_NON_POSITIVE_LIMIT
        );
        assert_eq!(out.error_dof, 2);
        assert_eq!(CStr::from_ptr(out.error_field).to_str(), Ok("max_velocity"));
        assert_eq!(
            otg_calculate(&*g, &bad, &mut *t),
            OTG_ERROR_NON_POSITIVE_LIMIT
        );
        let mut d2 = 0.0;
        assert_eq!(otg_trajectory_duration(&*t, &mut d2), OTG_OK);
        assert_eq!(d.to_bits(), d2.to_bits());
        assert_eq!(otg_at_time(&*t, f64::NAN, &mut state), OTG_ERROR_NON_FINITE);
        assert_eq!(
            otg_at_time(&*t, f64::INFINITY, &mut state),
            OTG_ERROR_NON_FINITE
        );
        // The cycle time is checked where it is used, as by otg::Otg.
        assert_eq!(otg_init(&mut *g, 3, 0.0), OTG_OK);
        assert_eq!(
            otg_step(&mut *g, &input, &mut out),
            OTG_ERROR_INVALID_CYCLE_TIME
        );
        assert_eq!(out.error_dof, -1);
        assert!(out.error_field.is_null());
        assert_eq!(otg_calculate(&*g, &input, &mut *t), OTG_OK);
        input.duration_discretization = OTG_DISCRETIZATION_DISCRETE;
        assert_eq!(
            otg_calculate(&*g, &input, &mut *t),
            OTG_ERROR_INVALID_CYCLE_TIME
        );
        input.duration_discretization = OTG_DISCRETIZATION_CONTINUOUS;
        input.has_minimum_duration = 1;
        input.minimum_duration = -1.0;
        assert_eq!(
            otg_calculate(&*g, &input, &mut *t),
            OTG_ERROR_INVALID_MINIMUM_DURATION
        );
    }
}

/// The run of `examples/firmware_loop.rs` (limits lowered at cycle 600, NaN setpoints at
/// 1200–1204, the last accepted setpoint stepped on) through the C ABI and through
/// `otg::Otg<3>`: every cycle's output and status the same, bit for bit.
#[test]
fn firmware_loop_run_matches_otg_bit_for_bit() {
    let mut reference = Otg::<3>::new(0.001);
    let mut g = zeroed_generator();
    assert_eq!(unsafe { otg_init(&mut *g, 3, 0.001) }, OTG_OK);
    let mut input = Input::<3>::new([0.5, 0.5, 0.2], [2.0, 2.0, 1.0], [20.0, 20.0, 10.0]);
    input.target_position = [0.8, -0.4, 0.1];
    let mut out = zeroed_output();
    let (mut errors, mut finished_at) = (0, 0);
    for cycle in 1..=5000_u32 {
        if cycle == 600 {
            input.max_velocity = [0.2, 0.2, 0.1];
        }
        let mut setpoint = input;
        if (1200..1205).contains(&cycle) {
            setpoint.target_position[1] = f64::NAN;
        }
        let code = unsafe { otg_step(&mut *g, &c_input(&setpoint), &mut out) };
        let r = match reference.step(&setpoint) {
            Ok(r) => {
                input = setpoint;
                r
            }
            Err(e) => {
                errors += 1;
                assert_eq!(code, error_code(e));
                assert_eq!(
                    (out.error_dof, e),
                    (
                        1,
                        Error::NonFinite {
                            dof: 1,
                            field: "target_position"
                        }
                    )
                );
                let code = unsafe { otg_step(&mut *g, &c_input(&input), &mut out) };
                let r = reference.step(&input).unwrap();
                assert!(code as i32 >= 0);
                r
            }
        };
        same_output(&out, &r).unwrap_or_else(|e| panic!("cycle {cycle}: {e}"));
        input.current_position = r.new_position;
        input.current_velocity = r.new_velocity;
        input.current_acceleration = r.new_acceleration;
        if r.status == Status::Finished {
            assert_eq!(code, OTG_FINISHED);
            finished_at = cycle;
            break;
        }
    }
    assert_eq!(errors, 5);
    assert!(finished_at > 1205);
    assert_eq!(input.current_position, input.target_position);
}

#[path = "../examples/common/jog.rs"]
mod jog_scenario;

/// The jog of `examples/c/jog.c` (x by velocity on its own time, y and z by position
/// inside position limits, then x home by position) through the C ABI and through
/// `otg::Otg<3>`: every cycle's output and status the same, bit for bit.
#[test]
fn jog_run_matches_otg_bit_for_bit() {
    use jog_scenario::{CYCLE, CYCLES, HOME, command, setup};
    let mut reference = Otg::<3>::new(CYCLE);
    let mut g = zeroed_generator();
    assert_eq!(unsafe { otg_init(&mut *g, 3, CYCLE) }, OTG_OK);
    let mut input = setup();
    let mut out = zeroed_output();
    let mut home = None;
    for cycle in 1..=CYCLES {
        command(cycle, &mut input);
        let code = unsafe { otg_step(&mut *g, &c_input(&input), &mut out) };
        let r = reference.step(&input).unwrap();
        same_output(&out, &r).unwrap_or_else(|e| panic!("cycle {cycle}: {e}"));
        let finished = r.status == Status::Finished;
        assert_eq!(code, if finished { OTG_FINISHED } else { OTG_OK });
        input.set_current_from(&r);
        if cycle >= HOME && finished {
            home = Some(cycle);
            break;
        }
    }
    assert!(home.is_some());
    assert_eq!(input.current_position, input.target_position);
}

/// Position limits through the C ABI: the flags, ±INFINITY for a DOF without one, and
/// each error with its code, DOF and field, as `otg` reports it.
#[test]
fn position_limits_and_their_errors() {
    let mut g = zeroed_generator();
    let mut t = zeroed_trajectory();
    let mut out = zeroed_output();
    let mut input = Input::<2>::new([1.0; 2], [1.0; 2], [1.0; 2]);
    input.current_velocity = [0.8, 0.0];
    input.target_position = [0.1, 1.0];
    let free = Otg::<2>::new(0.001).calculate(&input).unwrap();
    let peak = free.position_extrema(0).unwrap().max;
    assert!(peak > 0.3, "{peak}");
    let mut c = c_input(&input);
    unsafe { assert_eq!(otg_init(&mut *g, 2, 0.001), OTG_OK) };
    // Set by otg_input_init, unused without the flags.
    c.min_position = [f64::NEG_INFINITY; OTG_MAX_DOFS];
    c.max_position = [f64::INFINITY; OTG_MAX_DOFS];
    let run = |c: &OtgInput, out: &mut OtgOutput, t: &mut OtgTrajectory| {
        let mut g = zeroed_generator();
        unsafe {
            otg_init(&mut *g, 2, 0.001);
            let code = otg_calculate(&*g, c, t);
            assert_eq!(otg_step(&mut *g, c, out), code);
            code
        }
    };
    let field = |out: &OtgOutput| {
        (!out.error_field.is_null())
            .then(|| unsafe { CStr::from_ptr(out.error_field) }.to_str().unwrap())
    };
    // The limits of one DOF only: the other's entries infinite.
    for (lo, hi, expected) in [
        (f64::NEG_INFINITY, f64::INFINITY, OTG_OK),
        (f64::NEG_INFINITY, peak + 0.01, OTG_OK),
        (-0.5, f64::INFINITY, OTG_OK),
        (f64::NEG_INFINITY, 0.2, OTG_ERROR_POSITION_LIMITS),
    ] {
        let mut limited = c;
        (limited.has_min_position, limited.has_max_position) = (1, 1);
        limited.min_position[0] = lo;
        limited.max_position[0] = hi;
        let mut reference = input;
        reference.min_position = Some([lo, f64::NEG_INFINITY]);
        reference.max_position = Some([hi, f64::INFINITY]);
        let r = Otg::<2>::new(0.001).calculate(&reference);
        assert_eq!(run(&limited, &mut out, &mut t), expected, "{lo} {hi}");
        match r {
            Ok(r) => {
                let mut d = 0.0;
                unsafe { otg_trajectory_duration(&*t, &mut d) };
                assert_eq!(d.to_bits(), r.duration().to_bits());
            }
            Err(e) => {
                assert_eq!(error_code(e), expected);
                assert_eq!((out.error_dof, field(&out)), (0, None));
            }
        }
    }
    // One flag alone.
    let mut upper = c;
    upper.has_max_position = 1;
    upper.max_position[0] = peak + 0.01;
    assert_eq!(run(&upper, &mut out, &mut t), OTG_OK);
    // Input errors: NaN or an infinity of the wrong sign, min not below max, a position
    // outside.
    type Case = (usize, f64, f64, OtgStatus, i32, Option<&'static str>);
    let cases: [Case; 6] = [
        (
            0,
            f64::NAN,
            1.0,
            OTG_ERROR_NON_FINITE,
            0,
            Some("min_position"),
        ),
        (
            1,
            -1.0,
            f64::NAN,
            OTG_ERROR_NON_FINITE,
            1,
            Some("max_position"),
        ),
        (
            1,
            f64::INFINITY,
            2.0,
            OTG_ERROR_NON_FINITE,
            1,
            Some("min_position"),
        ),
        (
            0,
            -1.0,
            f64::NEG_INFINITY,
            OTG_ERROR_NON_FINITE,
            0,
            Some("max_position"),
        ),
        (1, 0.5, 0.5, OTG_ERROR_INVALID_POSITION_LIMITS, 1, None),
        (
            1,
            0.5,
            2.0,
            OTG_ERROR_POSITION_OUTSIDE_LIMITS,
            1,
            Some("current_position"),
        ),
    ];
    for (dof, lo, hi, code, error_dof, error_field) in cases {
        let mut bad = c;
        (bad.has_min_position, bad.has_max_position) = (1, 1);
        bad.min_position[dof] = lo;
        bad.max_position[dof] = hi;
        assert_eq!(run(&bad, &mut out, &mut t), code, "{dof} {lo} {hi}");
        assert_eq!((out.error_dof, field(&out)), (error_dof, error_field));
    }
    let mut bad = c;
    bad.has_max_position = 1;
    bad.max_position[1] = 0.5;
    assert_eq!(
        run(&bad, &mut out, &mut t),
        OTG_ERROR_POSITION_OUTSIDE_LIMITS
    );
    assert_eq!((out.error_dof, field(&out)), (1, Some("target_position")));
}

/// `otg_input_init`'s defaults are `otg::Input::new`'s: with the limits set, the same
/// `otg::Input` (and a zeroed struct with the limits set is too, flags off).
#[test]
fn input_init_is_input_new() {
    for n in 1..=OTG_MAX_DOFS {
        let mut c: OtgInput = unsafe { core::mem::zeroed() };
        let zeroed = c;
        assert_eq!(unsafe { otg_input_init(&mut c, n as u32) }, OTG_OK);
        for mut c in [c, zeroed] {
            c.dofs = n as u32;
            c.enabled = core::array::from_fn(|i| u8::from(i < n));
            c.max_velocity = [1.0; OTG_MAX_DOFS];
            c.max_acceleration = [2.0; OTG_MAX_DOFS];
            c.max_jerk = [3.0; OTG_MAX_DOFS];
            let mut expected = Input::<OTG_MAX_DOFS>::new(
                [1.0; OTG_MAX_DOFS],
                [2.0; OTG_MAX_DOFS],
                [3.0; OTG_MAX_DOFS],
            );
            for i in n..OTG_MAX_DOFS {
                expected.enabled[i] = false;
                expected.max_velocity[i] = 1.0;
                expected.max_acceleration[i] = 1.0;
                expected.max_jerk[i] = 1.0;
            }
            assert_eq!(input_of::<OTG_MAX_DOFS>(&c, n).ok(), Some(expected));
        }
    }
}

/// One valid DOF, beyond the limits a quarter of the time (the same draw as the
/// synchronization tests: the generator's own strategy, brought beyond a limit).
fn any_dof() -> impl Strategy<Value = Dof> {
    (
        strategies::dof(1e-1, 1e1, 1e2),
        prop::bool::weighted(0.25),
        -1.0f64..1.0,
        strategies::log_uniform(1.0, 10.0),
    )
        .prop_map(|(mut d, out, x, f)| {
            if out {
                // Beyond the velocity or acceleration limit by a factor f.
                if x < 0.0 {
                    d.v0 = if x < -0.5 { d.lim.vmin } else { d.lim.vmax } * f;
                } else {
                    d.a0 = if x > 0.5 { d.lim.amin } else { d.lim.amax } * f;
                }
            }
            d
        })
}

/// Options of a calculation, as drawn.
#[derive(Clone, Copy, Debug)]
struct Options {
    /// Synchronization mode (0 to 3, as `sync_mode`).
    sync: u8,
    /// Per-DOF modes, where drawn.
    per_dof_sync: Option<[u8; OTG_MAX_DOFS]>,
    /// Every DOF under velocity control.
    velocity: bool,
    /// Per-DOF control interfaces (bit i: DOF i by velocity), where drawn.
    per_dof_velocity: Option<u8>,
    discrete: bool,
    min_duration: Option<f64>,
    /// Below 32: that DOF (mod M) disabled.
    disabled: u8,
    /// Position limits placed on the free trajectory (see `place_limits`), where drawn.
    limits: Option<(u8, [(f64, f64); OTG_MAX_DOFS])>,
}

fn sync_mode(k: u8) -> Synchronization {
    match k % 4 {
        0 => Synchronization::Time,
        1 => Synchronization::Phase,
        2 => Synchronization::None,
        _ => Synchronization::TimeIfNecessary,
    }
}

/// Options of a calculation: every synchronization mode, globally and per DOF, the
/// velocity interface, globally and per DOF, discretization, minimum duration, a disabled
/// DOF, and position limits (crossed by the free trajectory or not).
fn options() -> impl Strategy<Value = Options> {
    let limit = prop_oneof![4 => -0.2f64..1.3, 1 => Just(f64::INFINITY)];
    (
        (
            0u8..4,
            prop::option::weighted(0.2, prop::array::uniform8(0u8..4)),
            prop::bool::weighted(0.15),
            prop::option::weighted(0.2, any::<u8>()),
        ),
        (
            prop::bool::weighted(0.3),
            prop::option::weighted(0.2, 0.0f64..20.0),
            any::<u8>(),
            prop::option::weighted(0.4, (0u8..3, prop::array::uniform8((limit.clone(), limit)))),
        ),
    )
        .prop_map(
            |(
                (sync, per_dof_sync, velocity, per_dof_velocity),
                (discrete, min_duration, disabled, limits),
            )| {
                Options {
                    sync,
                    per_dof_sync,
                    velocity,
                    per_dof_velocity,
                    discrete,
                    min_duration,
                    disabled,
                    limits,
                }
            },
        )
}

/// Position limits on `input` from its trajectory without them, `free`: per DOF, each side
/// at fraction `u` of the way from the farther of start and target to the extremum on that
/// side (u < 1: crossed by the free trajectory, so the search runs or refuses; u > 1:
/// beyond it; u < 0: inside the way, an input error), or none (u infinite). `kind` 0:
/// every side beyond the extremum (the limits hold); 1: so but for one side of one DOF,
/// crossed; 2: as drawn.
fn place_limits<const M: usize>(
    input: &mut Input<M>,
    free: &Trajectory<M>,
    (kind, u): &(u8, [(f64, f64); OTG_MAX_DOFS]),
) {
    let beyond = |u: f64| 1.0 + u.abs();
    let mut u = *u;
    if *kind < 2 {
        let crossed = usize::from(u[0].0.to_bits() as u8) % M;
        for (i, (lo, hi)) in u.iter_mut().enumerate() {
            let keep = *kind == 1 && i == crossed;
            *lo = beyond(*lo);
            *hi = if keep {
                hi.clamp(0.0, 1.0)
            } else {
                beyond(*hi)
            };
        }
    }
    let mut lo = [f64::NEG_INFINITY; M];
    let mut hi = [f64::INFINITY; M];
    for i in 0..M {
        let Some(e) = free.position_extrema(i) else {
            continue;
        };
        let (p0, pf) = (input.current_position[i], input.target_position[i]);
        let (a, b) = (p0.min(pf), p0.max(pf));
        let (ulo, uhi) = u[i];
        if ulo.is_finite() {
            lo[i] = a + ulo * (e.min - a);
        }
        if uhi.is_finite() {
            hi[i] = b + uhi * (e.max - b);
        }
    }
    input.min_position = Some(lo);
    input.max_position = Some(hi);
}

/// The calculation, the samples along it and a short closed-loop run through the C ABI
/// are `otg::Otg<M>`'s, bit for bit (on a thread with a large stack: the position limits'
/// search in an unoptimized build needs more than a test thread's 2 MiB).
fn same_as_otg<const M: usize>(dofs: &[Dof], opts: Options) -> Result<(), TestCaseError> {
    let dofs: [Dof; M] = core::array::from_fn(|i| dofs[i]);
    std::thread::Builder::new()
        .stack_size(64 << 20)
        .spawn(move || same_as_otg_on(&dofs, opts))
        .expect("a thread")
        .join()
        .unwrap_or_else(|e| std::panic::resume_unwind(e))
}

fn same_as_otg_on<const M: usize>(dofs: &[Dof; M], opts: Options) -> Result<(), TestCaseError> {
    let mut input = input_of_dofs(dofs);
    input.synchronization = sync_mode(opts.sync);
    input.per_dof_synchronization = opts
        .per_dof_sync
        .map(|m| core::array::from_fn(|i| sync_mode(m[i])));
    if opts.velocity {
        input.control_interface = ControlInterface::Velocity;
    }
    input.per_dof_control_interface = opts.per_dof_velocity.map(|bits| {
        core::array::from_fn(|i| {
            if bits >> i & 1 == 1 {
                ControlInterface::Velocity
            } else {
                ControlInterface::Position
            }
        })
    });
    if opts.discrete {
        input.duration_discretization = DurationDiscretization::Discrete;
    }
    input.minimum_duration = opts.min_duration;
    // Mostly all enabled; sometimes one DOF disabled.
    if opts.disabled < 32 {
        input.enabled[usize::from(opts.disabled) % M] = false;
    }
    let reference = Otg::<M>::new(0.001);
    if let (Some(u), Ok(free)) = (opts.limits, reference.calculate(&input)) {
        place_limits(&mut input, &free, &u);
    }
    let mut g = zeroed_generator();
    let mut t = zeroed_trajectory();
    let c = c_input(&input);
    let code = unsafe {
        otg_init(&mut *g, M as u32, 0.001);
        otg_calculate(&*g, &c, &mut *t)
    };
    match reference.calculate(&input) {
        Err(e) => prop_assert_eq!(code, error_code(e)),
        Ok(traj) => {
            prop_assert_eq!(code, OTG_OK);
            let mut d = 0.0;
            unsafe { otg_trajectory_duration(&*t, &mut d) };
            prop_assert_eq!(d.to_bits(), traj.duration().to_bits());
            let mut s = state_of(&Trajectory::<OTG_MAX_DOFS>::idle().at_time(0.0));
            for k in 0..=16 {
                let time = traj.duration() * f64::from(k) / 16.0 + if k == 16 { 0.5 } else { 0.0 };
                prop_assert_eq!(unsafe { otg_at_time(&*t, time, &mut s) }, OTG_OK);
                let r = traj.at_time(time);
                for (a, b) in [
                    (&s.position, &r.position),
                    (&s.velocity, &r.velocity),
                    (&s.acceleration, &r.acceleration),
                    (&s.jerk, &r.jerk),
                ] {
                    let bits = |x: &[f64]| x.iter().map(|v| v.to_bits()).collect::<Vec<_>>();
                    prop_assert_eq!(bits(&a[..M]), bits(b), "t = {}", time);
                }
            }
        }
    }
    // A closed-loop run of a few hundred cycles (the cached steps and the first one).
    let mut reference = reference;
    let mut out = zeroed_output();
    for cycle in 0..300 {
        let code = unsafe { otg_step(&mut *g, &c_input(&input), &mut out) };
        match reference.step(&input) {
            Err(e) => {
                prop_assert_eq!(code, error_code(e));
                let (dof, field) = error_detail(e);
                prop_assert_eq!(out.error_dof, dof);
                prop_assert_eq!(out.error_field, field);
                break;
            }
            Ok(r) => {
                same_output(&out, &r)
                    .map_err(|e| TestCaseError::fail(format!("cycle {cycle}: {e}")))?;
                input.set_current_from(&r);
            }
        }
    }
    Ok(())
}

macro_rules! bit_for_bit {
    ($($name:ident: $m:literal),*) => {$(
        proptest! {
            #![proptest_config(proptest_config(24))]
            #[test]
            fn $name(
                dofs in prop::collection::vec(any_dof(), $m),
                opts in options(),
            ) {
                same_as_otg::<$m>(&dofs, opts)?;
            }
        }
    )*};
}

bit_for_bit!(same_as_otg_1: 1, same_as_otg_2: 2, same_as_otg_3: 3, same_as_otg_6: 6, same_as_otg_7: 7, same_as_otg_8: 8);

/// One trajectory object filled by generators of different DOF counts (with the `dofs-N`
/// features, of different solvers): each calculation is that generator's, and after a
/// rejected one the object holds the previous trajectory (same solver) or none.
#[test]
fn one_trajectory_object_for_generators_of_different_dofs() {
    let (mut g2, mut g3) = (zeroed_generator(), zeroed_generator());
    let mut t = zeroed_trajectory();
    let mut i2 = Input::<2>::new([1.0; 2], [2.0; 2], [10.0; 2]);
    i2.target_position = [0.7, -0.2];
    let mut i3 = Input::<3>::new([1.0; 3], [2.0; 3], [10.0; 3]);
    i3.target_position = [0.1, 0.4, 2.0];
    let d2 = Otg::<2>::new(0.001).calculate(&i2).unwrap().duration();
    let d3 = Otg::<3>::new(0.001).calculate(&i3).unwrap().duration();
    let mut bad3 = c_input(&i3);
    bad3.max_jerk[0] = 0.0;
    let mut d = 0.0;
    unsafe {
        assert_eq!(otg_init(&mut *g2, 2, 0.001), OTG_OK);
        assert_eq!(otg_init(&mut *g3, 3, 0.001), OTG_OK);
        for _ in 0..2 {
            assert_eq!(otg_calculate(&*g3, &c_input(&i3), &mut *t), OTG_OK);
            assert_eq!(otg_trajectory_duration(&*t, &mut d), OTG_OK);
            assert_eq!(d.to_bits(), d3.to_bits());
            assert_eq!(otg_calculate(&*g2, &c_input(&i2), &mut *t), OTG_OK);
            assert_eq!(otg_trajectory_duration(&*t, &mut d), OTG_OK);
            assert_eq!(d.to_bits(), d2.to_bits());
        }
        assert_eq!(
            otg_calculate(&*g3, &bad3, &mut *t),
            OTG_ERROR_NON_POSITIVE_LIMIT
        );
        match otg_trajectory_duration(&*t, &mut d) {
            OTG_OK => assert_eq!(d.to_bits(), d2.to_bits()),
            code => assert_eq!(code, OTG_ERROR_NOT_INITIALIZED),
        }
    }
}
