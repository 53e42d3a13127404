# Texturing (GL 2.1 spec 3.8): API/state unit tests on the internal library,
# and textured scenes compared with Mesa llvmpipe (tex_probe run twice:
# LD_LIBRARY_PATH = softgl's lib dir, then unset).
add_executable(texture_tests texture_api_test.cpp texture_cube_depth_test.cpp texture_compress_test.cpp
  texture_srgb_test.cpp texture_rect_test.cpp)
target_link_libraries(texture_tests PRIVATE softgl_internal GTest::gtest_main)
target_include_directories(texture_tests PRIVATE ${CMAKE_SOURCE_DIR}/tests/common)
gtest_discover_tests(texture_tests)

# Mesa's libOSMesa.so.8 is found in tests/CMakeLists.txt.
if(SOFTGL_MESA_OSMESA)
  # System headers and the system libOSMesa.so.8 by soname, no rpath: which
  # library runs is decided by LD_LIBRARY_PATH alone.
  add_executable(tex_probe tex_probe.c ${CMAKE_SOURCE_DIR}/tests/ref/sgl_maps.c)
  target_include_directories(tex_probe BEFORE PRIVATE /usr/include ${CMAKE_SOURCE_DIR}/tests/ref)
  target_link_libraries(tex_probe PRIVATE -l:libOSMesa.so.8 m)
  set_target_properties(tex_probe PROPERTIES SKIP_BUILD_RPATH ON)
  add_executable(tex_ref_test tex_ref_test.cpp)
  target_compile_definitions(tex_ref_test PRIVATE TEX_PROBE="$<TARGET_FILE:tex_probe>"
                             SOFTGL_LIB_DIR="${SOFTGL_LIB_DIR}" TEX_MESA_OSMESA="${SOFTGL_MESA_OSMESA}" TEX_OUT_DIR="${CMAKE_CURRENT_BINARY_DIR}")
  target_link_libraries(tex_ref_test PRIVATE GTest::gtest_main)
  target_include_directories(tex_ref_test PRIVATE ${CMAKE_SOURCE_DIR}/tests/common)
  add_dependencies(tex_ref_test tex_probe softgl)
  add_test(NAME texture_vs_mesa COMMAND tex_ref_test)
endif()
