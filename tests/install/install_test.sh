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
#   install_test.sh glvnd    PREFIX WORK    glvnd (Debian's libEGL.so.1 / libGLX.so.0) selects
#                                           the installed softgl by vendor: an EGL client
#                                           linked -lEGL -lOpenGL headless, glxinfo under
#                                           an Xvfb (tests/glx/run_x.sh --mesa: with GLX)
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
             lib/libGLX.so.0 lib/libOpenGL.so.0 lib/libEGL.so.1 lib/libEGL.so lib/libGLESv1_CM.so.1 lib/libGLESv2.so.2 lib/libGLU.so.1 lib/libGLU.so \
             include/GL/gl.h include/GL/glext.h include/GL/glx.h include/GL/osmesa.h include/GL/glu.h \
             include/softgl/course.h bin/softgl-run \
             lib/glvnd/libGLX_softgl.so.0 lib/glvnd/libEGL_softgl.so.0 share/glvnd/egl_vendor.d/60_softgl.json \
             lib/pkgconfig/gl.pc lib/pkgconfig/glx.pc lib/pkgconfig/osmesa.pc lib/pkgconfig/glu.pc \
             lib/pkgconfig/softgl.pc lib/cmake/softgl/softglConfig.cmake; do
      [ -e "$prefix/$f" ] || fail "not installed: $f"
    done
    # Real library versioned; drop-ins with their standard SONAME, filters on it.
    ls "$prefix"/lib/libsoftgl.so.0.* >/dev/null 2>&1 || fail "libsoftgl.so.0.N missing"
    for l in libGL.so.1 libOSMesa.so.8 libGLX.so.0 libOpenGL.so.0 libEGL.so.1 libGLESv1_CM.so.1 libGLESv2.so.2 libGLU.so.1; do
      grep -q "(SONAME).*\[$l\]" <<<"$(readelf -d "$prefix/lib/$l")" || fail "$l has another SONAME"
    done
    for l in libGL.so.1 libOSMesa.so.8 libGLX.so.0 libOpenGL.so.0 libEGL.so.1 libGLESv1_CM.so.1 libGLESv2.so.2; do
      grep -q '(FILTER).*\[libsoftgl.so.0\]' <<<"$(readelf -d "$prefix/lib/$l")" || fail "$l is not a filter on libsoftgl.so.0"
      # Only GL/GLX/OSMesa/EGL entry points are exported from the drop-ins.
      other=$(nm -D --defined-only "$prefix/lib/$l" | awk '$2 == "T" {print $3}' | grep -Ev '^(gl|glX|OSMesa|egl)[A-Z]' || true)
      [ -z "$other" ] || fail "$l exports more than entry points: $other"
    done
    grep -q ' softgl_line_dda' <<<"$(nm -D --defined-only "$prefix/lib/libsoftgl.so.0")" || fail "course API not in libsoftgl"
    # The glvnd vendors export their entry point only; the JSON names the
    # installed library by its absolute path.
    for v in GLX EGL; do
      lower=$(echo "$v" | tr A-Z a-z)
      exports=$(nm -D --defined-only "$prefix/lib/glvnd/lib${v}_softgl.so.0" | awk '$2 == "T" {print $3}' | tr '\n' ' ')
      [ "$exports" = "__${lower}_Main " ] || fail "lib${v}_softgl.so.0 exports '$exports'"
    done
    grep -q "\"library_path\" : \"$prefix/lib/glvnd/libEGL_softgl.so.0\"" "$prefix/share/glvnd/egl_vendor.d/60_softgl.json" \
      || fail "60_softgl.json does not name $prefix/lib/glvnd/libEGL_softgl.so.0"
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
  glvnd)
    prefix=$2 work=$3
    mkdir -p "$work"
    # Linked the way a packaged program is: glvnd's libEGL.so.1 and
    # libOpenGL.so.0 from the system (Debian's libegl-dev, libopengl-dev).
    cc -Wall -Werror -o "$work/egl_client" "$here/egl_client.c" -lEGL -lOpenGL
    check_needed "$work/egl_client" "libEGL.so.1 libOpenGL.so.0 "
    out=$(env -u DISPLAY -u LD_LIBRARY_PATH "$prefix/bin/softgl-run" --glvnd "$work/egl_client" 2>&1) || fail "EGL client failed through glvnd: $out"
    echo "$out"
    grep -q '^renderer: softgl' <<<"$out" || fail "glvnd did not choose softgl"
    grep -qx "mapped: $prefix/lib/glvnd/libEGL_softgl.so.0" <<<"$out" || fail "libEGL_softgl.so.0 not mapped from $prefix"
    # glvnd itself dispatched (its libEGL.so.1.x and libGLdispatch), and
    # neither Mesa's EGL vendor nor softgl's own drop-in libEGL.so.1 came.
    grep -Eq '^mapped: .*/libEGL\.so\.1\.[0-9]' <<<"$out" || fail "glvnd's libEGL.so.1 not mapped"
    grep -q 'libGLdispatch' <<<"$out" || fail "glvnd's libGLdispatch not mapped"
    grep -Eq 'libEGL_mesa|/libEGL\.so\.1$' <<<"$out" && fail "Mesa's EGL vendor or softgl's drop-in mapped"
    # The same program without softgl-run stays on Mesa (glvnd's own
    # vendor list): softgl is chosen per process only.
    out=$(env -u DISPLAY -u LD_LIBRARY_PATH "$work/egl_client" 2>&1) || true
    grep -q 'libEGL_softgl\|libsoftgl' <<<"$out" && fail "softgl chosen without softgl-run --glvnd: $out"
    echo "without softgl-run: $(grep -c '^mapped:' <<<"$out") GL libraries mapped, none of softgl's"
    # GLX: glvnd's libGLX.so.0 chooses libGLX_softgl.so.0 by name. glvnd's
    # glXQueryVersion asks the X server, so this Xvfb has the GLX extension
    # (softgl renders on the client side regardless).
    out=$("$here/../glx/run_x.sh" --mesa --wait --require-cmd glxinfo -- \
          env -u LD_LIBRARY_PATH "$prefix/bin/softgl-run" --glvnd glxinfo -B 2>&1); rc=$?
    echo "$out"
    [ $rc = 77 ] && { echo "SKIP: glxinfo is not installed"; exit 0; }
    [ $rc = 0 ] || fail "glxinfo through glvnd failed"
    grep -q 'OpenGL vendor string: softgl' <<<"$out" || fail "glvnd's libGLX did not choose softgl"
    ;;
  *)
    sed -n '2,16p' "$0"; exit 2 ;;
esac
