#!/usr/bin/env bash
# Spectrum benchmark against SLEPc (and SciPy), side by side in one run, as a user runs each:
# the whole `cubemono spectrum --M 4 --Nd N --manifolds 5` process (H, the operators, the irrep
# rows, the solve, the multiplets and their labels) against the lowest 10 eigenpairs by SLEPc's
# Krylov-Schur with shift-and-invert and by SciPy's eigsh in shift-invert mode, both on the matrix
# cubemono exports (read before their clocks start; the factorization is timed).
# SLEPc is tried with every direct solver Debian's complex PETSc offers (MUMPS and SuperLU_dist
# LU with their orderings, on one rank and on two; PETSc's own LU with its orderings; CHOLMOD's
# Cholesky) at the smallest size, and the fastest of each family goes on to the larger ones; the
# best of each size is the one compared.
# Then cubemono and that best set-up run again, taking turns, until each has run
# $CUBEMONO_BENCH_REPEATS times (default 3); the ratio is of the fastest run of each, and the slowest
# is printed beside it: on a shared machine one run of each side can be up to 2x off, and the
# fastest of several is the closest to what the code costs (noise only ever adds time).
# Prints times, peak resident memory and the ratios; growth exponents over the range at the end.
# Usage: bash bench/run_slepc_bench.sh [N_d ...]   (default 80 160 240 320 480; after tools/build.sh)
#   CUBEMONO_BENCH_SCIPY_MAX  the largest N_d SciPy runs at (default 240: it takes minutes beyond)
#   CUBEMONO_BENCH_REPEATS    the runs of cubemono and of the best SLEPc per size (default 3)
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/install-deps.sh --bench
bin=build/bin
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
sizes=("$@")
[ "${#sizes[@]}" -gt 0 ] || sizes=(80 160 240 320 480)
scipy_max=${CUBEMONO_BENCH_SCIPY_MAX:-240}
repeats=${CUBEMONO_BENCH_REPEATS:-3}
[[ "$repeats" =~ ^[1-9][0-9]*$ ]] || { echo "run_slepc_bench: CUBEMONO_BENCH_REPEATS must be a positive integer, not '$repeats'" >&2; exit 2; }
# NumPy/OpenBLAS at their best: without the core-type override this machine sets for old OpenBLAS.
py() { env -u OPENBLAS_CORETYPE -u OPENBLAS_L2_SIZE /usr/bin/python3 "$@"; }
time_of() { sed -n 's/.*time_s \([0-9.]*\).*/\1/p' | tail -1; }
# Wall time and peak RSS (MB) of a whole command: "seconds megabytes".
measure() {
  /usr/bin/time -f "%e %M" -o "$work/time" "$@" > "$work/out" 2> "$work/err" || { cat "$work/err" >&2; return 1; }
  awk '{ printf "%.3f %.0f", $1, $2 / 1024 }' "$work/time"
}
# "np2 ...": under `mpirun -n 2` (MUMPS and SuperLU_dist are distributed; one rank per core).
candidates=("mumps 0" "mumps 2" "mumps 3" "mumps 5" "mumps 7" "superlu_dist MMD_AT_PLUS_A" "superlu_dist METIS_AT_PLUS_A"
            "petsc nd" "petsc amd" "petsc qmd" "cholmod" "np2 mumps 7" "np2 superlu_dist METIS_AT_PLUS_A")
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1  # containers run as root
slepc() {
  if [ "$1" = np2 ]; then shift; env -u OPENBLAS_CORETYPE -u OPENBLAS_L2_SIZE mpirun -n 2 --oversubscribe /usr/bin/python3 bench/peer_slepc.py "$@"
  else py bench/peer_slepc.py "$@"; fi
}
# One SLEPc set-up ("mumps 7", "np2 superlu_dist ...") on N_d = $1's exported matrix: its last line.
slepc_setup() {
  local nd=$1
  # shellcheck disable=SC2086
  set -- $2
  if [ "$1" = np2 ]; then shift; set -- np2 "$work/nd$nd" 10 "$@"; else set -- "$work/nd$nd" 10 "$@"; fi
  slepc "$@" 2> "$work/err" | tail -1
}
fastest() { printf '%s\n' "$@" | sort -g | head -1; }
slowest() { printf '%s\n' "$@" | sort -g | tail -1; }
times=()
echo "machine: $(nproc) cores, $(awk '/MemTotal/ { printf "%.0f GB", $2 / 1048576 }' /proc/meminfo); cubemono $($bin/cubemono --version 2>&1 | head -1)"
summary=""
for nd in "${sizes[@]}"; do
  $bin/cubemono lattice --Nd "$nd" --M 4 --export "$work/nd$nd" > /dev/null
  sites=$(awk -F, 'END { print NR - 1 }' "$work/nd$nd/sites.csv")
  echo "== N_d = $nd ($sites sites), M = 4: cubemono's five manifolds (12 states) vs the lowest 10"
  read -r c cm <<< "$(measure $bin/cubemono spectrum --M 4 --Nd "$nd" --manifolds 5)"
  if [ -z "$c" ]; then echo "run_slepc_bench: cubemono spectrum failed at N_d = $nd" >&2; exit 1; fi
  echo "cubemono spectrum (whole process): time_s $c peak_rss_mb $cm"
  best="" best_t=""
  for cand in "${candidates[@]}"; do
    if ! line=$(slepc_setup "$nd" "$cand"); then
      echo "slepc $cand: failed ($(tail -1 "$work/err"))"; continue
    fi
    t=$(echo "$line" | time_of)
    echo "slepc $cand: $line"
    if [ -z "$best_t" ] || awk -v a="$t" -v b="$best_t" 'BEGIN { exit !(a < b) }'; then best="$cand" best_t="$t"; fi
    times+=("$t $cand")
  done
  if [ -z "$best_t" ]; then echo "run_slepc_bench: every SLEPc set-up failed at N_d = $nd" >&2; exit 1; fi
  # The repeats, taking turns so that both sides see the same spells of a busy machine.
  c_runs=("$c") s_runs=("$best_t")
  for (( i = 1; i < repeats; ++i )); do
    read -r t m <<< "$(measure $bin/cubemono spectrum --M 4 --Nd "$nd" --manifolds 5)"
    [ -n "$t" ] || { echo "run_slepc_bench: cubemono spectrum failed at N_d = $nd" >&2; exit 1; }
    c_runs+=("$t")
    line=$(slepc_setup "$nd" "$best") || { echo "run_slepc_bench: slepc $best failed on a repeat at N_d = $nd" >&2; exit 1; }
    s_runs+=("$(echo "$line" | time_of)")
  done
  c=$(fastest "${c_runs[@]}") best_t=$(fastest "${s_runs[@]}")
  echo "fastest of $repeats: cubemono $c s (slowest $(slowest "${c_runs[@]}") s), slepc $best $best_t s (slowest $(slowest "${s_runs[@]}") s)"
  # After the first size, the fastest set-up of each solver family (MUMPS, SuperLU_dist, PETSc's
  # LU, CHOLMOD; on one rank or two) goes on: each is minutes at the largest sizes.
  if [ "$nd" = "${sizes[0]}" ]; then
    mapfile -t candidates < <(printf '%s\n' "${times[@]}" | sort -g | cut -d' ' -f2- |
                              awk '{ f = ($1 == "np2") ? $2 : $1 } !seen[f]++')
    echo "(the fastest set-up of each family goes on: $(printf '[%s] ' "${candidates[@]}"))"
  fi
  times=()
  s="-"
  if [ "$nd" -le "$scipy_max" ]; then s=$(py bench/peer_scipy.py lowest10 "$work/nd$nd" | time_of); echo "scipy eigsh shift-invert: time_s $s"; fi
  r=$(awk -v a="$best_t" -v b="$c" 'BEGIN { printf "%.1f", a / b }')
  echo "ratio SLEPc ($best) / cubemono at N_d = $nd, fastest of $repeats each: $best_t / $c = ${r}x"
  summary="$summary$nd $sites $c $best_t $s $r $best\n"
done
echo "== summary (cubemono and SLEPc: the fastest of $repeats runs): N_d sites cubemono_s slepc_best_s scipy_s slepc/cubemono best_slepc"
printf "$summary"
# Growth: t ~ n^p between the smallest and the largest size.
printf "$summary" | awk 'NR == 1 { n0 = $2; c0 = $3; s0 = $4 } { n1 = $2; c1 = $3; s1 = $4 }
  END { if (NR > 1) printf "growth over the range: cubemono n^%.2f, SLEPc n^%.2f\n", log(c1 / c0) / log(n1 / n0), log(s1 / s0) / log(n1 / n0) }'
