#!/usr/bin/env bash
# Quick start, step 1: install what is missing (Debian 12, as root), build into build/, and run
# the main job, verify-branching --Mmax 30.
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/install-deps.sh
bash tools/build.sh
build/bin/verify-branching --Mmax 30
