#!/usr/bin/env bash
# The test of `cubemono figures --quick`: every figure's data and images into a temporary folder,
# then tests/tools/check_figures.py checks one property per figure. Usage: figures_quick.sh BIN SRC PYTHON
set -euo pipefail
bin=$1 src=$2 python=$3
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
"$bin/cubemono" figures --quick --out "$out" > "$out.log"
cat "$out.log"; rm -f "$out.log"
"$python" "$src/tests/tools/check_figures.py" "$out" "$src"
