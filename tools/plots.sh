#!/usr/bin/env bash
# Regenerates the figures under docs/figures/ from the plotting examples (paper_fig3:
# fig3.svg; hybrid_switching: fig4.svg, fig5.svg) and renders each to PNG with
# rsvg-convert (librsvg2-bin), which fails on an SVG it cannot draw.
#
#   bash tools/plots.sh           rewrite docs/figures/*.svg
#   bash tools/plots.sh --check   regenerate into a temporary directory; fail if the
#                                 committed SVGs differ from it (the output is
#                                 deterministic: the same data give the same bytes)
set -euo pipefail

cd "$(dirname "${BASH_SOURCE[0]}")/.."

check=false
case "${1:-}" in
    --check) check=true ;;
    "") ;;
    *)
        echo "usage: tools/plots.sh [--check]" >&2
        exit 2
        ;;
esac

figures=(fig3 fig4 fig5)
tmp="$(mktemp -d)"
trap 'rm -rf "${tmp}"' EXIT
if ${check}; then
    out="${tmp}/svg"
else
    out=docs/figures
fi
mkdir -p "${out}"

cargo run --quiet --example paper_fig3 -- --out "${out}"
cargo run --quiet --example hybrid_switching -- --out "${out}"

status=0
if command -v rsvg-convert >/dev/null; then
    for f in "${figures[@]}"; do
        if rsvg-convert "${out}/${f}.svg" -o "${tmp}/${f}.png"; then
            echo "${f}.svg renders"
        else
            echo "${f}.svg does not render"
            status=1
        fi
    done
else
    echo "rsvg-convert not found (Debian: librsvg2-bin): the SVGs were not rendered"
fi

if ${check}; then
    for f in "${figures[@]}"; do
        if cmp -s "docs/figures/${f}.svg" "${out}/${f}.svg"; then
            echo "docs/figures/${f}.svg is up to date"
        else
            echo "docs/figures/${f}.svg differs from what the examples draw: run bash tools/plots.sh"
            status=1
        fi
    done
fi
exit "${status}"
