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

# Frames of a real X client end at glXSwapBuffers: unmodified glxgears
# (mesa-utils) traced at its third frame, under tests/glx's private Xvfb.
find_program(TRACE_GLXGEARS glxgears)
if(NOT SOFTGL_SANITIZE AND Python3_Interpreter_FOUND AND TRACE_GLXGEARS)
  set(trace_file ${CMAKE_CURRENT_BINARY_DIR}/glxgears_trace.json)
  add_test(NAME trace.glxgears_swap
    COMMAND ${CMAKE_SOURCE_DIR}/tests/glx/run_x.sh --softgl ${SOFTGL_LIB_DIR} --need ${TRACE_GLXGEARS} --wait
            --env SOFTGL_TRACE=${trace_file} --env SOFTGL_TRACE_FRAMES=2
            -- sh -c "rm -f ${trace_file} && (timeout -s INT 5 ${TRACE_GLXGEARS} || test $? = 124) && ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_trace_file.py ${trace_file} 2 100")
  set_tests_properties(trace.glxgears_swap PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 120)
endif()
