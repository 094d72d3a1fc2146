#!/usr/bin/env bash
# Butterfly benchmark: the whole `cubemono butterfly --Nd N --Mmin a --Mmax b` process (every
# eigenvalue at every M, by dense solves of the irrep rows) against NumPy's eigvalsh of the whole
# dense matrix at each M on OpenBLAS (the matrices built before its clock), side by side in one run.
# The pairs alternate $CUBEMONO_BENCH_PAIRS times (default 3); the median ratio is reported.
# Usage: bash bench/run_butterfly_bench.sh [N_d [Mmax]]   (default N_d = 12, M = 0..180; after tools/build.sh)
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/install-deps.sh --bench
bin=build/bin
nd=${1:-12}
mmax=${2:-180}
pairs=${CUBEMONO_BENCH_PAIRS:-3}
# NumPy/OpenBLAS at their best: without the core-type override this machine sets for old OpenBLAS.
peer() { env -u OPENBLAS_CORETYPE -u OPENBLAS_L2_SIZE PYTHONPATH="build/python${PYTHONPATH:+:$PYTHONPATH}" /usr/bin/python3 bench/peer_numpy_butterfly.py "$@"; }
echo "== butterfly N_d = $nd, M = 0..$mmax: cubemono butterfly (whole process) vs numpy eigvalsh per M, $pairs alternating pairs"
ratios=""
for i in $(seq "$pairs"); do
  start=$(date +%s.%N)
  $bin/cubemono butterfly --Nd "$nd" --Mmax "$mmax" --format csv > /dev/null 2>&1
  c=$(awk -v a="$start" -v b="$(date +%s.%N)" 'BEGIN { printf "%.3f", b - a }')
  line=$(peer "$nd" 0 "$mmax")
  [ "$i" = 1 ] && echo "$line" | head -1
  p=$(echo "$line" | sed -n 's/.*time_s \([0-9.]*\).*/\1/p')
  r=$(awk -v a="$p" -v b="$c" 'BEGIN { printf "%.1f", a / b }')
  ratios="$ratios $r"
  echo "pair $i: cubemono butterfly: time_s $c (whole process); numpy eigvalsh: time_s $p; ratio ${r}x"
done
echo "ratio numpy/cubemono: median $(echo $ratios | tr ' ' '\n' | sort -g | awk '{ a[NR] = $1 } END { print a[int((NR + 1) / 2)] }')x, range $(echo $ratios | tr ' ' '\n' | sort -g | sed -n '1p;$p' | paste -sd- )x"
