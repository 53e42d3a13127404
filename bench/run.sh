#!/bin/sh
# Benchmark softgl against Mesa llvmpipe and softpipe in the same run.
#
#   bench/run.sh [BUILD_DIR] [--rounds N] [--impls A,B,..] [--gears]
#                [--callgrind] [--out DIR] [sgl_bench options] [scene...]
#
# BUILD_DIR (default: build) must hold bin/sgl_bench and lib/ with softgl
# (or set SGL_BENCH_LIB to another softgl lib dir). sgl_bench options
# (--size WxH, --time MS, --frames N) pass through; scenes default to all.
#
# Implementations (columns):
#   softgl-1t    SOFTGL_THREADS=1, softgl on the calling thread only
#   softgl       softgl's default threads (one per online processor)
#   llvmpipe-2t  LP_NUM_THREADS=2
#   llvmpipe-1t  LP_NUM_THREADS=0: everything on the calling thread
#   softpipe     GALLIUM_DRIVER=softpipe
# Each measurement is one process rendering one scene for --time ms (after a
# warm-up frame). Runs are interleaved: every round measures each scene on
# every implementation back to back, in a rotating order, so machine noise
# hits all alike; the table quotes the median over the rounds (default 5).
# Ratios are Mesa time / softgl time (issue 14): above 1, softgl is faster.
# --impls picks columns (e.g. --impls softgl,llvmpipe-2t for a quick look).
# --gears adds glxgears (its default 300x300 window) under a private Xvfb to
# every round: the frames it counts in 5 seconds, as ms/frame.
#
# --callgrind instead counts instructions of one frame of each scene with
# valgrind --tool=callgrind (softgl-1t and llvmpipe-1t, default size
# 512x384): instructions per pixel and per primitive, stable on a noisy
# machine where times are not.
#
# Writes OUT (default out/bench): results.tsv (every measurement) or
# callgrind.tsv, table.md, and ratios.png (bench/report.py; the chart needs
# python3 with matplotlib).
set -eu
here=$(cd "$(dirname "$0")/.." && pwd)
build=$here/build
if [ $# -gt 0 ] && [ -d "$1" ]; then build=$1; shift; fi
rounds=5 callgrind=0 gears=0 out=$here/out/bench size_given=0
impls="softgl-1t softgl llvmpipe-2t llvmpipe-1t softpipe"
opts="" scenes=""
while [ $# -gt 0 ]; do
  case "$1" in
    --rounds) rounds=$2; shift 2 ;;
    --callgrind) callgrind=1; shift ;;
    --gears) gears=1; shift ;;
    --impls) impls=$(echo "$2" | tr ',' ' '); shift 2 ;;
    --out) out=$2; shift 2 ;;
    --size) size_given=1; opts="$opts $1 $2"; shift 2 ;;
    --time|--frames) opts="$opts $1 $2"; shift 2 ;;
    --runs) shift 2 ;;  # one run per process; the rounds give the median
    -*) echo "run.sh: unknown option $1" >&2; exit 2 ;;
    *) scenes="$scenes $1"; shift ;;
  esac
done
bench=$build/bin/sgl_bench
lib=${SGL_BENCH_LIB:-$build/lib}
[ -x "$bench" ] || { echo "no $bench: build first (cmake --build $build --target sgl_bench)" >&2; exit 1; }
[ -e "$lib/libOSMesa.so.8" ] || { echo "no $lib/libOSMesa.so.8: build softgl first" >&2; exit 1; }
# shellcheck disable=SC2086 # scene names and options are single words
scenes=$("$bench" --list $scenes)
mkdir -p "$out"
tmp=$(mktemp -d)
xvfb=""
trap '[ -z "$xvfb" ] || kill "$xvfb" 2>/dev/null; rm -rf "$tmp"' EXIT

