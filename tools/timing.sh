#!/usr/bin/env bash
# Build the worst-case and CLI examples and time the same inputs with otg and Ruckig side
# by side (tools/timing.py; venv tools/.venv with ruckig==0.19.4). Arguments are passed
# through, e.g.:
#   tools/timing.sh                      # 10,000 inputs per DOF count, fastest of 5 in
#                                        # each of 3 alternating passes (the slowest 2 %
#                                        # of either side in 10 more)
#   tools/timing.sh --seed 20261214      # an unseen set (worst_case --seed)
#   tools/timing.sh --count 2000 --reps 3
set -euo pipefail

source "$(dirname "${BASH_SOURCE[0]}")/venv.sh"

cd "$root"
cargo build --quiet --release --example cli --example worst_case
exec "$venv/bin/python" "$here/timing.py" "$@"
