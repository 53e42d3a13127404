#!/bin/sh
# The main job's hidden-surface figure (examples/course.c, 08_hsr_*): the
# lit spheres and tori, none touching, drawn with each method through
# softglHiddenSurface. Its images must be the z-buffer's pixel for pixel
# (a scene without equal depths: 0 differing pixels, docs/HIDDEN_SURFACE.md),
# and SOFTGL_DEBUG's line for each method must count polygons and no
# fallback (depth sort and scan-line really ran).
set -eu
course=$1
out=$2
rm -rf "$out"
mkdir -p "$out"
SOFTGL_DEBUG=1 "$course" "$out" > "$out/stdout.txt" 2> "$out/stderr.txt" || { cat "$out/stderr.txt" >&2; exit 1; }
for f in zbuffer depth_sort scanline differences; do
  [ -s "$out/08_hsr_$f.png" ] || { echo "missing $out/08_hsr_$f.png" >&2; exit 1; }
done
line=$(grep '^hsr: pixels differing from the z-buffer:' "$out/stdout.txt") || { echo "no hsr line" >&2; exit 1; }
echo "$line"
expected='hsr: pixels differing from the z-buffer: depth_sort 0 (0 at equal depth, 0 near, 0 wrong), scanline 0 (0 at equal depth, 0 near, 0 wrong)'
[ "$line" = "$expected" ] || { echo "expected: $expected" >&2; exit 1; }
for m in depth_sort scanline; do
  debug=$(grep "^softgl: hsr $m: " "$out/stderr.txt") || { echo "no SOFTGL_DEBUG line for $m" >&2; exit 1; }
  echo "$debug"
  [ "$(echo "$debug" | wc -l)" -eq 1 ] || { echo "one $m frame expected" >&2; exit 1; }
  echo "$debug" | grep -Eq ": [1-9][0-9]* polygons, [0-9]+ splits, 0 fallbacks$" ||
    { echo "$m: polygons drawn without a fallback expected" >&2; exit 1; }
done
