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
# Everything installed lies under the prefix (GNUInstallDirs seen by every folder), and a staged
# install (DESTDIR) writes under DESTDIR/prefix only.
outside=$(sed -n 's/^-- \(Installing\|Up-to-date\): //p' "$work/install.log" | grep -v "^$work/prefix/" || true)
if [ -n "$outside" ]; then echo "installed outside the prefix:"; echo "$outside"; exit 1; fi
DESTDIR="$work/stage" cmake --install "$build" --prefix /opt/cubemono > "$work/stage.log"
outside=$(sed -n 's/^-- \(Installing\|Up-to-date\): //p' "$work/stage.log" | grep -v "^$work/stage/opt/cubemono/" || true)
if [ -n "$outside" ]; then echo "DESTDIR install wrote outside DESTDIR/prefix:"; echo "$outside"; exit 1; fi
test -f "$work/stage/opt/cubemono/share/cubemono/plot_figures.py"
# The installed executable finds the installed plotting script, not the source tree's.
test -x "$work/prefix/bin/cubemono"
# The consumer is compiled the way cubemono was (same compiler and flags: a sanitized or portable
# build links only with code built alike).
cached() { sed -n "s/^$1:[A-Z]*=//p" "$build/CMakeCache.txt"; }
# build_and_run SOURCE_DIR NAME: configure, build and run the consumer project NAME.
build_and_run() {
  cmake -S "$1" -B "$work/$2" -DCMAKE_PREFIX_PATH="$work/prefix" \
    -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER="$(cached CMAKE_CXX_COMPILER)" \
    -DCMAKE_CXX_FLAGS="$(cached CMAKE_CXX_FLAGS)" -DCMAKE_EXE_LINKER_FLAGS="$(cached CMAKE_EXE_LINKER_FLAGS)" \
    > "$work/$2_configure.log" || { cat "$work/$2_configure.log"; exit 1; }
  cmake --build "$work/$2" -j2 > "$work/$2_build.log" || { cat "$work/$2_build.log"; exit 1; }
  "$work/$2/$2"
}
build_and_run "$source/examples/oracle_consumer" oracle_consumer
# Single modules through COMPONENTS, linked without the umbrella target: the ABI flags come with them.
build_and_run "$source/tests/package/abi_consumer" abi_consumer
# A QUIET find fails cleanly: an unknown component, and a dependency pkg-config cannot find.
quiet() { cmake -S "$source/tests/package/quiet_consumer" -B "$work/quiet_$1" -DCMAKE_PREFIX_PATH="$work/prefix" "${@:2}" 2>&1; }
out=$(quiet component -DWANTED=no_such_module) || { echo "$out"; exit 1; }
echo "$out" | grep -Eq "cubemono_FOUND=(0|FALSE)" || { echo "an unknown component was found: $out"; exit 1; }
out=$(quiet found -DWANTED=spectrum) || { echo "$out"; exit 1; }
echo "$out" | grep -Eq "cubemono_FOUND=(1|TRUE)" || { echo "COMPONENTS spectrum not found: $out"; exit 1; }
mkdir -p "$work/no_pc"
out=$(PKG_CONFIG_LIBDIR="$work/no_pc" PKG_CONFIG_PATH= quiet nopc -DWANTED=spectrum) || { echo "$out"; exit 1; }
echo "$out" | grep -Eq "cubemono_FOUND=(0|FALSE)" || { echo "a missing gmpxx did not make the package not found: $out"; exit 1; }
# The installed tree has the headers, the libraries, the package files and not the internal headers.
test -f "$work/prefix/include/cubemono/analysis/oracle.h"
test -f "$work/prefix/lib/cmake/cubemono/cubemonoConfigVersion.cmake"
test ! -e "$work/prefix/include/cubemono/numeric/shift_invert.h"
ls "$work/prefix/lib/"*.a > /dev/null
