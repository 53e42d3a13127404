#!/bin/sh
# The rasterizer threads change nothing in the output (DESIGN.md, issue 14:
# "images identical for SOFTGL_THREADS=1,2,4,8"): the course figures and
# the binned scene of threads_scene.c (colour and depth) rendered with 1,
# 2, 4 and 8 threads must be byte-identical, and so must the scene drawn by
# the baseline 4-lane kernels instead of the AVX2 ones (SOFTGL_AVX2=0; the
# same run twice where the CPU has no AVX2), and so must the scene drawn
# entirely by fragment/'s general path (inside an occlusion query).
set -eu
course=$1
scene=$2
out=$3
rm -rf "$out"
for t in 1 2 4 8; do
  mkdir -p "$out/t$t"
  SOFTGL_THREADS=$t "$course" "$out/t$t" > /dev/null
  SOFTGL_THREADS=$t "$scene" "$out/t$t/scene.raw" > /dev/null
done
SOFTGL_THREADS=1 SOFTGL_AVX2=0 "$scene" "$out/scene_baseline.raw" > /dev/null
cmp -s "$out/t1/scene.raw" "$out/scene_baseline.raw" || { echo "the baseline kernels differ from AVX2" >&2; exit 1; }
SOFTGL_THREADS=1 "$scene" "$out/scene_general.raw" general > /dev/null
cmp -s "$out/t1/scene.raw" "$out/scene_general.raw" || { echo "the tile kernels differ from the general path" >&2; exit 1; }
n=0
for f in "$out"/t1/*.png "$out"/t1/scene.raw; do
  b=$(basename "$f")
  for t in 2 4 8; do
    cmp -s "$f" "$out/t$t/$b" || { echo "differs with $t threads: $b" >&2; exit 1; }
  done
  n=$((n + 1))
done
[ "$n" -ge 8 ] || { echo "only $n images rendered" >&2; exit 1; }
echo "$n images identical with 1, 2, 4 and 8 threads"
