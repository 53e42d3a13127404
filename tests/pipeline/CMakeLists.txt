# Unit tests of the geometry and raster stages, through the public API on
# an OSMesa context of the static library (no Mesa involved).
add_executable(pipeline_tests
  fill_convention_test.cpp clip_test.cpp assembly_test.cpp line_test.cpp robustness_test.cpp
  accum_stipple_test.cpp formats_test.cpp)
target_link_libraries(pipeline_tests PRIVATE softgl_internal GTest::gtest_main)
target_include_directories(pipeline_tests PRIVATE ${CMAKE_SOURCE_DIR}/tests/common)
gtest_discover_tests(pipeline_tests DISCOVERY_TIMEOUT 60)

# The binned scene of threads_scene.c (static library, no Mesa).
add_executable(threads_scene threads_scene.c)
target_link_libraries(threads_scene PRIVATE softgl_internal)
# The pool does not spin while the application sleeps.
add_executable(idle_pool idle_pool.c)
target_link_libraries(idle_pool PRIVATE softgl_internal)
add_test(NAME pipeline.idle_pool COMMAND idle_pool)
set_tests_properties(pipeline.idle_pool PROPERTIES ENVIRONMENT SOFTGL_THREADS=4)
if(TARGET softgl_course)
  add_test(NAME pipeline.threads_identical
           COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/threads_identical.sh $<TARGET_FILE:softgl_course>
                   $<TARGET_FILE:threads_scene> ${CMAKE_CURRENT_BINARY_DIR}/threads_out)
endif()
