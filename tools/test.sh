#!/usr/bin/env bash
# Quick start, step 2: the whole test suite. Installs what is missing and builds first, so it
# passes on a fresh clone of a fresh Debian 12 machine (this is what .ci/run calls). Arguments go
# to ctest (e.g. -R continuum, or -L figures).
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/install-deps.sh
bash tools/build.sh
cd build
start=$(date +%s)
ctest --output-on-failure -j"$(nproc 2>/dev/null || echo 2)" "$@"
echo "test: the suite ran in $(( $(date +%s) - start )) s" >&2
