# Sourced by tools/ruckig_arm.sh and tools/ruckig_native.sh: makes sure Ruckig 0.19.4's
# sources are unpacked in $ruckig_work/ruckig-0.19.4 (set $ruckig_work first; under
# target/, never in the repository) and sets $ruckig_src to that directory.
# The sdist comes from PyPI (pip downloads it by building its metadata: scikit-build-core
# and cmake in a venv of $ruckig_work); its SHA-256 is checked.
RUCKIG_SDIST_SHA256=71d003bf0ff9aa0031d4520b0290a5ffa6458149f5afce8be3ed6d6fba49ea64
ruckig_src="$ruckig_work/ruckig-0.19.4"
mkdir -p "$ruckig_work"
if [[ ! -d "$ruckig_src" ]]; then
    if [[ ! -f "$ruckig_work/ruckig-0.19.4.tar.gz" ]]; then
        [[ -x "$ruckig_work/venv/bin/pip" ]] || python3 -m venv "$ruckig_work/venv"
        "$ruckig_work/venv/bin/pip" install --quiet scikit-build-core cmake
        PATH="$ruckig_work/venv/bin:$PATH" "$ruckig_work/venv/bin/pip" download --quiet \
            ruckig==0.19.4 --no-binary :all: --no-deps --no-build-isolation -d "$ruckig_work"
    fi
    echo "$RUCKIG_SDIST_SHA256  $ruckig_work/ruckig-0.19.4.tar.gz" | sha256sum -c --quiet
    tar -xzf "$ruckig_work/ruckig-0.19.4.tar.gz" -C "$ruckig_work"
fi
