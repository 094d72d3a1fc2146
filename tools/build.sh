#!/usr/bin/env bash
# Configures and builds cubemono into build/; executables land in build/bin/.
#   bash tools/build.sh                  everything: libraries, tools, Python module, tests, benchmarks
#   bash tools/build.sh --quick          only what the quick start needs: verify-branching and the
#                                        Python module, with the libraries they use
# CUBEMONO_WERROR=ON turns compiler warnings into errors (.ci/run sets it).
set -euo pipefail
cd "$(dirname "$0")/.."
jobs=$(nproc 2>/dev/null || echo 2)
# Ninja for a new build tree (an existing one keeps its generator): it compiles a target's files
# while the libraries they link are still being built, where Make waits for each target in turn,
# which leaves a core idle behind every unity batch (CMakeLists.txt, CUBEMONO_UNITY_BUILD).
command -v ninja > /dev/null && export CMAKE_GENERATOR="${CMAKE_GENERATOR:-Ninja}"
start=$(date +%s)
if [ "${1:-}" = "--quick" ]; then
  # Without the tests and benchmarks: Catch2 need not be installed yet (install-deps.sh --quick).
  config=(-DCUBEMONO_BUILD_TESTS=OFF -DCUBEMONO_BUILD_BENCH=OFF)
  targets=(--target verify-branching cubemono_python)
else
  config=(-DCUBEMONO_BUILD_TESTS=ON -DCUBEMONO_BUILD_BENCH=ON)
  targets=()
fi
mkdir -p build
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DCUBEMONO_WERROR="${CUBEMONO_WERROR:-OFF}" "${config[@]}" \
  > build/configure.log 2>&1 || { cat build/configure.log >&2; exit 1; }
cmake --build build -j"$jobs" "${targets[@]}"
echo "build: built in $(( $(date +%s) - start )) s" >&2
