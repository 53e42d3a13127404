# The pipeline inspector (SOFTGL_TRACE, docs/INSPECTOR.md): the recorder's
# records on the static library, then the end to end run -- the course's
# transformed-triangle figure traced, softgl-inspect's page, loaded in
# headless Chromium (tests/trace/DEPENDENCIES).
add_executable(trace_tests trace_test.cpp)
target_link_libraries(trace_tests PRIVATE softgl_internal GTest::gtest_main)
target_include_directories(trace_tests PRIVATE ${CMAKE_SOURCE_DIR}/tests/common)
gtest_discover_tests(trace_tests TEST_PREFIX trace. DISCOVERY_TIMEOUT 60)

find_package(Python3 COMPONENTS Interpreter)
if(NOT SOFTGL_SANITIZE AND Python3_Interpreter_FOUND AND TARGET softgl_course)
  add_test(NAME trace.inspector_page
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/inspector_page_test.py
            $<TARGET_FILE:softgl_course> ${CMAKE_SOURCE_DIR}/tools/softgl-inspect ${CMAKE_CURRENT_BINARY_DIR}/page)
  set_tests_properties(trace.inspector_page PROPERTIES TIMEOUT 300)
endif()
