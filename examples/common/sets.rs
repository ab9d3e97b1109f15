//! Every input set `--set` names, for `worst_case` and `instructions`: the manifold sets
//! (`manifolds.rs`) and the feature sets (`features.rs`).
#![allow(dead_code)]

use otg::Input;

use super::{features, manifolds};

/// The set `name` (a manifold set or a feature set) of `count` inputs from `seed`.
pub fn input_set<const N: usize>(name: &str, count: usize, seed: u64) -> Option<Vec<Input<N>>> {
    manifolds::manifold_set::<N>(name, count, seed)
        .or_else(|| features::feature_set::<N>(name, count, seed))
}

/// Whether `--set` knows `name`.
pub fn known_set(name: &str) -> bool {
    manifolds::SETS.contains(&name) || features::SETS.contains(&name)
}

/// Every name `--set` accepts.
pub fn set_names() -> String {
    let names: Vec<&str> = manifolds::SETS
        .iter()
        .chain(&features::SETS)
        .copied()
        .collect();
    names.join(", ")
}
