#!/usr/bin/env bash
# Spectrum benchmark, cubemono against SciPy's eigsh in shift-invert mode, side by side in one run.
# Installs the peer's Debian packages (python3-scipy on OpenBLAS) if missing, exports the matrices
# with cubemono (not timed), runs both pipelines and prints the times, the ratios and peak memory.
# Usage: bash bench/run_spectrum_bench.sh   (from the top of the repository, after tools/build.sh)
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/install-deps.sh --bench
bin=build/bin
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# The paper's Table III: N_d = 18, M = 0..9; the states that cover ten manifolds, from cubemono.
ks=""
for M in $(seq 0 9); do
  $bin/cubemono lattice --Nd 18 --M "$M" --export "$work/t3/M$M" > /dev/null
  k=$($bin/cubemono spectrum --Nd 18 --M "$M" --manifolds 10 --format csv | awk -F, 'NR > 1 { s += $3 } END { print s }')
  ks="$ks${ks:+,}$k"
done
$bin/cubemono character-table --group 2O --format json > "$work/t3/chartable_2O.json"
$bin/cubemono lattice --Nd 80 --M 4 --export "$work/nd80" > /dev/null

# NumPy/OpenBLAS at its best: without the core-type override this machine sets for old OpenBLAS.
peer() { env -u OPENBLAS_CORETYPE -u OPENBLAS_L2_SIZE /usr/bin/python3 bench/peer_scipy.py "$@"; }
time_of() { sed -n 's/.*time_s \([0-9.]*\).*/\1/p'; }

echo "== Table III pipeline (N_d = 18, M = 0..9, ten manifolds each: build, solve, label); states $ks"
c=$($bin/bench_spectrum table3); echo "$c"
c1=$($bin/bench_spectrum table3 --threads 1); echo "$c1"
p=$(peer table3 "$work/t3" "$ks"); echo "$p"
ratio() { awk -v a="$1" -v b="$2" 'BEGIN { printf "%.3f / %.3f = %.1fx", a, b, a / b }'; }
echo "ratio scipy/cubemono: $(ratio "$(echo "$p" | time_of | tail -1)" "$(echo "$c" | time_of)") (cubemono on one core: $(ratio "$(echo "$p" | time_of | tail -1)" "$(echo "$c1" | time_of)"))"

echo "== N_d = 80, M = 4, lowest 10 eigenpairs"
c=$($bin/bench_spectrum nd80); echo "$c"
c1=$($bin/bench_spectrum nd80 --threads 1); echo "$c1" | tail -1
p=$(peer nd80 "$work/nd80"); echo "$p"
echo "ratio scipy/cubemono: $(ratio "$(echo "$p" | time_of | tail -1)" "$(echo "$c" | time_of)") (cubemono on one core: $(ratio "$(echo "$p" | time_of | tail -1)" "$(echo "$c1" | time_of)"))"

# As a user runs it: the whole `cubemono spectrum` process (building H and the operators, the
# solve, the labels; five manifolds of M = 4 are 12 states) against SciPy's eigsh for the lowest 10
# on the matrix cubemono exports (loaded before the clock starts; the factorization is timed).
# The machine is shared and single runs vary by a third, so the two commands alternate
# $CUBEMONO_BENCH_PAIRS times (default 5) and the median of the per-pair ratios is reported.
pairs=${CUBEMONO_BENCH_PAIRS:-5}
for nd in 80 160; do
  echo "== as a user runs it: cubemono spectrum --M 4 --Nd $nd --manifolds 5 (whole process) vs SciPy eigsh k = 10, $pairs alternating pairs"
  $bin/cubemono lattice --Nd $nd --M 4 --export "$work/u$nd" > /dev/null
  ratios=""
  for i in $(seq "$pairs"); do
    start=$(date +%s.%N)
    $bin/cubemono spectrum --M 4 --Nd $nd --manifolds 5 > /dev/null 2>&1
    c=$(awk -v a="$start" -v b="$(date +%s.%N)" 'BEGIN { printf "%.3f", b - a }')
    p=$(peer lowest10 "$work/u$nd" | time_of | tail -1)
    r=$(awk -v a="$p" -v b="$c" 'BEGIN { printf "%.1f", a / b }')
    ratios="$ratios $r"
    echo "pair $i: cubemono spectrum N_d = $nd: time_s $c (whole process); scipy lowest10: time_s $p; ratio ${r}x"
  done
  echo "ratio scipy/cubemono at N_d = $nd: median $(echo $ratios | tr ' ' '\n' | sort -g | awk '{ a[NR] = $1 } END { print a[int((NR + 1) / 2)] }')x, range $(echo $ratios | tr ' ' '\n' | sort -g | sed -n '1p;$p' | paste -sd- )x"
done
