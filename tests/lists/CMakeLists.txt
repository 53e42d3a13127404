# Display lists (GL 2.1 spec 5.4): unit tests on the internal library, and
# rendered scenes (display-list gears, bitmap text, pixel rectangles,
# compiled vertex arrays) against Mesa in separate processes.
add_executable(lists_tests lists_test.cpp)
target_link_libraries(lists_tests PRIVATE softgl_internal GTest::gtest_main)
gtest_discover_tests(lists_tests)

# Mesa's libOSMesa.so.8 is found in tests/CMakeLists.txt.
set(LISTS_SYSTEM_OSMESA "${SOFTGL_MESA_OSMESA}")
if(LISTS_SYSTEM_OSMESA)
  # Linked against the system libOSMesa.so.8 by soname; which library runs
  # is chosen with LD_LIBRARY_PATH (build/lib holds softgl's libOSMesa.so.8).
  add_executable(lists_ref_scenes ref_scenes.c)
  target_link_libraries(lists_ref_scenes PRIVATE ${LISTS_SYSTEM_OSMESA} m)
  add_executable(lists_ref_compare_test ref_compare_test.cpp)
  target_compile_definitions(lists_ref_compare_test PRIVATE
    REF_SCENES="$<TARGET_FILE:lists_ref_scenes>" SGL_LIB_DIR="${CMAKE_BINARY_DIR}/lib"
    REF_OUT="${CMAKE_CURRENT_BINARY_DIR}/ref_out")
  target_link_libraries(lists_ref_compare_test PRIVATE GTest::gtest_main)
  add_dependencies(lists_ref_compare_test lists_ref_scenes softgl)
  gtest_discover_tests(lists_ref_compare_test TEST_PREFIX lists.vs_mesa.)
else()
  message(STATUS "tests/lists: no system libOSMesa.so.8, Mesa comparison skipped")
endif()

# The implementations behind SGL_API are checked against the registry's
# prototypes (declared in src/api/dlist_wrap.h): the same source with a
# wrong parameter type must not compile, and with the right one must.
get_filename_component(LISTS_SRC_DIR ${CMAKE_CURRENT_SOURCE_DIR}/../../src ABSOLUTE)
foreach(variant right wrong)
  add_library(lists_impl_${variant} OBJECT EXCLUDE_FROM_ALL impl_prototype.c)
  target_include_directories(lists_impl_${variant} PRIVATE ${LISTS_SRC_DIR})
  target_compile_options(lists_impl_${variant} PRIVATE -fvisibility=hidden)
  if(variant STREQUAL "wrong")
    target_compile_definitions(lists_impl_${variant} PRIVATE SGL_WRONG_PROTOTYPE)
  endif()
endforeach()
add_test(NAME lists.impl_prototype_right
  COMMAND ${CMAKE_COMMAND} --build ${CMAKE_BINARY_DIR} --target lists_impl_right)
# Not WILL_FAIL, which any build error would satisfy: the compiler must
# reject the definition for the one reason under test, its prototype
# conflicting with the declaration of sgl_impl_glVertex3f (C11 6.7p4).
add_test(NAME lists.impl_prototype_wrong
  COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${CMAKE_BINARY_DIR} -DTARGET=lists_impl_wrong
          "-DEXPECT=error: conflicting types for [^A-Za-z0-9_]*sgl_impl_glVertex3f[^A-Za-z0-9_]"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_build_error.cmake)