# impl_env NAME: the environment of one column.
impl_env() {
  case "$1" in
    softgl-1t)   echo "LD_LIBRARY_PATH=$lib SOFTGL_THREADS=1" ;;
    softgl)      echo "LD_LIBRARY_PATH=$lib" ;;
    llvmpipe-2t) echo "LP_NUM_THREADS=2" ;;
    llvmpipe-1t) echo "LP_NUM_THREADS=0" ;;
    softpipe)    echo "GALLIUM_DRIVER=softpipe" ;;
  esac
}
for i in $impls; do
  [ -n "$(impl_env "$i")" ] || { echo "run.sh: unknown implementation $i" >&2; exit 2; }
done
# run NAME ARGS...: sgl_bench in that column's environment only.
run() {
  name=$1; shift
  # shellcheck disable=SC2046 # impl_env prints VAR=value words
  env -u LD_LIBRARY_PATH -u SOFTGL_THREADS -u LP_NUM_THREADS -u GALLIUM_DRIVER $(impl_env "$name") "$@"
}
# check NAME FILE: the column ran the implementation it is named after
# (sgl_bench's "# lib" line names libsoftgl for softgl, then the renderer).
check() {
  case "$1:$(grep -E '^# (lib|renderer)' "$2" | tr '\n' ' ')" in
    softgl*:*libsoftgl*|llvmpipe*:*libOSMesa*llvmpipe*|softpipe:*libOSMesa*softpipe*) ;;
    *) echo "warning: column $1 did not run what it is named after:" $(grep -E '^# (lib|renderer)' "$2") >&2 ;;
  esac
}
# The report's chart needs matplotlib, which may be in the system python only.
py=python3
for p in python3 /usr/bin/python3; do
  if "$p" -c 'import matplotlib' 2>/dev/null; then py=$p; break; fi
done
machine="$(nproc) cores, $(sed -n 's/^model name[[:space:]]*: //p' /proc/cpuinfo | head -1)"

if [ $callgrind -eq 1 ]; then
  command -v valgrind >/dev/null || { echo "run.sh --callgrind needs valgrind" >&2; exit 1; }
  [ $size_given -eq 1 ] || opts="$opts --size 512x384"
  res=$out/callgrind.tsv
  { echo "# machine $machine"; echo "# date $(date -u '+%Y-%m-%d %H:%M UTC')"; echo "# sgl_bench options:${opts:- (defaults)}"
    printf 'impl\tscene\tinstructions\tfragments\tprimitives\tunit\ttarget\n'; } > "$res"
  for s in $scenes; do
    for impl in softgl-1t llvmpipe-1t; do
      cg=$tmp/cg.$impl.$s
      # shellcheck disable=SC2086
      run $impl valgrind --tool=callgrind --callgrind-out-file="$cg" "$bench" --callgrind $opts "$s" \
        > "$tmp/line" 2> "$tmp/err" || { echo "run.sh: $impl $s failed under valgrind:" >&2; tail -5 "$tmp/err" >&2; continue; }
      check $impl "$tmp/line"
      # The frame's counts are the first dump (sgl_bench's client request);
      # "totals:" lists the events, Ir first.
      ir=$(sed -n 's/^totals: *\([0-9]*\).*/\1/p' "$cg.1")
      # A JIT compilation inside the frame would count the compiler, not the
      # rendering: sgl_bench's warm-up is meant to leave none for it to do.
      ! grep -q '^c\{0,1\}fn=.*llvm::' "$cg.1" ||
        echo "warning: $impl $s: LLVM compiled code inside the measured frame" >&2
      grep -v '^#' "$tmp/line" | awk -v i=$impl -v ir="$ir" '{ printf "%s\t%s\t%s\t%s\t%s\t%s\t%s\n", i, $1, ir, $3, $4, $5, $6 }' >> "$res"
      printf '%-12s %-20s %s instructions\n' $impl "$s" "$ir"
    done
  done
  "$py" "$here/bench/report.py" "$res" "$out"
  exit 0
fi

