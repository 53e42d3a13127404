#!/bin/sh
# The rasterizer thread pool changes nothing in the output (DESIGN.md:
# "identical for any thread count"): the course figures rendered with 1, 2
# and 3 threads must be byte-identical.
set -eu
course=$1
out=$2
rm -rf "$out"
for t in 1 2 3; do
  mkdir -p "$out/t$t"
  SOFTGL_THREADS=$t "$course" "$out/t$t" > /dev/null
done
n=0
for f in "$out"/t1/*.png; do
  b=$(basename "$f")
  for t in 2 3; do
    cmp -s "$f" "$out/t$t/$b" || { echo "differs with $t threads: $b" >&2; exit 1; }
  done
  n=$((n + 1))
done
[ "$n" -ge 7 ] || { echo "only $n figures rendered" >&2; exit 1; }
echo "$n figures identical with 1, 2 and 3 threads"
