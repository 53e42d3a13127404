#!/bin/sh
# Benchmark softgl against Mesa llvmpipe and softpipe in the same run.
#
#   bench/run.sh [BUILD_DIR] [sgl_bench options...]
#
# BUILD_DIR (default: build) must hold bin/sgl_bench and lib/ with softgl
# (or set SGL_BENCH_LIB to the softgl lib dir).
# Columns: softgl (LD_LIBRARY_PATH=BUILD_DIR/lib), llvmpipe with its default
# threads, llvmpipe single-threaded (LP_NUM_THREADS=0, the fair comparison
# for a single-threaded rasterizer), softpipe (GALLIUM_DRIVER=softpipe).
# Ratio columns are softgl time / Mesa time: below 1 means softgl is faster.
# softgl runs single-threaded here (SOFTGL_THREADS=1); softgl-mt is its
# default, the rasterizer thread pool on; mt's ratio is against llvmpipe with
# its default threads.
set -eu
here=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$here/build}
[ $# -gt 0 ] && shift
bench=$build/bin/sgl_bench
lib=${SGL_BENCH_LIB:-$build/lib}   # SGL_BENCH_LIB: another softgl lib dir
[ -x "$bench" ] || { echo "no $bench: build first (cmake --build $build --target sgl_bench)" >&2; exit 1; }
[ -e "$lib/libOSMesa.so.8" ] || { echo "no $lib/libOSMesa.so.8: build softgl first" >&2; exit 1; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

env -u LD_LIBRARY_PATH LD_LIBRARY_PATH="$lib" SOFTGL_THREADS=1 "$bench" "$@" > "$tmp/softgl"
env -u LD_LIBRARY_PATH LD_LIBRARY_PATH="$lib" SOFTGL_THREADS=auto "$bench" "$@" > "$tmp/softglmt"
env -u LD_LIBRARY_PATH "$bench" "$@" > "$tmp/llvmpipe"
env -u LD_LIBRARY_PATH LP_NUM_THREADS=0 "$bench" "$@" > "$tmp/llvmpipe1"
env -u LD_LIBRARY_PATH GALLIUM_DRIVER=softpipe "$bench" "$@" > "$tmp/softpipe"

grep '^#' "$tmp/softgl" | sed 's/^/softgl  /'
grep '^# renderer' "$tmp/llvmpipe" | sed 's/^/mesa    /'
grep '^# renderer' "$tmp/softpipe" | sed 's/^/mesa    /'
case "$(grep '^# lib' "$tmp/softgl")" in
  *libsoftgl*) ;;
  *) echo "warning: the softgl column did not run libsoftgl.so" >&2 ;;
esac
echo
awk '
  FNR == 1 { f++ }
  /^#/ { next }
  { t[f, $1] = $2; if (f == 1) order[++n] = $1 }
  END {
    printf "%-12s %10s %10s %10s %10s %10s | %9s %9s %9s %9s\n", "ms/frame", "softgl", "softgl-mt", "llvmpipe", "llvmpipe1", "softpipe", "/llvmpipe", "/llvm1thr", "/softpipe", "mt/llvmpipe"
    for (i = 1; i <= n; i++) {
      s = order[i]
      printf "%-12s %10.3f %10.3f %10.3f %10.3f %10.3f | %9.2f %9.2f %9.2f %9.2f\n", s, t[1, s], t[5, s], t[2, s], t[3, s], t[4, s],
        t[1, s] / t[2, s], t[1, s] / t[3, s], t[1, s] / t[4, s], t[5, s] / t[2, s]
    }
  }' "$tmp/softgl" "$tmp/llvmpipe" "$tmp/llvmpipe1" "$tmp/softpipe" "$tmp/softglmt"
