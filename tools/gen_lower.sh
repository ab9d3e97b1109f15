#!/usr/bin/env bash
# Create tools/.venv with the pinned test oracle (ruckig==0.19.4) and run
# tools/gen_lower.py with it from the repository root.  All arguments are
# passed through, e.g.:
#   tools/gen_lower.sh --dofs 3    # tests/data/lower_3dof.csv
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/venv.sh"

cd "$root"
exec "$venv/bin/python" "$here/gen_lower.py" "$@"
