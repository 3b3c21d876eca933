#!/usr/bin/env bash
# Instructions per solve, counted by callgrind as in reference measurements:
# (instructions of `hfvc solve --repeat 201` - those of `--repeat 1`) / 200.
#   scripts/callgrind_solve.sh [path/to/hfvc] [problem.json ...]
set -euo pipefail
cd "$(dirname "$0")/.."
hfvc=${1:-build/apps/hfvc}
shift || true
problems=("$@")
[ ${#problems[@]} -gt 0 ] || problems=(examples/problems/*.json)
count() {
  valgrind --tool=callgrind --callgrind-out-file=/dev/null "$hfvc" solve "$1" --repeat "$2" \
    -o /dev/null 2>&1 | sed -n 's/.*refs: *//p' | tr -d ,
}
for p in "${problems[@]}"; do
  one=$(count "$p" 1)
  many=$(count "$p" 201)
  printf '%-40s %8d instructions per solve\n' "$(basename "$p")" $(((many - one) / 200))
done
