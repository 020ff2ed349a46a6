#!/usr/bin/env bash
# The batch bar of issue 10: 16 single-source fields on CGAL's bunny00.off with
# the command-line tool, --threads 2 against --threads 1, in one script.
#
#   scripts/benchmark-batch.sh [BUILD_DIR] [REPEAT]
#
# BUILD_DIR (default build) is a Release build; each thread count runs REPEAT
# times (default 3), alternating, and the best batch time (--stats batch_s, the
# propagations without reading or writing) of each is compared.  The two .npy
# files must be identical.  The load average is printed: on a shared machine a
# 2-thread run cannot be faster than the share of the CPU the scheduler gives
# this session (with autogroup scheduling, one share per session, however many
# threads it runs).
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
repeat=${2:-3}
tool="$build/bin/vtp_geodesic_distances"
mesh="$build/cgal-data/data/meshes/bunny00.off"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
n=$(awk 'NR == 2 { print $1; exit }' "$mesh")
for k in $(seq 0 15); do echo $(( (k * n) / 16 )); done > "$work/sources.txt"   # vertex 0 and 15 spread over the index range
best() { sort -g | head -1; }
for ((i = 0; i < repeat; ++i)); do
  for t in 1 2; do
    "$tool" "$mesh" --batch-sources "$work/sources.txt" --batch-output "$work/t$t.npy" --threads $t --stats |
      sed -n 's/.*"batch_s": \([0-9.]*\).*/\1/p' >> "$work/times_$t"
  done
done
cmp -s "$work/t1.npy" "$work/t2.npy" || { echo "the rows differ between 1 and 2 threads" >&2; exit 1; }
t1=$(best < "$work/times_1")
t2=$(best < "$work/times_2")
echo "bunny00.off, 16 fields (vertices $(paste -sd' ' "$work/sources.txt")), best of $repeat"
echo "threads 1: $t1 s   (runs: $(paste -sd' ' "$work/times_1"))"
echo "threads 2: $t2 s   (runs: $(paste -sd' ' "$work/times_2"))"
awk -v a="$t1" -v b="$t2" 'BEGIN { printf "speed-up 2 threads / 1 thread: %.2f x (bar: 1.8 x)\n", a / b }'
echo "load average: $(cut -d' ' -f1-3 /proc/loadavg), $(nproc) cores"
