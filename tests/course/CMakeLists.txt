# Tests of the course module (src/course, include/softgl/course.h): the
# Part II algorithms of the course notes against hand-computed results,
# their defining properties, each other, and softgl's GL rasterizer.
#
# Part of the tree (tests/CMakeLists.txt adds this folder); also builds
# standalone against an existing build directory, handy when another
# area of the tree does not configure:
#   cmake -S tests/course -B /tmp/course-tests -DSOFTGL_BUILD_DIR=$PWD/build-course
if(CMAKE_SOURCE_DIR STREQUAL CMAKE_CURRENT_SOURCE_DIR)
  cmake_minimum_required(VERSION 3.16)
  project(softgl_course_tests LANGUAGES C CXX)
  set(CMAKE_CXX_STANDARD 17)
  add_compile_options(-Wall -Wextra)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  find_package(X11 REQUIRED)
  get_filename_component(SGL_ROOT ${CMAKE_CURRENT_SOURCE_DIR}/../.. ABSOLUTE)
  add_library(softgl_internal STATIC IMPORTED)
  set_target_properties(softgl_internal PROPERTIES
    IMPORTED_LOCATION ${SOFTGL_BUILD_DIR}/archive/libsoftgl_internal.a
    INTERFACE_INCLUDE_DIRECTORIES "${SGL_ROOT}/include;${SGL_ROOT}/src"
    INTERFACE_LINK_LIBRARIES "m;${X11_LIBRARIES};${X11_Xext_LIB};pthread")
endif()

add_executable(course_tests
  lines_test.cpp circle_test.cpp flood_fill_test.cpp polygon_fill_test.cpp
  colour_test.cpp hsr_test.cpp trace_test.cpp)
# softgl_internal: the same objects as libsoftgl.so, including OSMesa, so the
# GL comparison runs softgl's own rasterizer in this process.
target_link_libraries(course_tests PRIVATE softgl_internal GTest::gtest_main)
gtest_discover_tests(course_tests TEST_PREFIX course. DISCOVERY_MODE PRE_TEST)
