#!/usr/bin/env bash
# Create tools/.venv with the pinned test oracle (ruckig==0.19.4) and run
# tools/gen_reference.py with it from the repository root.  All arguments are
# passed through, e.g.:
#   tools/gen_reference.sh                    # tests/data/reference_1dof.csv
#   tools/gen_reference.sh --kind beyond      # tests/data/reference_beyond_1dof.csv
set -euo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
root="$(cd "$here/.." && pwd)"
venv="$here/.venv"

if [[ ! -x "$venv/bin/python" ]]; then
    "${PYTHON:-python3}" -m venv "$venv"
fi
"$venv/bin/python" -m pip install --quiet --disable-pip-version-check "ruckig==0.19.4"

cd "$root"
exec "$venv/bin/python" "$here/gen_reference.py" "$@"
