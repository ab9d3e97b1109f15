#!/usr/bin/env bash
# Build the JSON-lines CLI (examples/cli.rs) and check it on synchronized multi-DOF cases
# against Ruckig with tools/check_cli_multi.py (venv tools/.venv, ruckig==0.19.4). All
# arguments are passed through, e.g.:
#   tools/check_cli_multi.sh --dofs 6 --count 3000 --kind inlimit
#   tools/check_cli_multi.sh --dofs 7 --kind beyond --timing 20
set -euo pipefail

source "$(dirname "${BASH_SOURCE[0]}")/venv.sh"

cd "$root"
cargo build --quiet --release --example cli
exec "$venv/bin/python" "$here/check_cli_multi.py" "$@"
