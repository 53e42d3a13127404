# piglit, the conformance suite Mesa is tested with, on softgl: the GL 1.0-1.5
# groups and their extensions (groups_gl1x.txt), one test per process under
# a private Xvfb without GLX, each result checked against expected_gl1x.txt.
# The list changes only with the change that explains it (run_piglit.py
# --record). Run alone: it uses both cores itself.
find_package(Python3 COMPONENTS Interpreter REQUIRED)
add_test(NAME piglit.gl1x
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/run_piglit.py
          --libdir ${SOFTGL_LIB_DIR}
          --groups ${CMAKE_CURRENT_SOURCE_DIR}/groups_gl1x.txt
          --expected ${CMAKE_CURRENT_SOURCE_DIR}/expected_gl1x.txt
          --out ${CMAKE_CURRENT_BINARY_DIR}/gl1x)
set_tests_properties(piglit.gl1x PROPERTIES LABELS piglit SKIP_RETURN_CODE 77 RUN_SERIAL ON TIMEOUT 900)
