//! Jogging one axis by velocity while the others move to positions: the program of
//! `examples/c/jog.c` through the Rust API, printing the same lines
//! (`tools/c_example.sh` compares them).
//!
//! ```text
//! cargo run -p otg-ffi --example jog
//! ```

use otg::{Otg, Status};

#[path = "common/jog.rs"]
mod jog_scenario;
use jog_scenario::{CYCLE, CYCLES, HOME, command, setup};

fn main() {
    let mut otg = Otg::<3>::new(CYCLE);
    let mut input = setup();
    let mut recalculations = 0;
    println!("cycle   time[s]   x[m]      y[m]      z[m]      vx[m/s]   event");
    for cycle in 1..=CYCLES {
        let event = command(cycle, &mut input);
        let out = match otg.step(&input) {
            Ok(out) => out,
            Err(e) => {
                println!("cycle {cycle}: {e}");
                std::process::exit(1);
            }
        };
        for i in 1..3 {
            let (lo, hi) = (
                input.min_position.map_or(f64::NEG_INFINITY, |m| m[i]),
                input.max_position.map_or(f64::INFINITY, |m| m[i]),
            );
            assert!(
                (lo..=hi).contains(&out.new_position[i]),
                "cycle {cycle}: axis {i} leaves its position limits"
            );
        }
        recalculations += u32::from(out.new_calculation);
        input.set_current_from(&out);
        let p = out.new_position;
        let t = f64::from(cycle) * CYCLE;
        let vx = out.new_velocity[0];
        if cycle >= HOME && out.status == Status::Finished {
            let d = out.duration;
            println!(
                "{cycle:5} {t:9.3} {:9.5} {:9.5} {:9.5} {vx:9.5}   home in {d:.3} s",
                p[0], p[1], p[2]
            );
            break;
        }
        if !event.is_empty() || cycle % 250 == 0 {
            println!(
                "{cycle:5} {t:9.3} {:9.5} {:9.5} {:9.5} {vx:9.5}   {event}",
                p[0], p[1], p[2]
            );
        }
    }
    println!("{recalculations} calculations");
    assert_eq!(input.current_position, input.target_position);
}
