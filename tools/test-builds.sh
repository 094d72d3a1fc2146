#!/usr/bin/env bash
# The other builds users make, each running the whole test suite (CI runs this after tools/test.sh):
#   sanitize  g++ with AddressSanitizer and UndefinedBehaviorSanitizer (any report fails the run),
#             without the Python module (a sanitized library cannot be loaded into a plain python3);
#   clang     clang++ and a portable build (CUBEMONO_NATIVE=OFF): installed libraries and the Python
#             module as a distribution would build them.
# Usage: bash tools/test-builds.sh [sanitize|clang]...   (default: both). Build trees in build/<name>/.
# The regeneration of tables/continuum_lll.* is left to the default build: the committed table is
# that build's output, and its last printed digits (two-digit error bars of extrapolated values)
# may round differently under other compilers and vector units.
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/install-deps.sh
jobs=$(nproc 2>/dev/null || echo 2)
builds=("$@")
[ ${#builds[@]} -eq 0 ] && builds=(sanitize clang)

for name in "${builds[@]}"; do
  dir=build/$name
  case $name in
    sanitize)
      flags="-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer"
      config=(-DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS="$flags" -DCMAKE_EXE_LINKER_FLAGS="$flags"
              -DCUBEMONO_BUILD_PYTHON=OFF -DCUBEMONO_BUILD_BENCH=OFF)
      export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 ;;
    clang)
      config=(-DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER=clang++ -DCUBEMONO_NATIVE=OFF -DCUBEMONO_BUILD_BENCH=OFF) ;;
    *) echo "test-builds: unknown build '$name' (sanitize or clang)" >&2; exit 2 ;;
  esac
  start=$(date +%s)
  echo "test-builds: $name: configuring and building in $dir" >&2
  cmake -S . -B "$dir" "${config[@]}" > "$dir.configure.log" 2>&1 || { cat "$dir.configure.log" >&2; exit 1; }
  cmake --build "$dir" -j"$jobs" > "$dir.build.log" 2>&1 || { tail -50 "$dir.build.log" >&2; exit 1; }
  (cd "$dir" && ctest --output-on-failure -j"$jobs" -E "continuum table")
  echo "test-builds: $name: passed in $(( $(date +%s) - start )) s" >&2
done
