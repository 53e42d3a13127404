#!/bin/sh
# Run the reference comparison (scenes + API fuzz) against an ASan/UBSan
# build of softgl, e.g. one configured with -DSOFTGL_SANITIZE=ON.
#
#   tests/ref/run_sanitized.sh SANITIZER_LIBDIR [REF_BUILD_DIR] [gtest args...]
#
# SANITIZER_LIBDIR: the sanitizer build's lib/ (with libOSMesa.so.8).
# REF_BUILD_DIR:    a build dir holding bin/sgl_refcmp (default: build).
# The clients are not instrumented, so the ASan runtime has to be preloaded
# into them (softgl side only); leak checking is off because the clients
# deliberately exit without tearing the context down.
# Example: tests/ref/run_sanitized.sh build-asan/lib build --gtest_filter='*Fuzz*'
set -eu
[ $# -ge 1 ] || { sed -n '2,13p' "$0"; exit 2; }
libdir=$(cd "$1" && pwd)
shift
build=build
if [ $# -gt 0 ] && [ -d "$1" ]; then build=$1; shift; fi
runner=$build/bin/sgl_refcmp
[ -x "$runner" ] || { echo "no $runner: cmake --build $build --target sgl_refcmp" >&2; exit 1; }
asan=$(${CC:-gcc} -print-file-name=libasan.so)
ubsan=$(${CC:-gcc} -print-file-name=libubsan.so)
[ -e "$asan" ] || { echo "libasan.so not found via ${CC:-gcc} -print-file-name" >&2; exit 1; }
SGL_REF_LIBDIR=$libdir \
SGL_REF_PRELOAD="$asan${ubsan:+ $ubsan}" \
SGL_REF_A_ENV="ASAN_OPTIONS=detect_leaks=0:abort_on_error=1:allocator_may_return_null=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1" \
SGL_REF_OUT=${SGL_REF_OUT:-$build/ref-out-sanitized} \
exec "$runner" "$@"
