#!/bin/bash
# What a user of an installed softgl does, step by step (issue 8):
#
#   install_test.sh install  BUILD PREFIX   cmake --install BUILD --prefix PREFIX; check the layout
#   install_test.sh pkgconfig PREFIX WORK   build a client with pkg-config osmesa gl; it must
#                                           NEED libOSMesa.so.8/libGL.so.1 only, run on the
#                                           installed softgl (softgl-run) and on Mesa
#   install_test.sh cmake    PREFIX WORK    the same through find_package(softgl)
#   install_test.sh deb      BUILD WORK     cpack -G DEB: every file under /opt/softgl and
#                                           none owned by an installed package (Mesa's)
set -euo pipefail
# No "producer | grep -q" below: with pipefail, grep -q closing the pipe
# early kills the producer with SIGPIPE and fails the check at random.
here=$(cd "$(dirname "$0")" && pwd)
fail() { echo "FAIL: $*"; exit 1; }

# NEEDED entries of $1 must be exactly the sonames in $2 (plus libc).
check_needed() {
  local needed
  needed=$(readelf -d "$1" | sed -n 's/.*(NEEDED).*\[\(.*\)\]/\1/p' | grep -v '^libc\.so' | sort | tr '\n' ' ')
  echo "NEEDED of $(basename "$1"): $needed"
  [ "$needed" = "$2" ] || fail "expected NEEDED '$2'"
}

# Run the client on the installed softgl through softgl-run, then on Mesa.
run_both() {
  local client=$1 prefix=$2 out
  out=$("$prefix/bin/softgl-run" "$client") || fail "client failed on softgl: $out"
  echo "$out"
  grep -q '^renderer: softgl' <<<"$out" || fail "softgl-run did not run softgl"
  local want
  want=$(readlink -f "$prefix/lib/libsoftgl.so.0")
  grep -qx "mapped: $want" <<<"$out" || fail "libsoftgl not mapped from $prefix/lib ($want)"
  grep -q 'glXGetProcAddress(glClear): found' <<<"$out" || fail "GLX entry point missing"
  out=$(env -u LD_LIBRARY_PATH "$client") || fail "client failed on Mesa: $out"
  echo "on Mesa: $out"
  grep -q '^renderer: softgl' <<<"$out" && fail "the client ran softgl without softgl-run"
  grep -q '^mapped:' <<<"$out" && fail "libsoftgl mapped without softgl-run"
  return 0
}

