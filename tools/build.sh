#!/usr/bin/env bash
# Configures (once) and builds cubemono into build/; executables land in build/bin/.
set -euo pipefail
cd "$(dirname "$0")/.."
jobs=$(nproc 2>/dev/null || echo 2)
if [ ! -f build/CMakeCache.txt ]; then
  cmake -S . -B build -DCMAKE_BUILD_TYPE=Release > build.configure.log 2>&1 || { cat build.configure.log >&2; exit 1; }
  mv build.configure.log build/configure.log
fi
cmake --build build -j"$jobs"
