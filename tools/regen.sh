#!/bin/sh
# Regenerate every generated source of softgl from the vendored Khronos
# registry (third_party/khronos/gl.xml, glx.xml):
#
#   include/GL/gl.h, glext.h, glx.h        tools/gen_headers.py
#   src/api/proc_table.c                   tools/gen_proc_table.py
#   src/api/dlist_wrap.h, dlist_record.c   tools/gen_dlist.py
#
# Usage:
#   tools/regen.sh            rewrite the files in the source tree
#   tools/regen.sh OUTDIR     write them under OUTDIR with the same relative
#                             paths (OUTDIR/include/GL/gl.h, ...), leaving the
#                             tree alone; tests/generated diffs that against
#                             the checked-in files.
#
# PYTHON selects the interpreter (default python3). The generators use the
# Python standard library only.
set -eu

tools=$(cd "$(dirname "$0")" && pwd)
root=$(dirname "$tools")
out=${1:-$root}
py=${PYTHON:-python3}

"$py" "$tools/gen_headers.py" --outdir "$out/include/GL"
"$py" "$tools/gen_proc_table.py" --out "$out/src/api/proc_table.c"
"$py" "$tools/gen_dlist.py" --outdir "$out/src/api"
