# ABI tests: softgl's public headers and entry points against the system's
# Mesa headers, and the GetProcAddress table's weak references.
#
#   abi_header_check      compile-time check: our gl.h/glext.h/glx.h/osmesa.h
#                         and the system ones in one translation unit; any
#                         difference in a prototype, typedef or value stops
#                         the build. The test runs it to prove it compared
#                         something (tools/gen_headers.py, write_abi_check).
#   abi_header_coverage   every function our headers declare must also be
#                         declared by the system headers (else the check
#                         above could not have compared it).
#   abi.detects_mismatch  breaks copies of our headers one way at a time and
#                         requires the check to reject each (mutation_test.py).
#   abi_api_sources_system_headers
#                         the library's entry-point sources (SOFTGL_API_SOURCES
#                         from src/) compiled against the SYSTEM headers, so a
#                         definition that disagrees with Mesa's prototype is an
#                         error.
#   abi_proc_table_test   the weak references of src/api/proc_table.c on a real
#                         shared-library link (see proc_table_test.cpp).
find_package(Python3 REQUIRED COMPONENTS Interpreter)

get_filename_component(SGL_ABI_ROOT ${CMAKE_CURRENT_SOURCE_DIR}/../.. ABSOLUTE)
set(SGL_ABI_HEADERS_DIR ${SGL_ABI_ROOT}/include/GL)
set(SGL_ABI_HEADERS
    ${SGL_ABI_HEADERS_DIR}/gl.h ${SGL_ABI_HEADERS_DIR}/glext.h
    ${SGL_ABI_HEADERS_DIR}/glx.h ${SGL_ABI_HEADERS_DIR}/osmesa.h)
set(SGL_GEN_HEADERS ${SGL_ABI_ROOT}/tools/gen_headers.py)

# --- 1. our headers against the system headers ---------------------------------
set(SGL_ABI_CHECK_C ${CMAKE_CURRENT_BINARY_DIR}/abi_check.c)
set(SGL_ABI_COVERAGE_C ${CMAKE_CURRENT_BINARY_DIR}/abi_coverage.c)
add_custom_command(
  OUTPUT ${SGL_ABI_CHECK_C} ${SGL_ABI_COVERAGE_C}
  COMMAND ${Python3_EXECUTABLE} ${SGL_GEN_HEADERS}
          --abi-check ${SGL_ABI_CHECK_C} --abi-coverage ${SGL_ABI_COVERAGE_C}
          --headers-dir ${SGL_ABI_HEADERS_DIR}
  DEPENDS ${SGL_ABI_HEADERS} ${SGL_GEN_HEADERS}
  COMMENT "Generating the GL/GLX/OSMesa header ABI check")

# No include directories on purpose: <GL/...> must be the system's headers;
# ours are included by absolute path inside the generated file.
add_executable(abi_header_check ${SGL_ABI_CHECK_C})
add_library(abi_header_coverage OBJECT ${SGL_ABI_COVERAGE_C})
add_test(NAME abi.headers COMMAND abi_header_check -v)

add_test(NAME abi.detects_mismatch
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/mutation_test.py
          ${CMAKE_C_COMPILER} ${SGL_GEN_HEADERS} ${SGL_ABI_HEADERS_DIR}
          ${CMAKE_CURRENT_BINARY_DIR}/mutations)

# Our headers must also be valid C++ (extern "C", no C-only constructs).
add_library(abi_headers_cxx OBJECT headers_cxx.cpp)
target_include_directories(abi_headers_cxx PRIVATE ${SGL_ABI_ROOT}/include)

# --- 2. the library's entry points against the system headers ----------------
# src/CMakeLists.txt exports SOFTGL_API_SOURCES (absolute paths of the gl_*.c
# entry-point files) and SOFTGL_INTERNAL_INCLUDE (src/). Only src/ is on the
# include path, so #include <GL/gl.h> inside those sources and their internal
# headers finds the system's Mesa headers, and every entry point softgl
# defines is checked against Mesa's declaration of it.
if(SOFTGL_API_SOURCES AND SOFTGL_INTERNAL_INCLUDE)
  add_library(abi_api_sources_system_headers OBJECT ${SOFTGL_API_SOURCES})
  target_include_directories(abi_api_sources_system_headers PRIVATE ${SOFTGL_INTERNAL_INCLUDE})
  target_compile_definitions(abi_api_sources_system_headers PRIVATE
    GL_GLEXT_PROTOTYPES GLX_GLXEXT_PROTOTYPES)
  target_compile_options(abi_api_sources_system_headers PRIVATE -fvisibility=hidden)
  # Mesa's headers spell a few parameters as arrays (const GLfloat m[16])
  # where the registry, and so our headers, say pointer; the types are the
  # same, only GCC's -Warray-parameter notices the spelling.
  include(CheckCCompilerFlag)
  check_c_compiler_flag(-Wno-array-parameter SGL_HAVE_WNO_ARRAY_PARAMETER)
  if(SGL_HAVE_WNO_ARRAY_PARAMETER)
    target_compile_options(abi_api_sources_system_headers PRIVATE -Wno-array-parameter)
  endif()
  # The objects are built with everything else, so a mismatch fails the
  # build; the test repeats that build for a ctest-only run.
  add_test(NAME abi.api_sources
    COMMAND ${CMAKE_COMMAND} --build ${CMAKE_BINARY_DIR}
            --target abi_api_sources_system_headers)
else()
  message(STATUS "tests/abi: SOFTGL_API_SOURCES not set, entry-point ABI check skipped")
endif()