res=$out/results.tsv
{ echo "# machine $machine"; echo "# date $(date -u '+%Y-%m-%d %H:%M UTC')"; echo "# $rounds rounds, sgl_bench options:${opts:- (defaults)}"
  echo "# load average at the start: $(cut -d' ' -f1-3 /proc/loadavg)"
  for impl in $impls; do
    run $impl "$bench" --list >/dev/null  # the column can start at all
    # shellcheck disable=SC2086
    run $impl "$bench" --frames 1 --runs 1 $opts clear > "$tmp/hdr"
    check $impl "$tmp/hdr"
    echo "# $impl: $(sed -n 's/^# renderer //p' "$tmp/hdr"), $(sed -n 's/^# lib //p' "$tmp/hdr")"
  done
  printf 'impl\tround\tscene\tms\tfragments\tprimitives\tunit\ttarget\n'; } > "$res"
grep '^#' "$res"
if [ $gears -eq 1 ]; then
  command -v Xvfb >/dev/null && command -v glxgears >/dev/null ||
    { echo "run.sh --gears needs Xvfb and glxgears (xvfb, mesa-utils)" >&2; exit 1; }
  Xvfb -displayfd 3 -screen 0 1024x768x24 -nolisten tcp 3> "$tmp/display" 2> "$tmp/xvfb.log" &
  xvfb=$!
  n=0
  while [ ! -s "$tmp/display" ] && [ $n -lt 100 ]; do sleep 0.1; n=$((n + 1)); done
  [ -s "$tmp/display" ] || { echo "run.sh: Xvfb did not start:" >&2; cat "$tmp/xvfb.log" >&2; exit 1; }
  display=:$(cat "$tmp/display")
fi
# gears NAME ROUND: one glxgears measurement (vblank_mode=0: Mesa unthrottled;
# softgl swaps unthrottled by default).
gears() {
  run "$1" env DISPLAY="$display" vblank_mode=0 timeout 7 glxgears -info > "$tmp/gears" 2>&1 || true
  case "$1:$(grep GL_RENDERER "$tmp/gears")" in
    softgl*:*softgl*|llvmpipe*:*llvmpipe*|softpipe:*softpipe*) ;;
    *) echo "warning: glxgears column $1 ran:" $(grep GL_RENDERER "$tmp/gears") >&2 ;;
  esac
  fps=$(sed -n 's/.* frames in .* seconds = *\([0-9.]*\) FPS.*/\1/p' "$tmp/gears" | head -1)
  if [ -n "$fps" ]; then
    awk -v i="$1" -v r="$2" -v f="$fps" 'BEGIN { printf "%s\t%s\tglxgears\t%.4f\t-1\t1\tframe\t2\n", i, r, 1000 / f }' >> "$res"
  else
    echo "run.sh: glxgears on $1 printed no frame count:" >&2; tail -3 "$tmp/gears" >&2
  fi
}
nimpl=$(echo $impls | wc -w)
r=1
while [ $r -le "$rounds" ]; do
  k=0
  for s in $scenes; do
    # Rotate the starting column by round and scene.
    i=0
    while [ $i -lt "$nimpl" ]; do
      impl=$(echo $impls | cut -d' ' -f$(( (i + r + k) % nimpl + 1 )))
      # shellcheck disable=SC2086
      if run $impl "$bench" --runs 1 $opts "$s" > "$tmp/line" 2> "$tmp/err"; then
        grep -v '^#' "$tmp/line" | awk -v i=$impl -v r=$r \
          '{ printf "%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\n", i, r, $1, $2, $3, $4, $5, $6 }' >> "$res"
      else
        echo "run.sh: $impl $s failed:" >&2; tail -3 "$tmp/err" >&2
      fi
      i=$((i + 1))
    done
    k=$((k + 1))
  done
  if [ $gears -eq 1 ]; then
    i=0
    while [ $i -lt "$nimpl" ]; do
      gears "$(echo $impls | cut -d' ' -f$(( (i + r + k) % nimpl + 1 )))" $r
      i=$((i + 1))
    done
  fi
  echo "round $r of $rounds done" >&2
  r=$((r + 1))
done
echo "# load average at the end: $(cut -d' ' -f1-3 /proc/loadavg)" >> "$res"
"$py" "$here/bench/report.py" "$res" "$out"
