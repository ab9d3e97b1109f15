//! The on-target budgets (`firmware/budgets.txt`, checked by `tools/qemu_bench.sh` in QEMU):
//! every figure the script measures has a budget, once, and the budgets are consistent
//! (mean ≤ p99 ≤ max, the M7 with its DP FPU below the M4F, more DOFs no cheaper at the
//! mean). The counts themselves need QEMU and are checked by the script.

use std::collections::BTreeMap;

// (an386-f32: the M4F running Otg<N, f32>.)
const BOARDS: [&str; 3] = ["an386", "an500", "an386-f32"];
const DOFS: [&str; 4] = ["1", "3", "6", "7"];
const METRICS: [&str; 7] = [
    "calc_mean",
    "calc_p99",
    "calc_max",
    "step_mean",
    "step_p99",
    "step_max",
    "stack",
];

fn budgets() -> BTreeMap<(String, String, String), u64> {
    let text = include_str!("../firmware/budgets.txt");
    let mut map = BTreeMap::new();
    for line in text
        .lines()
        .filter(|l| !l.trim().is_empty() && !l.starts_with('#'))
    {
        let w: Vec<&str> = line.split_whitespace().collect();
        assert_eq!(w.len(), 4, "budget line {line:?}");
        let key = (w[0].to_string(), w[1].to_string(), w[2].to_string());
        let value = w[3].parse().expect("a budget is a whole number");
        assert!(map.insert(key, value).is_none(), "budget twice: {line:?}");
    }
    map
}

#[test]
fn every_figure_has_one_budget() {
    let b = budgets();
    for board in BOARDS {
        for d in DOFS {
            for m in METRICS {
                assert!(
                    b.contains_key(&(board.into(), d.into(), m.into())),
                    "{board} {d} {m}"
                );
            }
        }
        assert!(
            b.contains_key(&(board.into(), "-".into(), "flash".into())),
            "{board} flash"
        );
    }
    assert_eq!(b.len(), BOARDS.len() * (DOFS.len() * METRICS.len() + 1));
}

#[test]
fn budgets_are_consistent() {
    let b = budgets();
    let get = |board: &str, d: &str, m: &str| b[&(board.to_string(), d.to_string(), m.to_string())];
    for board in BOARDS {
        for d in DOFS {
            for kind in ["calc", "step"] {
                let (mean, p99, max) = (
                    get(board, d, &format!("{kind}_mean")),
                    get(board, d, &format!("{kind}_p99")),
                    get(board, d, &format!("{kind}_max")),
                );
                assert!(0 < mean && mean <= p99 && p99 <= max, "{board} {d} {kind}");
            }
        }
        for w in DOFS.windows(2) {
            assert!(
                get(board, w[0], "calc_mean") <= get(board, w[1], "calc_mean"),
                "{board} {w:?}"
            );
        }
    }
    for d in DOFS {
        assert!(
            get("an500", d, "calc_mean") < get("an386", d, "calc_mean"),
            "{d} DOFs"
        );
        assert!(
            get("an500", d, "calc_max") < get("an386", d, "calc_max"),
            "{d} DOFs"
        );
        assert!(
            get("an386-f32", d, "calc_max") < get("an386", d, "calc_max"),
            "{d} DOFs"
        );
    }
}
