# Generated sources: include/GL/gl.h, glext.h, glx.h, src/api/proc_table.c,
# dlist_wrap.h and dlist_record.c are produced by tools/regen.sh from the
# vendored registry in third_party/khronos/ and checked in.
#
#   generated.up_to_date     regenerates them all into the build tree and
#                            diffs against the checked-in files; any drift
#                            fails with a unified diff (check_generated.py).
#   generated.detects_drift  breaks copies of the checked-in files one way at
#                            a time and requires the check above to fail on
#                            each (detects_drift.py).
#
# Nothing here is built: both tests only run Python (standard library).
find_package(Python3 REQUIRED COMPONENTS Interpreter)

get_filename_component(SGL_GEN_ROOT ${CMAKE_CURRENT_SOURCE_DIR}/../.. ABSOLUTE)

add_test(NAME generated.up_to_date
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_generated.py
          --root ${SGL_GEN_ROOT} --out ${CMAKE_CURRENT_BINARY_DIR}/regen
          --python ${Python3_EXECUTABLE})

add_test(NAME generated.detects_drift
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/detects_drift.py
          --root ${SGL_GEN_ROOT} --work ${CMAKE_CURRENT_BINARY_DIR}/drift
          --python ${Python3_EXECUTABLE})

# Separate scratch directories, so the two may run in parallel.
set_tests_properties(generated.up_to_date generated.detects_drift
  PROPERTIES LABELS generated)
