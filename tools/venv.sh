# Sourced by the tools' wrappers: defines $here, $root and $venv, and makes sure tools/.venv
# exists with the pinned test oracle (ruckig==0.19.4), installing it only when missing.
here="$(cd "$(dirname "${BASH_SOURCE[1]}")" && pwd)"
root="$(cd "$here/.." && pwd)"
venv="$here/.venv"

if [[ ! -x "$venv/bin/python" ]]; then
    "${PYTHON:-python3}" -m venv "$venv"
fi
if ! "$venv/bin/python" -c 'import importlib.metadata as m, sys; sys.exit(m.version("ruckig") != "0.19.4")' 2>/dev/null; then
    "$venv/bin/python" -m pip install --quiet --disable-pip-version-check "ruckig==0.19.4"
fi