# --- 3. the GetProcAddress table ------------------------------------------------
# Two throw-away shared libraries built exactly like libsoftgl (hidden by
# default, --no-undefined, -Bsymbolic-functions) around the real generated
# src/api/proc_table.c: one defines every entry point as an empty stub, one
# defines only glClear and glActiveTexture.
set(SGL_PROC_TABLE_C ${SGL_ABI_ROOT}/src/api/proc_table.c)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${SGL_PROC_TABLE_C})
file(STRINGS ${SGL_PROC_TABLE_C} SGL_PROC_DECLS
     REGEX "^extern void [A-Za-z0-9_]+\\(void\\) SGL_WEAK_REF;$")
set(SGL_STUBS "/* generated from src/api/proc_table.c by tests/abi/CMakeLists.txt */\n")
set(SGL_NAMES "/* generated from src/api/proc_table.c by tests/abi/CMakeLists.txt */\n")
foreach(decl ${SGL_PROC_DECLS})
  string(REGEX REPLACE "^extern void ([A-Za-z0-9_]+).*$" "\\1" fn "${decl}")
  string(APPEND SGL_STUBS "__attribute__((visibility(\"default\"))) void ${fn}(void) {}\n")
  string(APPEND SGL_NAMES "\"${fn}\",\n")
endforeach()
list(LENGTH SGL_PROC_DECLS SGL_PROC_COUNT)
if(SGL_PROC_COUNT LESS 700)
  message(FATAL_ERROR "tests/abi: only ${SGL_PROC_COUNT} entries found in ${SGL_PROC_TABLE_C}")
endif()
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/proc_stubs_all.c "${SGL_STUBS}")
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/proc_names.inc "${SGL_NAMES}")

foreach(variant all few)
  if(variant STREQUAL "all")
    set(stubs ${CMAKE_CURRENT_BINARY_DIR}/proc_stubs_all.c)
  else()
    set(stubs ${CMAKE_CURRENT_SOURCE_DIR}/proc_stubs_few.c)
  endif()
  set(lib abi_proctab_${variant})
  add_library(${lib} SHARED ${SGL_PROC_TABLE_C} ${stubs} proc_test_export.c)
  target_include_directories(${lib} PRIVATE ${SGL_ABI_ROOT}/src/api)
  target_compile_options(${lib} PRIVATE -fvisibility=hidden)
  target_link_options(${lib} PRIVATE -Wl,--no-undefined -Wl,-Bsymbolic-functions)
  # Keep these out of build/lib, where the drop-in libraries live.
  set_target_properties(${lib} PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
endforeach()

add_executable(abi_proc_table_test proc_table_test.cpp)
target_include_directories(abi_proc_table_test PRIVATE ${CMAKE_CURRENT_BINARY_DIR})
target_link_libraries(abi_proc_table_test PRIVATE GTest::gtest_main ${CMAKE_DL_LIBS})
target_compile_definitions(abi_proc_table_test PRIVATE
  SGL_PROCTAB_ALL="$<TARGET_FILE:abi_proctab_all>"
  SGL_PROCTAB_FEW="$<TARGET_FILE:abi_proctab_few>")
# The test executable exports glBegin/glVertex3f of its own (as an
# application might) to show the table never binds to them.
set_target_properties(abi_proc_table_test PROPERTIES ENABLE_EXPORTS ON)
add_dependencies(abi_proc_table_test abi_proctab_all abi_proctab_few)
gtest_discover_tests(abi_proc_table_test TEST_PREFIX abi.)

# --- 4. libGLESv1_CM.so.1 ------------------------------------------------------
# Its exports are the OpenGL ES 1.1 library ABI (src/api/gles1_exports.txt,
# the same names as the system's glvnd libGLESv1_CM.so.1) and each resolves
# in libsoftgl.so.0 (gles1_exports_test.py). The ES sources themselves are
# compiled against Khronos' GLES/gl.h and GLES/glext.h in the library's own
# build (src/CMakeLists.txt), which checks every ES prototype.
find_library(SGL_SYSTEM_GLES1 NAMES libGLESv1_CM.so.1 GLESv1_CM)
set(SGL_GLES1_SYSTEM_ARG "")
if(SGL_SYSTEM_GLES1)
  set(SGL_GLES1_SYSTEM_ARG ${SGL_SYSTEM_GLES1})
endif()
add_test(NAME abi.gles1_exports
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/gles1_exports_test.py ${CMAKE_NM}
          ${SGL_ABI_ROOT}/src/api/gles1_exports.txt ${SOFTGL_LIB_DIR} ${SGL_GLES1_SYSTEM_ARG})

# --- 5. libGLESv2.so.2 ---------------------------------------------------------
# Its exports are the OpenGL ES 2.0 commands (src/api/gles2_exports.txt, all
# in the system's glvnd libGLESv2.so.2, which has ES 3.x too), each defined
# in libsoftgl.so.0 (gles2_exports_test.py, docs/GLES2.md).
find_library(SGL_SYSTEM_GLES2 NAMES libGLESv2.so.2 GLESv2)
set(SGL_GLES2_SYSTEM_ARG "")
if(SGL_SYSTEM_GLES2)
  set(SGL_GLES2_SYSTEM_ARG ${SGL_SYSTEM_GLES2})
endif()
add_test(NAME abi.gles2_exports
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/gles2_exports_test.py ${CMAKE_NM}
          ${SGL_ABI_ROOT}/src/api/gles2_exports.txt ${SOFTGL_LIB_DIR} ${SGL_GLES2_SYSTEM_ARG})
