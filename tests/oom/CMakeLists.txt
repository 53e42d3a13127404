# Out-of-memory behaviour under a real address-space limit (RLIMIT_AS):
# display lists, texture images, framebuffer resize. Not in the sanitizer
# build (tests/CMakeLists.txt): ASan reserves far more address space.
add_executable(oom_tests oom_test.cpp)
target_link_libraries(oom_tests PRIVATE softgl_internal GTest::gtest_main)
target_include_directories(oom_tests PRIVATE ${CMAKE_SOURCE_DIR}/tests/common)
gtest_discover_tests(oom_tests PROPERTIES LABELS oom TIMEOUT 300)
