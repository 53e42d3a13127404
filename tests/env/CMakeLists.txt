# Environment variables (src/common/env.c) and SOFTGL_DEBUG=1
# (src/common/gl_debug.c).
#
#   env_tests       the strict parsers and their stderr lines, in process
#                   (softgl_internal); SOFTGL_THREADS through the real
#                   thread pool in forked children.
#   debug_tests     runs debug_client, an OSMesa client linked with the
#                   shared libsoftgl (where the command name comes from the
#                   exported entry points on the stack), and the same client
#                   linked with the static softgl_internal (where it comes
#                   from the raising function's name), with and without
#                   SOFTGL_DEBUG, and reads its stderr.
add_executable(env_tests env_test.cpp threads_test.cpp)
target_link_libraries(env_tests PRIVATE softgl_internal GTest::gtest_main)
gtest_discover_tests(env_tests DISCOVERY_MODE PRE_TEST)

add_executable(env_debug_client debug_client.c)
target_link_libraries(env_debug_client PRIVATE softgl)
add_executable(env_debug_client_static debug_client.c)
target_link_libraries(env_debug_client_static PRIVATE softgl_internal)

add_executable(debug_tests debug_test.cpp)
target_link_libraries(debug_tests PRIVATE GTest::gtest_main)
target_compile_definitions(debug_tests PRIVATE
  SGL_DEBUG_CLIENT="$<TARGET_FILE:env_debug_client>"
  SGL_DEBUG_CLIENT_STATIC="$<TARGET_FILE:env_debug_client_static>")
add_dependencies(debug_tests env_debug_client env_debug_client_static)
gtest_discover_tests(debug_tests DISCOVERY_MODE PRE_TEST)
