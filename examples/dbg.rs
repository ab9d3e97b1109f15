use otg::{Input, Otg};
fn main() {
    let args: Vec<f64> = std::env::args().skip(1).map(|s| s.parse().unwrap()).collect();
    let mut inp = Input::<1>::new([args[6]], [args[8]], [args[10]]);
    inp.current_position = [args[0]]; inp.current_velocity = [args[1]]; inp.current_acceleration = [args[2]];
    inp.target_position = [args[3]]; inp.target_velocity = [args[4]]; inp.target_acceleration = [args[5]];
    inp.min_velocity = Some([args[7]]); inp.min_acceleration = Some([args[9]]);
    let r = Otg::<1>::new(0.001).calculate(&inp);
    match r { Ok(t) => { println!("{} {:?}", t.duration(), t.profiles()[0].kind()); for s in t.profiles()[0].segments() { println!("{:?}", s); } println!("{:?}", t.profiles()[0].end_state()); }, Err(e) => println!("{e}") }
}
