#!/usr/bin/env bash
# Create tools/.venv with the pinned test oracle (ruckig==0.19.4) and run
# tools/gen_reference.py with it from the repository root.  All arguments are
# passed through, e.g.:
#   tools/gen_reference.sh                    # tests/data/reference_1dof.csv
#   tools/gen_reference.sh --kind beyond      # tests/data/reference_beyond_1dof.csv
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/venv.sh"

cd "$root"
exec "$venv/bin/python" "$here/gen_reference.py" "$@"
