# cmake -DBUILD_DIR=<dir> -DTARGET=<target> -DEXPECT=<regex> -P expect_build_error.cmake
#
# Builds TARGET, which must fail, and with the diagnostic EXPECT: a build
# that fails for any other reason (a missing header, a syntax error, a
# broken build directory) is not the check working, and fails this test.
foreach(v BUILD_DIR TARGET EXPECT)
  if(NOT DEFINED ${v})
    message(FATAL_ERROR "expect_build_error.cmake: ${v} not set")
  endif()
endforeach()
execute_process(COMMAND ${CMAKE_COMMAND} --build ${BUILD_DIR} --target ${TARGET}
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
if(rc EQUAL 0)
  message(FATAL_ERROR "${TARGET} built, but it must not compile:\n${out}")
endif()
if(NOT out MATCHES "${EXPECT}")
  message(FATAL_ERROR "${TARGET} failed to build, but without the expected diagnostic /${EXPECT}/:\n${out}")
endif()
message(STATUS "${TARGET} failed to build as expected, with /${EXPECT}/")
