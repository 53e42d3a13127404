# Unit tests of the lighting equation, materials, fog and clip-plane state
# (issue 3): hand-computed cases against the hidden sgl_* functions and the
# gl* entry points on a context with no framebuffer.
add_executable(light_tests light_equation_test.cpp light_api_test.cpp fog_clip_test.cpp)
target_link_libraries(light_tests PRIVATE softgl_internal GTest::gtest_main)
gtest_discover_tests(light_tests)
