#!/bin/bash
# Runs one X client under a private Xvfb the test starts and stops itself.
#
#   run_x.sh [options] -- client [args...]
#     --softgl DIR      put DIR (build/lib) first on LD_LIBRARY_PATH and start
#                       Xvfb WITHOUT the GLX extension: only a client-side GLX
#                       (softgl's) can work there
#     --mesa            reference run: system Mesa, Xvfb with GLX
#     --need BIN        skip (exit 77) if BIN imports a gl*/glX* symbol that
#                       libsoftgl.so does not define yet
#     --wait            run the client to completion (it must exit 0);
#                       otherwise it runs in the background and is stopped
#                       after the screenshot
#     --output REGEX    the client's stdout+stderr must match REGEX (grep -E)
#     --shot ARGS       glx_shot arguments (screenshot/pixel expectations)
#     --shot-bin PATH   the glx_shot program
#     --env VAR=VALUE   extra environment for the client
#     --size WxHxD      screen (default 640x480x24)
#     --require-cmd CMD           skip (exit 77) if CMD is not on PATH
#     --require-file PATH         skip (exit 77) if PATH does not exist
#     --require-python-module MOD skip (exit 77) if the client (a Python
#                       interpreter) cannot import MOD; checked with the
#                       system libraries, before softgl is put on the path
#     All skips are decided before the client runs, from a stated
#     prerequisite: once it has run, any failure is a failure, whatever the
#     client printed.
#     --compare TOL,MAX after the softgl run, run the same client on Mesa
#                       (Xvfb with GLX) with the same --shot, and require the
#                       two screenshots to differ in at most MAX pixels by
#                       more than TOL per channel
# With --softgl the client's /proc/PID/maps must show libsoftgl.so and no
# Mesa libGL/libGLX/libEGL/libGLdispatch: proof of which library really ran.
set -u
mode=none libdir="" need="" wait=0 outre="" shot="" shotbin="" size=640x480x24
envs=()
compare=""
req_cmds=() req_files=() req_pymods=()
while [ $# -gt 0 ]; do
  case "$1" in
    --softgl) mode=softgl; libdir="$2"; shift 2 ;;
    --mesa) mode=mesa; shift ;;
    --need) need="$2"; shift 2 ;;
    --wait) wait=1; shift ;;
    --output) outre="$2"; shift 2 ;;
    --shot) shot="$2"; shift 2 ;;
    --shot-bin) shotbin="$2"; shift 2 ;;
    --env) envs+=("$2"); shift 2 ;;
    --size) size="$2"; shift 2 ;;
    --require-cmd) req_cmds+=("$2"); shift 2 ;;
    --require-file) req_files+=("$2"); shift 2 ;;
    --require-python-module) req_pymods+=("$2"); shift 2 ;;
    --compare) compare="$2"; shift 2 ;;
    --) shift; break ;;
    *) echo "run_x.sh: unknown option $1" >&2; exit 2 ;;
  esac
done
[ $# -gt 0 ] || { echo "run_x.sh: no client" >&2; exit 2; }

# Prerequisites (tests/glx/DEPENDENCIES), before anything runs.
for c in "${req_cmds[@]+"${req_cmds[@]}"}"; do
  command -v "$c" >/dev/null || { echo "SKIP: prerequisite command '$c' is not installed"; exit 77; }
done
for f in "${req_files[@]+"${req_files[@]}"}"; do
  [ -e "$f" ] || { echo "SKIP: prerequisite file $f does not exist"; exit 77; }
done
for m in "${req_pymods[@]+"${req_pymods[@]}"}"; do
  "$1" -c "import $m" >/dev/null 2>&1 || { echo "SKIP: prerequisite Python module '$m' is not importable by $1"; exit 77; }
done

if [ -n "$need" ] && [ "$mode" = softgl ]; then
  have=$(nm -D --defined-only "$libdir/libsoftgl.so" | awk '{print $3}' | sort -u)
  # The client's own imports (it calls them), and those of every library
  # it pulls in that is linked with immediate binding (BIND_NOW: freeglut
  # 3.4 is), which the loader resolves all at start-up. Lazily bound
  # libraries (libGLU) only need what is called.
  objs=("$need")
  for lib in $(LD_LIBRARY_PATH="$libdir" ldd "$need" 2>/dev/null | awk '$3 ~ /^\// {print $3}' | grep -v libsoftgl); do
    readelf -d "$lib" 2>/dev/null | grep -Eq 'BIND_NOW|Flags:.* NOW' && objs+=("$lib")
  done
  missing=$(for o in "${objs[@]}"; do nm -D --undefined-only "$o" 2>/dev/null; done | awk '$2 ~ /^gl[A-Z]/ {print $2}' | sed 's/@.*//' | sort -u | comm -23 - <(echo "$have"))
  if [ -n "$missing" ]; then
    echo "SKIP: libsoftgl.so does not define yet:" $missing
    exit 77
  fi
fi

command -v Xvfb >/dev/null || { echo "SKIP: no Xvfb"; exit 77; }
xargs_glx=(-extension GLX)
[ "$mode" = mesa ] && xargs_glx=(+extension GLX)
work=$(mktemp -d)
# Xvfb picks a free display number itself and writes it to fd 3 once it
# accepts connections (-displayfd): choosing the number here raced with
# other tests starting their own Xvfb at the same moment (ctest -j), and
# two clients then shared one screen.
Xvfb -displayfd 3 -screen 0 "$size" -nolisten tcp -noreset "${xargs_glx[@]}" \
  3>"$work/display" >"$work/xvfb.log" 2>&1 &
xpid=$!
cleanup() {
  [ -n "${cpid:-}" ] && kill "$cpid" 2>/dev/null && wait "$cpid" 2>/dev/null
  kill "$xpid" 2>/dev/null; wait "$xpid" 2>/dev/null
  rm -rf "$work"
}
trap cleanup EXIT
disp=""
for i in $(seq 200); do
  # The number is complete once its newline is there.
  if [ "$(wc -l < "$work/display")" -ge 1 ]; then disp=$(tr -dc 0-9 < "$work/display"); break; fi
  kill -0 "$xpid" 2>/dev/null || break
  sleep 0.05
done
[ -n "$disp" ] || { echo "run_x.sh: Xvfb did not start:"; cat "$work/xvfb.log"; exit 2; }
export DISPLAY=":$disp"
if [ "$mode" = softgl ]; then
  export LD_LIBRARY_PATH="$libdir${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}"
  # The check below must see softgl, not a GLVND vendor chosen by name.
  unset __GLX_VENDOR_LIBRARY_NAME
fi
for e in "${envs[@]+"${envs[@]}"}"; do export "$e"; done

# Which GL libraries a process maps, decided by file name only (the folders
# above may be called anything, "softgl" included): one path per line.
gl_files() { awk '$6 ~ /^\// {print $6}' "$1" | sort -u | while read -r p; do
  case "${p##*/}" in lib*GL*|libOSMesa*|libsoftgl*|libglapi*) echo "$p" ;; esac; done; }

