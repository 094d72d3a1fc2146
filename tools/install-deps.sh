#!/usr/bin/env bash
# Installs the Debian packages cubemono needs (Debian 12, run as root). Idempotent: only missing
# packages are installed, so a second run does nothing and needs no network.
#   --quick   what the quick start's first command builds and runs: the libraries, verify-branching
#             and the Python module (tools/quickstart.sh)
#   (none)    that and what the test suite needs: Catch2, pdflatex for the LaTeX tables, SciPy,
#             pytest and matplotlib for the Python tests and the figures, SLEPc/PETSc for complex
#             scalars with MUMPS and Open MPI for spectrum --backend slepc (tools/test.sh)
#   --builds  that and clang with its sanitizer and libFuzzer runtimes (tools/test-builds.sh)
#   --bench   that and the peers: SciPy on OpenBLAS, Antic and Calcium (bench_number_field), SLEPc and
#             PETSc's Python bindings for complex scalars (bench/run_slepc_bench.sh);
#             none of these is needed by the tests
set -euo pipefail

quick=(
  build-essential cmake ninja-build pkg-config
  libgmp-dev libmpfr-dev libeigen3-dev nlohmann-json3-dev libcli11-dev libflint-dev libflint-arb-dev
  pybind11-dev python3-dev python3-numpy
)
suite=(catch2 texlive-latex-base texlive-latex-recommended python3-pybind11 python3-scipy python3-pytest python3-matplotlib
       libslepc-complex3.18-dev libpetsc-complex3.18-dev libmumps-dev openmpi-bin)
builds=(clang libclang-rt-14-dev)

case "${1:-}" in
  --quick) packages=("${quick[@]}") ;;
  "") packages=("${quick[@]}" "${suite[@]}") ;;
  --builds) packages=("${quick[@]}" "${suite[@]}" "${builds[@]}") ;;
  --bench) packages=("${quick[@]}" "${suite[@]}" "${builds[@]}" libopenblas0-pthread libantic-dev libcalcium-dev python3-slepc4py-complex python3-petsc4py-complex) ;;
  *) echo "install-deps: unknown option '$1' (--quick, --builds or --bench)" >&2; exit 2 ;;
esac

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if [ "${#missing[@]}" -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages already installed" >&2
  exit 0
fi

if [ "$(id -u)" -ne 0 ]; then
  echo "install-deps: missing packages (${missing[*]}); run this script as root" >&2
  exit 2
fi

start=$(date +%s)
echo "install-deps: installing ${missing[*]}" >&2
export DEBIAN_FRONTEND=noninteractive
apt-get update -qq
apt-get install -y -qq --no-install-recommends "${missing[@]}" >&2
echo "install-deps: installed in $(( $(date +%s) - start )) s" >&2
