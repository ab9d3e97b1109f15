#!/usr/bin/env bash
# Build the JSON-lines CLI (examples/cli.rs) and check it against Ruckig with
# tools/check_cli.py, using the venv of tools/gen_reference.sh (tools/.venv,
# ruckig==0.19.4).  All arguments are passed through, e.g.:
#   tools/check_cli.sh --count 3000 --kind inlimit --sample 200
#   tools/check_cli.sh --kind beyond --timing 20
set -euo pipefail

source "$(dirname "${BASH_SOURCE[0]}")/venv.sh"

cd "$root"
cargo build --quiet --release --example cli
exec "$venv/bin/python" "$here/check_cli.py" "$@"
