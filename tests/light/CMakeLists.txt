# Unit tests of the lighting equation, materials, fog and clip-plane state
# (issue 3): hand-computed cases against the hidden sgl_* functions and the
# gl* entry points on a context with no framebuffer.
add_executable(light_tests light_equation_test.cpp light_api_test.cpp fog_clip_test.cpp)
target_link_libraries(light_tests PRIVATE softgl_internal GTest::gtest_main)
gtest_discover_tests(light_tests)

# Per-vertex lighting against Mesa's feedback mode on random states: one
# probe source built as a plain system-Mesa OSMesa client and as a softgl
# internal-API program (see feedback_probe.c).
# Mesa's libOSMesa.so.8 is found in tests/CMakeLists.txt.
if(SOFTGL_MESA_OSMESA)
  add_executable(light_fb_mesa feedback_probe.c ${CMAKE_SOURCE_DIR}/tests/ref/sgl_maps.c)
  target_include_directories(light_fb_mesa PRIVATE ${CMAKE_SOURCE_DIR}/tests/ref)
  target_compile_definitions(light_fb_mesa PRIVATE USE_MESA)
  target_link_libraries(light_fb_mesa PRIVATE ${SOFTGL_MESA_OSMESA} m)
  add_executable(light_fb_sgl feedback_probe.c)
  target_link_libraries(light_fb_sgl PRIVATE softgl_internal m)
  add_executable(light_feedback_test light_feedback_test.cpp)
  target_compile_definitions(light_feedback_test PRIVATE
    LIGHT_FB_MESA="$<TARGET_FILE:light_fb_mesa>" LIGHT_FB_SGL="$<TARGET_FILE:light_fb_sgl>")
  target_link_libraries(light_feedback_test PRIVATE GTest::gtest_main)
  add_dependencies(light_feedback_test light_fb_mesa light_fb_sgl)
  add_test(NAME light_feedback_vs_mesa COMMAND light_feedback_test)
endif()
