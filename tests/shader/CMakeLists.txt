# Running GLSL programs in the pipeline (issue 9): the vertex stage with
# hand-built IR (vertex_program_test.cpp) and from GLSL through the GL API
# (vertex_shader_gl_test.cpp), on OSMesa contexts of the internal library
# (no Mesa involved).
add_executable(shader_vertex_tests vertex_program_test.cpp vertex_shader_gl_test.cpp)
target_link_libraries(shader_vertex_tests PRIVATE softgl_internal GTest::gtest_main)
target_include_directories(shader_vertex_tests PRIVATE ${CMAKE_SOURCE_DIR}/tests/common)
gtest_discover_tests(shader_vertex_tests DISCOVERY_TIMEOUT 60)

# The fragment stage with hand-built IR (fragment_program_test.cpp).
add_executable(shader_fragment_tests fragment_program_test.cpp)
target_link_libraries(shader_fragment_tests PRIVATE softgl_internal GTest::gtest_main)
target_include_directories(shader_fragment_tests PRIVATE ${CMAKE_SOURCE_DIR}/tests/common)
gtest_discover_tests(shader_fragment_tests DISCOVERY_TIMEOUT 60)
