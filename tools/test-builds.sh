#!/usr/bin/env bash
# The other builds users make, each running the test suite (CI runs this after tools/test.sh):
#   clang     clang++ and a portable build (CUBEMONO_NATIVE=OFF) at -O2: installed libraries and the
#             Python module as a distribution would build them (Debian's packages are built at -O2). Its suite is what the sanitizer build (also
#             clang++, also portable) leaves out: the long studies ($long_studies below), among them
#             the continuum table's regeneration, so that the committed floating-point files are
#             checked against a second compiler and vector unit (the portability check:
#             tests/numdiff.h), and the package and Python tests; so every test runs once under
#             g++ (the default build) and once under clang++. Left out in both: the certificate
#             mutation tests (label mutation: thousands of runs of the exact checker, no floating
#             point in what they decide; the default build runs them, about 70 s of CI's wall time).
#             It builds only the test executables that hold its tests, as the default build's
#             listing in build/ names them (all of them without one), and fails if it then selects
#             fewer tests than that listing.
#   sanitize  clang++ with AddressSanitizer and UndefinedBehaviorSanitizer (any report fails the run),
#             at -O1 (the sanitizers' recommended level), and libFuzzer's coverage instrumentation:
#             the suite, then the fuzz harnesses of tests/fuzz (certificate reader; eigenvalue and
#             claims readers; the command line), all three at once for $CUBEMONO_FUZZ_SECONDS (default 60)
#             from the corpus in tests/fuzz/corpus/ (any crash, sanitizer report, leak or input slower
#             than 10 s fails the run). One build for both: an instrumented build of the whole
#             project is the largest part of CI's time, and clang's is twice as fast to build as
#             g++'s. Left out there: the Python module (a sanitized library cannot be loaded into a
#             plain python3), the benchmarks, the package test (the clang build's), the continuum
#             table's regeneration and the twelve continuum ladders (25 and 10 s natively, minutes
#             under the sanitizers; the default and clang builds run them), the two runs of the whole M = 0..30 proof (`verify-branching
#             --Mmax 30` and the re-proof of all 31 committed certificates: 20-40 s natively, three
#             minutes each under the sanitizers; the same code runs there at M <= 6 in "a fresh
#             generation agrees"), the numerical studies that repeat at large size code the suite runs
#             small there too (the Sylvester restart over 12 seeds, the README's samples, Table III's
#             regeneration, the two continuum extrapolations, M = 4 at N_d = 160: 475 s of test time
#             under the sanitizers, 20 s natively), the command-line kill-at-every-step test (about
#             150 runs of cubemono, 180 s under the sanitizers; the library's own kill-at-every-step
#             tests run there), the surfaces' two sector tests (dense checks of every sector and a full
#             matrix solved beside the sectors, six surfaces and M: 220 s under the sanitizers; the
#             tetrahedron's sector solve of "exactly degenerate manifolds by sectors" runs there), the
#             Weyl-law count on the three solids and the corner octets of M = 24 (full solves of 110
#             states, and a cube and a torus at M = 24: 120 s under the sanitizers, 13 s natively; the
#             same solvers and figure studies run there on smaller cases), the
#             three surfaces' whole --Mmax 30 proofs (8-11 s each natively; their --Mmax 6 runs there) and the
#             certificate mutation tests (thousands of checker runs,
#             each 10-40 times slower under the sanitizers; the default build runs them,
#             and fuzz_certificate feeds the same checker hostile files under the sanitizers).
#   fuzz      the sanitize build's fuzz harnesses alone (builds them if needed).
# Usage: bash tools/test-builds.sh [clang|sanitize|fuzz]...   (default: clang sanitize). Build trees
# in build/<name>/ (fuzz uses build/sanitize/). CUBEMONO_WERROR=ON turns compiler warnings into
# errors; a build that prints a warning fails in any case. Each build prints its times.
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/install-deps.sh --builds
jobs=$(nproc 2>/dev/null || echo 2)
command -v ninja > /dev/null && export CMAKE_GENERATOR="${CMAKE_GENERATOR:-Ninja}"  # as tools/build.sh
builds=("$@")
[ ${#builds[@]} -eq 0 ] && builds=(clang sanitize)
werror=(-DCUBEMONO_WERROR="${CUBEMONO_WERROR:-OFF}")
harnesses=(fuzz_certificate fuzz_readers fuzz_options)  # tests/fuzz/

# The three harnesses run at the same time (each is single-threaded; the machine has two cores or
# more), each for $CUBEMONO_FUZZ_SECONDS of wall time.
fuzz() {
  local dir=$1 seconds=${CUBEMONO_FUZZ_SECONDS:-60} t start failed=0
  local -A pid
  start=$(date +%s)
  for t in "${harnesses[@]}"; do
    rm -rf "$dir/corpus_${t#fuzz_}" && mkdir -p "$dir/corpus_${t#fuzz_}"
    # New inputs go to the scratch folder; the committed corpus is only read.
    ASAN_OPTIONS=detect_leaks=1 "$dir/bin/$t" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=4096 \
      -print_final_stats=1 -artifact_prefix="$dir/$t-" "$dir/corpus_${t#fuzz_}" "tests/fuzz/corpus/${t#fuzz_}" > "$dir/$t.log" 2>&1 &
    pid[$t]=$!
  done
  for t in "${harnesses[@]}"; do
    if ! wait "${pid[$t]}"; then
      tail -40 "$dir/$t.log" >&2
      echo "test-builds: fuzz: $t failed (input saved as $dir/$t-*)" >&2
      failed=1
      continue
    fi
    echo "test-builds: fuzz: $t: $(grep -E '^stat::number_of_executed_units' "$dir/$t.log" | awk '{print $2}') runs in $seconds s," \
         "$(grep -oE 'cov: [0-9]+' "$dir/$t.log" | tail -1) edges, corpus $(ls "$dir/corpus_${t#fuzz_}" | wc -l) new inputs" >&2
  done
  [ "$failed" = 0 ] || exit 1
  echo "test-builds: fuzz: fuzzed in $(( $(date +%s) - start )) s" >&2
}

# The test executables (test_<module>) holding the tests that ctest's arguments select in build
# tree $1, as a CMake list; empty when that tree lists none (not configured with tests, or not built:
# Catch lists a file's tests when it builds the file).
suite_executables() {
  local tree=$1
  shift
  [ -f "$tree/CTestTestfile.cmake" ] || return 0
  (cd "$tree" && ctest --show-only=json-v1 "$@") | python3 -c '
import json, os, sys
commands = [t.get("command") or [""] for t in json.load(sys.stdin).get("tests", [])]
print(";".join(sorted({os.path.basename(c[0]) for c in commands if os.path.basename(c[0]).startswith("test_")})))'
}
# The number of tests that ctest's arguments select in build tree $1.
selected_tests() {
  local tree=$1
  shift
  (cd "$tree" && ctest -N "$@") | sed -n 's/^Total Tests: //p'
}

# The suite's long studies, which the sanitizer build leaves out (above) and the clang build runs.
long_studies="continuum table|twelve ladders|verify-branching --Mmax 30 prints|every committed lowest-Landau-level|deflated restart|every sample output in the README|make-tables and make-certificates regenerate|extrapolates to 2 pi|extrapolate to one level|N_d = 160|killed at every step of its write|Table III analogues|converge to the closed form at order|continuum on the surfaces|continuum --surface|in-gap octet is the m = -1|six in-gap states are|is the full matrix.s, manifold by manifold|surface irrep rows are one row|--Mmax 30 proves every level on all three|the vertex rotation's eigenspaces|one zero mode and the Weyl law|the corner octets: the paper's in-gap corner state"

for name in "${builds[@]}"; do
  dir=build/$name
  exclude=()
  targets=()
  wanted=""
  case $name in
    sanitize|fuzz)
      dir=build/sanitize
      flags="-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer"
      config=(-DCMAKE_BUILD_TYPE=RelWithDebInfo "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -g1 -DNDEBUG" -DCMAKE_CXX_COMPILER=clang++
              -DCMAKE_CXX_FLAGS="$flags -fsanitize=fuzzer-no-link" -DCMAKE_EXE_LINKER_FLAGS="$flags"
              -DCUBEMONO_NATIVE=OFF -DCUBEMONO_BUILD_FUZZ=ON -DCUBEMONO_BUILD_PYTHON=OFF -DCUBEMONO_BUILD_BENCH=OFF
              -DCUBEMONO_SLEPC=OFF)  # Open MPI's allocations at start-up are reported as leaks; the other builds test the backend
      exclude=(-E "$long_studies" -LE "mutation|package")
      [ "$name" = fuzz ] && targets=(--target "${harnesses[@]}")
      export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 ;;
    clang)
      config=(-DCMAKE_BUILD_TYPE=Release "-DCMAKE_CXX_FLAGS_RELEASE=-O2 -DNDEBUG" -DCMAKE_CXX_COMPILER=clang++ -DCUBEMONO_NATIVE=OFF -DCUBEMONO_BUILD_BENCH=OFF)
      # The tests the sanitizer build leaves out, the package and the Python module: every other
      # test runs under clang there (non-native too), so that each runs once under each compiler.
      exclude=(-R "$long_studies|^package:|^python:" -LE mutation)
      # Only the test executables that hold those tests, as the default build's listing names them
      # (build/, which .ci/run builds and tests first): 8 of 34 today, which took this build from
      # 391 to 339 s in a fresh clone. Without a default build, all of them.
      wanted=$(suite_executables build "${exclude[@]}")
      config+=("-DCUBEMONO_TEST_TARGETS=$wanted") ;;
    *) echo "test-builds: unknown build '$name' (clang, sanitize or fuzz)" >&2; exit 2 ;;
  esac
  start=$(date +%s)
  echo "test-builds: $name: configuring and building in $dir" >&2
  mkdir -p "$dir"
  cmake -S . -B "$dir" "${config[@]}" "${werror[@]}" > "$dir.configure.log" 2>&1 || { cat "$dir.configure.log" >&2; exit 1; }
  cmake --build "$dir" -j"$jobs" "${targets[@]}" > "$dir.build.log" 2>&1 || { tail -50 "$dir.build.log" >&2; exit 1; }
  built=$(date +%s)
  echo "test-builds: $name: built in $(( built - start )) s" >&2
  if grep -q "warning:" "$dir.build.log"; then
    grep "warning:" "$dir.build.log" | head -20 >&2
    echo "test-builds: $name: the build printed warnings" >&2
    exit 1
  fi
  if [ -n "$wanted" ]; then
    # The executables left out must not hold a selected test: the same selection here as there.
    here=$(selected_tests "$dir" "${exclude[@]}") there=$(selected_tests build "${exclude[@]}")
    if [ "$here" != "$there" ]; then
      echo "test-builds: $name: $here tests selected here, $there in the default build (built: $wanted)" >&2
      exit 1
    fi
  fi
  if [ "$name" != fuzz ]; then
    (cd "$dir" && ctest --output-on-failure -j"$jobs" "${exclude[@]}")
    echo "test-builds: $name: suite ran in $(( $(date +%s) - built )) s" >&2
  fi
  [ "$name" != clang ] && fuzz "$dir"
  echo "test-builds: $name: passed in $(( $(date +%s) - start )) s" >&2
done
