#!/usr/bin/env bash
# Compiles every table in tables/ inside a minimal article document with pdflatex; fails on
# any LaTeX error. Usage: compile_tables.sh TABLES_DIR WORK_DIR
set -euo pipefail
tables=$1
work=$2
rm -rf "$work"
mkdir -p "$work"
count=0
for t in "$tables"/*.tex; do
  name=$(basename "$t" .tex)
  {
    printf '\\documentclass{article}\n\\begin{document}\n'
    cat "$t"
    printf '\\end{document}\n'
  } > "$work/$name-doc.tex"
  if ! (cd "$work" && pdflatex -interaction=nonstopmode -halt-on-error "$name-doc.tex" > "$name.log" 2>&1); then
    echo "FAIL: $t does not compile; log:" >&2
    tail -20 "$work/$name.log" >&2
    exit 1
  fi
  [ -s "$work/$name-doc.pdf" ] || { echo "FAIL: no PDF for $t" >&2; exit 1; }
  echo "ok   $t compiles ($(stat -c %s "$work/$name-doc.pdf") bytes of PDF)"
  count=$((count + 1))
done
[ "$count" -ge 3 ] || { echo "FAIL: expected at least 3 tables, found $count" >&2; exit 1; }
