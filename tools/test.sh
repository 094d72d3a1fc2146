#!/usr/bin/env bash
# Quick start, step 2: the whole test suite. Installs what is missing and builds first, so it
# passes on a fresh clone of a fresh Debian 12 machine (this is what .ci/run calls).
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/install-deps.sh
bash tools/build.sh
cd build
ctest --output-on-failure -j"$(nproc 2>/dev/null || echo 2)" "$@"
