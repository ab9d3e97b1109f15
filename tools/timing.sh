#!/usr/bin/env bash
# Build the worst-case and CLI examples and the native Ruckig (tools/ruckig_native.sh), and
# time the same inputs with otg, the native Ruckig and the Ruckig wheel side by side
# (tools/timing.py; venv tools/.venv with ruckig==0.19.4), on the fixed set and on the
# distribution of Ruckig's own benchmark. Arguments are passed through, e.g.:
#   tools/timing.sh                      # 10,000 inputs per set and DOF count, fastest of
#                                        # 5 in each of 3 alternating passes (the slowest
#                                        # 2 % of any side in 10 more)
#   tools/timing.sh --seed 20261214      # unseen sets (worst_case --seed)
#   tools/timing.sh --count 2000 --reps 3 --sets ruckig
set -euo pipefail

source "$(dirname "${BASH_SOURCE[0]}")/venv.sh"

cd "$root"
cargo build --quiet --release --example cli --example worst_case
bash "$here/ruckig_native.sh"
exec "$venv/bin/python" "$here/timing.py" "$@"
