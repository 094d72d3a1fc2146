#!/usr/bin/env bash
# The package test: install this build into a temporary prefix, then configure, build and run
# examples/oracle_consumer against it through find_package(cubemono), as another project would.
#   consumer.sh BUILD_DIR SOURCE_DIR
set -euo pipefail
build=$1
source=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cmake --install "$build" --prefix "$work/prefix" > "$work/install.log"
# The consumer is compiled the way cubemono was (same compiler and flags: a sanitized or portable
# build links only with code built alike).
cached() { sed -n "s/^$1:[A-Z]*=//p" "$build/CMakeCache.txt"; }
cmake -S "$source/examples/oracle_consumer" -B "$work/consumer" -DCMAKE_PREFIX_PATH="$work/prefix" \
  -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER="$(cached CMAKE_CXX_COMPILER)" \
  -DCMAKE_CXX_FLAGS="$(cached CMAKE_CXX_FLAGS)" -DCMAKE_EXE_LINKER_FLAGS="$(cached CMAKE_EXE_LINKER_FLAGS)" \
  > "$work/configure.log" || { cat "$work/configure.log"; exit 1; }
cmake --build "$work/consumer" -j2 > "$work/build.log" || { cat "$work/build.log"; exit 1; }
"$work/consumer/oracle_consumer"
# The installed tree has the headers, the libraries, the package files and not the internal headers.
test -f "$work/prefix/include/cubemono/analysis/oracle.h"
test -f "$work/prefix/lib/cmake/cubemono/cubemonoConfigVersion.cmake"
test ! -e "$work/prefix/include/cubemono/numeric/shift_invert.h"
ls "$work/prefix/lib/"*.a > /dev/null
