# Each test area lives in its own folder with its own CMakeLists.txt; a folder
# is picked up as soon as it exists, so areas can be worked on independently.
# GoogleTest comes with the test set-up (tools/setup-deps.sh test); without
# it the library and the main job still configure and build, and the suite
# is one failing test that says what is missing.
find_package(GTest)
if(NOT GTest_FOUND)
  message(WARNING "GoogleTest not found: the test suite is not built (tools/setup-deps.sh test installs it)")
  add_test(NAME googletest_missing COMMAND sh -c "echo 'GoogleTest was not found when configuring; run tools/setup-deps.sh test'; exit 1")
  return()
endif()
include(GoogleTest)

# Mesa, the reference: its libraries where the dynamic loader finds them
# (ldconfig's cache, then CMake's system library directories), never
# softgl's build tree. Every test area uses these instead of a path of its
# own; a missing one is a failing test, not a silently smaller suite.
function(softgl_find_system_lib var soname)
  set(found "")
  find_program(SOFTGL_LDCONFIG ldconfig PATHS /sbin /usr/sbin)
  if(SOFTGL_LDCONFIG)
    execute_process(COMMAND ${SOFTGL_LDCONFIG} -p OUTPUT_VARIABLE cache ERROR_QUIET)
    string(REGEX MATCH "[\t ]${soname} \\([^)]*x86-64[^)]*\\) => ([^\n]+)" m "${cache}")
    if(NOT m)
      string(REGEX MATCH "[\t ]${soname} \\([^)]*\\) => ([^\n]+)" m "${cache}")
    endif()
    if(m)
      set(found ${CMAKE_MATCH_1})
    endif()
  endif()
  if(NOT found)
    find_library(${var}_FIND NAMES ${soname} NO_CMAKE_PATH NO_CMAKE_ENVIRONMENT_PATH)
    if(${var}_FIND)
      set(found ${${var}_FIND})
    endif()
  endif()
  if(found)
    get_filename_component(found ${found} REALPATH)
    set(${var} ${found} PARENT_SCOPE)
  else()
    set(${var} "" PARENT_SCOPE)
    message(WARNING "Mesa's ${soname} not found: the tests that compare with it will fail "
                    "(tools/setup-deps.sh test installs it)")
    add_test(NAME mesa_reference.${soname} COMMAND sh -c "echo 'Mesa ${soname} was not found when configuring; run tools/setup-deps.sh test'; exit 1")
  endif()
endfunction()
softgl_find_system_lib(SOFTGL_MESA_OSMESA libOSMesa.so.8)
softgl_find_system_lib(SOFTGL_MESA_GL libGL.so.1)
softgl_find_system_lib(SOFTGL_MESA_GLU libGLU.so.1)
softgl_find_system_lib(SOFTGL_MESA_EGL libEGL.so.1)
message(STATUS "Mesa reference: ${SOFTGL_MESA_OSMESA} ${SOFTGL_MESA_GL} ${SOFTGL_MESA_GLU}")

# In the sanitizer build (SOFTGL_SANITIZE=ON) only the areas whose tests
# run softgl inside their own instrumented process are built: a test that
# starts an uninstrumented program (Mesa reference runs, X clients, Python)
# cannot load an ASan-built libsoftgl.
set(SOFTGL_SANITIZER_AREAS pipeline api light lists pixels eval texture course fuzz glsl hsr shader)

file(GLOB SOFTGL_TEST_AREAS LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(area ${SOFTGL_TEST_AREAS})
  get_filename_component(area_name ${area} NAME)
  if(SOFTGL_SANITIZE AND NOT area_name IN_LIST SOFTGL_SANITIZER_AREAS)
    continue()
  endif()
  if(IS_DIRECTORY ${area} AND EXISTS ${area}/CMakeLists.txt)
    add_subdirectory(${area})
  endif()
endforeach()