check_maps() {
  local maps="$work/maps" files mesa
  cp "/proc/$1/maps" "$maps" 2>/dev/null || { echo "FAIL: client $1 gone before the maps check"; return 1; }
  files=$(gl_files "$maps")
  if ! echo "$files" | grep -q '/libsoftgl\.so[^/]*$'; then echo "FAIL: libsoftgl.so not mapped"; return 1; fi
  mesa=$(echo "$files" | grep -E '/(libGLX_mesa[^/]*|libEGL_mesa[^/]*|libGLdispatch[^/]*|libGL\.so\.1\.[0-9][^/]*|libEGL\.so\.1\.[0-9][^/]*|libOpenGL\.so\.0\.0[^/]*|libglapi[^/]*)$' || true)
  if [ -n "$mesa" ]; then
    echo "FAIL: Mesa's GL libraries are mapped too:"; echo "$mesa"
    return 1
  fi
  echo "maps: $(echo "$files" | grep '/libsoftgl\.so[^/]*$') loaded, no Mesa GL"
}

status=0
if [ $wait = 1 ]; then
  if [ "$mode" = softgl ]; then
    # The client exits by itself: LD_DEBUG=files names every library the
    # loader initialises (by the path it opened, e.g. $libdir/libGL.so.1).
    LD_DEBUG=files LD_DEBUG_OUTPUT="$work/ld" "$@" >"$work/out" 2>&1; rc=$?
    cat "$work/out"
    inits=$(cat "$work/ld".* 2>/dev/null | grep -oE 'calling init: [^ ]*' | awk '{print $3}' | grep -E '/lib(GL|GLX|EGL|OpenGL|OSMesa|softgl|GLdispatch|glapi)[^/]*$' | sort -u)
    if [ -z "$inits" ]; then echo "FAIL: no GL library loaded"; status=1
    elif echo "$inits" | grep -v "^$libdir/" | grep -q .; then
      echo "FAIL: GL libraries from outside $libdir were loaded:"; echo "$inits" | grep -v "^$libdir/"; status=1
    else echo "loaded:" $inits; fi
  else
    "$@" >"$work/out" 2>&1; rc=$?
    cat "$work/out"
  fi
  [ $rc = 0 ] || { echo "FAIL: client exited with $rc"; status=1; }
else
  "$@" >"$work/out" 2>&1 &
  cpid=$!
  if [ -n "$shot" ]; then
    # shellcheck disable=SC2086
    "$shotbin" $shot || { echo "FAIL: screenshot expectations not met"; status=1; }
  fi
  if ! kill -0 "$cpid" 2>/dev/null; then
    wait "$cpid"; echo "FAIL: client exited early with $?"; status=1; cpid=""
  elif [ "$mode" = softgl ]; then
    check_maps "$cpid" || status=1
  fi
  if [ -n "$cpid" ]; then kill -TERM "$cpid" 2>/dev/null; sleep 0.3; kill -KILL "$cpid" 2>/dev/null; wait "$cpid" 2>/dev/null; cpid=""; fi
  cat "$work/out"
fi
if [ -n "$outre" ] && ! grep -Eq "$outre" "$work/out"; then
  echo "FAIL: output does not match /$outre/"; status=1
fi
if [ $status = 0 ] && [ -n "$compare" ] && [ "$mode" = softgl ]; then
  soft_ppm=$(echo "$shot" | sed -n 's/.*-o \([^ ]*\).*/\1/p')
  ref_ppm="${soft_ppm%.ppm}.mesa.ppm"
  ref_shot=$(echo "$shot" | sed "s|-o $soft_ppm|-o $ref_ppm|")
  "$0" --mesa --shot-bin "$shotbin" --shot "$ref_shot" --size "$size" -- "$@" >"$work/ref.log" 2>&1
  echo "Mesa reference run: $(tail -1 "$work/ref.log")"
  "$shotbin" -c "$soft_ppm" "$ref_ppm" "${compare%,*}" "${compare#*,}" || { echo "FAIL: differs from Mesa"; status=1; }
fi
exit $status