case "${1:-}" in
  install)
    build=$2 prefix=$3
    rm -rf "$prefix"
    cmake --install "$build" --prefix "$prefix" >/dev/null
    for f in lib/libsoftgl.so.0 lib/libGL.so.1 lib/libGL.so lib/libOSMesa.so.8 lib/libOSMesa.so \
             lib/libGLX.so.0 lib/libOpenGL.so.0 lib/libEGL.so.1 lib/libEGL.so lib/libGLU.so.1 lib/libGLU.so \
             include/GL/gl.h include/GL/glext.h include/GL/glx.h include/GL/osmesa.h include/GL/glu.h \
             include/softgl/course.h bin/softgl-run \
             lib/pkgconfig/gl.pc lib/pkgconfig/glx.pc lib/pkgconfig/osmesa.pc lib/pkgconfig/glu.pc \
             lib/pkgconfig/softgl.pc lib/cmake/softgl/softglConfig.cmake; do
      [ -e "$prefix/$f" ] || fail "not installed: $f"
    done
    # Real library versioned; drop-ins with their standard SONAME, filters on it.
    ls "$prefix"/lib/libsoftgl.so.0.* >/dev/null 2>&1 || fail "libsoftgl.so.0.N missing"
    for l in libGL.so.1 libOSMesa.so.8 libGLX.so.0 libOpenGL.so.0 libEGL.so.1 libGLU.so.1; do
      grep -q "(SONAME).*\[$l\]" <<<"$(readelf -d "$prefix/lib/$l")" || fail "$l has another SONAME"
    done
    for l in libGL.so.1 libOSMesa.so.8 libGLX.so.0 libOpenGL.so.0 libEGL.so.1; do
      grep -q '(FILTER).*\[libsoftgl.so.0\]' <<<"$(readelf -d "$prefix/lib/$l")" || fail "$l is not a filter on libsoftgl.so.0"
      # Only GL/GLX/OSMesa/EGL entry points are exported from the drop-ins.
      other=$(nm -D --defined-only "$prefix/lib/$l" | awk '$2 == "T" {print $3}' | grep -Ev '^(gl|glX|OSMesa|egl)[A-Z]' || true)
      [ -z "$other" ] || fail "$l exports more than entry points: $other"
    done
    grep -q ' softgl_line_dda' <<<"$(nm -D --defined-only "$prefix/lib/libsoftgl.so.0")" || fail "course API not in libsoftgl"
    echo "installed layout OK under $prefix"
    ;;
  pkgconfig)
    prefix=$2 work=$3
    mkdir -p "$work"
    export PKG_CONFIG_PATH="$prefix/lib/pkgconfig"
    flags=$(pkg-config --cflags --libs osmesa gl)
    echo "pkg-config --cflags --libs osmesa gl: $flags"
    # shellcheck disable=SC2086
    cc -Wall -Werror -o "$work/client" "$here/osmesa_client.c" $flags
    check_needed "$work/client" "libGL.so.1 libOSMesa.so.8 "
    run_both "$work/client" "$prefix"
    # GLU through its .pc (Requires: gl).
    grep -q -- '-lGLU' <<<"$(pkg-config --libs glu)" || fail "glu.pc"
    pkg-config --cflags softgl >/dev/null || fail "softgl.pc"
    ;;
  cmake)
    prefix=$2 work=$3
    rm -rf "$work" && mkdir -p "$work"
    # Without CMake's build RPATH (which would point at the prefix), so the
    # binary, like any packaged program, picks its GL from the loader.
    cmake -S "$here/consumer" -B "$work" -DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_SKIP_BUILD_RPATH=ON >/dev/null
    cmake --build "$work" >/dev/null
    check_needed "$work/consumer" "libGL.so.1 libOSMesa.so.8 "
    run_both "$work/consumer" "$prefix"
    ;;
  deb)
    build=$2 work=$3
    rm -rf "$work" && mkdir -p "$work"
    (cd "$work" && cpack --config "$build/CPackConfig.cmake" -G DEB >cpack.log 2>&1) || { cat "$work/cpack.log"; fail "cpack"; }
    deb=$(ls "$work"/*.deb)
    echo "package: $(basename "$deb")"
    dpkg-deb -c "$deb" > "$work/contents"
    # Every entry under /opt/softgl (directories up to it excepted).
    bad=$(awk '{print $6}' "$work/contents" | sed 's|^\./|/|' | grep -Ev '^/(opt/?)?$|^/opt/softgl(/|$)' || true)
    [ -z "$bad" ] || fail "files outside /opt/softgl: $bad"
    for f in lib/libGL.so.1 lib/libOSMesa.so.8 lib/libsoftgl.so.0 lib/libGLU.so.1 bin/softgl-run include/GL/gl.h; do
      grep -q "\./opt/softgl/$f" "$work/contents" || fail "package lacks $f"
    done
    # No file of the package is owned by an installed package (Mesa's).
    owned=$(awk '$1 !~ /^d/ {print $6}' "$work/contents" | sed 's|^\./|/|' | while read -r p; do
      dpkg -S "$p" >/dev/null 2>&1 && echo "$p"; done || true)
    [ -z "$owned" ] || fail "paths already owned by installed packages: $owned"
    dpkg-deb -f "$deb" Package Version Depends
    ;;
  *)
    sed -n '2,12p' "$0"; exit 2 ;;
esac
