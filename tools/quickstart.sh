#!/usr/bin/env bash
# Quick start, step 1: install what is missing for the main job and the Python module (Debian 12,
# as root), build only those into build/ (verify-branching in build/bin/, the module in
# build/python/), and run the main job, verify-branching --Mmax 30. Step 2, tools/test.sh, installs
# and builds the rest and runs the test suite.
set -euo pipefail
cd "$(dirname "$0")/.."
start=$(date +%s)
bash tools/install-deps.sh --quick
bash tools/build.sh --quick
build/bin/verify-branching --Mmax 30
echo "quickstart: done in $(( $(date +%s) - start )) s" >&2
