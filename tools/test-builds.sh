#!/usr/bin/env bash
# The other builds users make, each running the whole test suite (CI runs this after tools/test.sh):
#   sanitize  g++ with AddressSanitizer and UndefinedBehaviorSanitizer (any report fails the run),
#             without the Python module (a sanitized library cannot be loaded into a plain python3);
#   clang     clang++ and a portable build (CUBEMONO_NATIVE=OFF): installed libraries and the Python
#             module as a distribution would build them.
#   fuzz      clang++ with libFuzzer, AddressSanitizer and UndefinedBehaviorSanitizer: the harnesses of
#             tests/fuzz (certificate reader; eigenvalue and claims readers; the command line), each
#             run for $CUBEMONO_FUZZ_SECONDS (default 60) from the corpus in tests/fuzz/corpus/.
#             Any crash, sanitizer report, leak or input slower than 10 s fails the run.
# Usage: bash tools/test-builds.sh [sanitize|clang|fuzz]...   (default: sanitize clang). Build trees in
# build/<name>/.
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
    fuzz)
      flags="-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer"
      config=(-DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_CXX_FLAGS="$flags"
              -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" -DCUBEMONO_NATIVE=OFF -DCUBEMONO_BUILD_FUZZ=ON
              -DCUBEMONO_BUILD_TESTS=OFF -DCUBEMONO_BUILD_PYTHON=OFF -DCUBEMONO_BUILD_BENCH=OFF) ;;
    *) echo "test-builds: unknown build '$name' (sanitize, clang or fuzz)" >&2; exit 2 ;;
  esac
  start=$(date +%s)
  echo "test-builds: $name: configuring and building in $dir" >&2
  cmake -S . -B "$dir" "${config[@]}" > "$dir.configure.log" 2>&1 || { cat "$dir.configure.log" >&2; exit 1; }
  if [ "$name" = fuzz ]; then
    targets=(fuzz_certificate fuzz_readers fuzz_options)
    cmake --build "$dir" -j"$jobs" --target "${targets[@]}" > "$dir.build.log" 2>&1 || { tail -50 "$dir.build.log" >&2; exit 1; }
    seconds=${CUBEMONO_FUZZ_SECONDS:-60}
    for t in "${targets[@]}"; do
      corpus=tests/fuzz/corpus/${t#fuzz_}
      scratch=$dir/corpus_${t#fuzz_}
      rm -rf "$scratch" && mkdir -p "$scratch"
      # New inputs go to the scratch folder; the committed corpus is only read.
      ASAN_OPTIONS=detect_leaks=1 "$dir/bin/$t" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=4096 \
        -print_final_stats=1 -artifact_prefix="$dir/$t-" "$scratch" "$corpus" > "$dir/$t.log" 2>&1 ||
        { tail -40 "$dir/$t.log" >&2; echo "test-builds: fuzz: $t failed (input saved as $dir/$t-*)" >&2; exit 1; }
      echo "test-builds: fuzz: $t: $(grep -E '^stat::number_of_executed_units' "$dir/$t.log" | awk '{print $2}') runs in $seconds s," \
           "$(grep -oE 'cov: [0-9]+' "$dir/$t.log" | tail -1) edges, corpus $(ls "$scratch" | wc -l) new inputs" >&2
    done
  else
    cmake --build "$dir" -j"$jobs" > "$dir.build.log" 2>&1 || { tail -50 "$dir.build.log" >&2; exit 1; }
    (cd "$dir" && ctest --output-on-failure -j"$jobs" -E "continuum table")
  fi
  echo "test-builds: $name: passed in $(( $(date +%s) - start )) s" >&2
done
