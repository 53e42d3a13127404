# Evaluators, feedback and selection (GL 2.1 spec 5.1-5.3).
#
# eval_tests: unit tests on the hidden sgl_* functions and the gl* entry
# points of a context without a framebuffer (state, errors, hand-computed
# Bernstein evaluations, feedback and selection buffers).
add_executable(eval_tests eval_math_test.cpp eval_api_test.cpp feedback_test.cpp)
target_link_libraries(eval_tests PRIVATE softgl_internal GTest::gtest_main)
gtest_discover_tests(eval_tests)

# eval_mesa_test: eval_probe.c is a plain client of the SYSTEM GL/OSMesa
# headers linked with -l:libOSMesa.so.8 and no rpath, so LD_LIBRARY_PATH
# alone picks Mesa (unset) or softgl (build/lib); the runner spawns both.
add_executable(eval_probe eval_probe.c ${CMAKE_SOURCE_DIR}/tests/ref/sgl_maps.c)
set_property(TARGET eval_probe PROPERTY INCLUDE_DIRECTORIES "${CMAKE_SOURCE_DIR}/tests/ref")
target_compile_definitions(eval_probe PRIVATE SYSTEM_LIBGLU="${SOFTGL_MESA_GLU}")
set_target_properties(eval_probe PROPERTIES SKIP_BUILD_RPATH TRUE INSTALL_RPATH "" BUILD_WITH_INSTALL_RPATH FALSE)
target_link_libraries(eval_probe PRIVATE -l:libOSMesa.so.8 m ${CMAKE_DL_LIBS})
target_link_options(eval_probe PRIVATE -Wl,--disable-new-dtags)

add_executable(eval_mesa_test eval_mesa_test.cpp)
target_link_libraries(eval_mesa_test PRIVATE GTest::gtest_main)
target_compile_definitions(eval_mesa_test PRIVATE
  EVAL_PROBE="$<TARGET_FILE:eval_probe>"
  EVAL_LIB_DIR="${SOFTGL_LIB_DIR}"
  EVAL_MESA_OSMESA="${SOFTGL_MESA_OSMESA}"
  EVAL_OUT_DIR="${CMAKE_CURRENT_BINARY_DIR}")
add_dependencies(eval_mesa_test eval_probe)
if(TARGET softgl)
  add_dependencies(eval_mesa_test softgl)
endif()
gtest_discover_tests(eval_mesa_test PROPERTIES LABELS "ref")
