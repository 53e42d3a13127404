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

# Fragment shaders from GLSL source through the GL API (needs glsl-link,
# glsl-lower and glsl-builtins).
add_executable(shader_fragment_glsl_tests fragment_glsl_test.cpp)
target_link_libraries(shader_fragment_glsl_tests PRIVATE softgl_internal GTest::gtest_main)
target_include_directories(shader_fragment_glsl_tests PRIVATE ${CMAKE_SOURCE_DIR}/tests/common)
gtest_discover_tests(shader_fragment_glsl_tests DISCOVERY_TIMEOUT 60)

# The rasterizer threads change nothing with shaders either: the scene of
# shader_threads_scene.c (its shaded triangles binned, raster/bin_shade.h)
# byte-identical with 1, 2, 4 and 8 threads, and with fragment/'s general
# path on the calling thread.
add_executable(shader_threads_scene shader_threads_scene.c)
target_link_libraries(shader_threads_scene PRIVATE softgl_internal)
add_test(NAME shader.threads_identical
         COMMAND sh -c "for t in 1 2 4 8; do SOFTGL_THREADS=$t \"$1\" \"$2.t$t\" || exit 1; done && SOFTGL_THREADS=1 \"$1\" \"$2.general\" general && for f in t2 t4 t8 general; do cmp \"$2.t1\" \"$2.$f\" || exit 1; done"
                 sh $<TARGET_FILE:shader_threads_scene> ${CMAKE_CURRENT_BINARY_DIR}/shader_threads_scene.raw)

# The GLSL built-in functions from source through glLinkProgram and both
# pipelines, against fixed function (builtin_pipeline_test.cpp).
add_executable(shader_builtin_tests builtin_pipeline_test.cpp)
target_link_libraries(shader_builtin_tests PRIVATE softgl_internal GTest::gtest_main)
target_include_directories(shader_builtin_tests PRIVATE ${CMAKE_SOURCE_DIR}/tests/common)
gtest_discover_tests(shader_builtin_tests DISCOVERY_TIMEOUT 60)
