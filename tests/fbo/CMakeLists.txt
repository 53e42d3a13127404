# Framebuffer objects (EXT_framebuffer_object, EXT_packed_depth_stencil,
# EXT_framebuffer_blit; api/gl_framebuffer.c): state, completeness, errors
# and rendering on the internal library, and rendering through FBOs
# compared with Mesa llvmpipe (fbo_probe run twice: LD_LIBRARY_PATH =
# softgl's lib dir, then unset).
add_executable(fbo_tests fbo_api_test.cpp)
target_link_libraries(fbo_tests PRIVATE softgl_internal GTest::gtest_main)
gtest_discover_tests(fbo_tests)

if(SOFTGL_MESA_OSMESA)
  add_executable(fbo_probe fbo_probe.c ${CMAKE_SOURCE_DIR}/tests/ref/sgl_maps.c)
  target_include_directories(fbo_probe BEFORE PRIVATE /usr/include ${CMAKE_SOURCE_DIR}/tests/ref)
  target_link_libraries(fbo_probe PRIVATE -l:libOSMesa.so.8 m)
  set_target_properties(fbo_probe PROPERTIES SKIP_BUILD_RPATH ON)
  add_executable(fbo_ref_test fbo_ref_test.cpp)
  target_compile_definitions(fbo_ref_test PRIVATE FBO_PROBE="$<TARGET_FILE:fbo_probe>"
                             SOFTGL_LIB_DIR="${SOFTGL_LIB_DIR}" FBO_MESA_OSMESA="${SOFTGL_MESA_OSMESA}" FBO_OUT_DIR="${CMAKE_CURRENT_BINARY_DIR}")
  target_link_libraries(fbo_ref_test PRIVATE GTest::gtest_main)
  target_include_directories(fbo_ref_test PRIVATE ${CMAKE_SOURCE_DIR}/tests/common)
  add_dependencies(fbo_ref_test fbo_probe softgl softgl_dropin_OSMesa)
  add_test(NAME fbo_vs_mesa COMMAND fbo_ref_test)
endif()
