#!/usr/bin/env bash
# Build the JSON-lines CLI (examples/cli.rs) and check it against Ruckig with
# tools/check_cli.py, using the venv of tools/gen_reference.sh (tools/.venv,
# ruckig==0.19.4).  All arguments are passed through, e.g.:
#   tools/check_cli.sh --count 3000 --kind inlimit --sample 200
#   tools/check_cli.sh --kind beyond --timing 20
set -euo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
root="$(cd "$here/.." && pwd)"
venv="$here/.venv"

# Same venv as gen_reference.sh; install the pinned oracle only when missing.
if [[ ! -x "$venv/bin/python" ]]; then
    "${PYTHON:-python3}" -m venv "$venv"
fi
if ! "$venv/bin/python" -c 'import importlib.metadata as m, sys; sys.exit(m.version("ruckig") != "0.19.4")' 2>/dev/null; then
    "$venv/bin/python" -m pip install --quiet --disable-pip-version-check "ruckig==0.19.4"
fi

cd "$root"
cargo build --quiet --release --example cli
exec "$venv/bin/python" "$here/check_cli.py" "$@"
