//! With the `serde` feature: inputs and profiles survive a JSON round trip, and a
//! deserialized profile evaluates exactly like the original (`cargo test --features serde`).
#![cfg(feature = "serde")]

use otg::{Input, Otg, Profile};

#[test]
fn input_and_profile_round_trip() {
    let mut input = Input::<2>::new([1.0, 2.0], [3.0, 4.0], [10.0, 20.0]);
    input.current_velocity = [0.5, -0.25];
    input.target_position = [1.0, -2.0];
    input.min_velocity = Some([-0.5, -1.0]);
    let text = serde_json::to_string(&input).expect("serialize input");
    let back: Input<2> = serde_json::from_str(&text).expect("deserialize input");
    assert_eq!(back, input);

    let traj = Otg::<2>::new(0.001)
        .calculate(&input)
        .expect("a trajectory");
    for prof in traj.profiles() {
        let text = serde_json::to_string(prof).expect("serialize profile");
        let back: Profile = serde_json::from_str(&text).expect("deserialize profile");
        assert_eq!(&back, prof);
        for k in 0..=20 {
            let t = prof.duration() * k as f64 / 20.0;
            assert_eq!(back.at_time(t), prof.at_time(t));
        }
    }
}
