#!/bin/bash
# run_export.sh RUN_X LIBDIR CLIENT OUTDIR FORMAT TOL MAX
# Runs CLIENT (tests/export/export_scene_glut) on softgl with
# SOFTGL_EXPORT=OUTDIR/frame%d.FORMAT, then checks frame0.FORMAT: the page's
# counts (SOFTGL_DEBUG: the scene's 18 triangles plus the pieces the depth
# sort cut, its lines, points and pixel rectangles), then SVG and PDF
# rasterized and compared with the client's own frame.ppm (at most MAX
# pixels differ by more than TOL), EPS checked for its header and page box.
set -u
run_x=$1 lib=$2 client=$3 out=$4 format=$5 tol=$6 max=$7
here=$(dirname "$0")
case $format in
  svg) need=rsvg-convert ;;
  pdf) need=pdftoppm ;;
  *) need="" ;;
esac
if [ -n "$need" ] && ! command -v "$need" >/dev/null; then
  echo "SKIP: $need is not installed (tests/export/DEPENDENCIES)"; exit 77
fi
python3 -c "import PIL" 2>/dev/null || { echo "SKIP: python3-pil is not installed (tests/export/DEPENDENCIES)"; exit 77; }
rm -rf "$out" && mkdir -p "$out" || exit 2
"$run_x" --softgl "$lib" --need "$client" --wait --size 640x480x24 \
  --env "SOFTGL_EXPORT=$out/frame%d.$format" --env SOFTGL_DEBUG=1 \
  --output "softgl: export $out/frame0.$format: 22 polygons \(8 smooth, as [0-9]+ pieces\), 2 lines, 5 points, 13 images" \
  -- "$client" "$out/frame.ppm"
rc=$?
[ $rc = 0 ] || exit $rc
page="$out/frame0.$format"
[ -s "$page" ] || { echo "FAIL: $page was not written"; exit 1; }
[ ! -e "$page.part" ] || { echo "FAIL: $page.part left behind"; exit 1; }
if [ "$format" = eps ]; then
  head -1 "$page" | grep -q '^%!PS-Adobe-3.0 EPSF-3.0' || { echo "FAIL: no EPS header"; exit 1; }
  grep -q '^%%BoundingBox: 0 0 320 240' "$page" || { echo "FAIL: the page is not the 320x240 viewport"; exit 1; }
  grep -q 'shfill' "$page" || { echo "FAIL: no smooth shading in the EPS"; exit 1; }
  echo "$page: EPS, 320x240 page, smooth shading"
  exit 0
fi
if [ "$format" = svg ]; then
  # the 12 glyphs of the text (glBitmap) and the glDrawPixels rectangle
  n=$(grep -o '<image' "$page" | wc -l)
  [ "$n" = 13 ] || { echo "FAIL: $n <image> elements in $page, expected 13"; exit 1; }
fi
python3 "$here/compare_frame.py" "$out/frame.ppm" "$page" "$tol" "$max" --png "$out/page.png" --diff "$out/diff.png"
