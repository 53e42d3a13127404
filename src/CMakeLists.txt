# libsoftgl.so.0: the whole pipeline plus every window-system front end
# (OSMesa, GLX, EGL), and the course's Part II API (softgl_*). The drop-in names
# (libGL.so.1, libOSMesa.so.8, libGLX.so.0, libOpenGL.so.0, libEGL.so.1) are small ELF
# filter libraries on it (see cmake/gen_filter_stubs.cmake): each carries its
# standard SONAME, so programs linked against softgl record libGL.so.1 /
# libOSMesa.so.8 and run on Mesa too, and every symbol they export resolves
# in the one libsoftgl.so.0, so a process that loads several of them
# (PyOpenGL does; Debian's libGLU needs libOpenGL.so.0) has one GL state.
find_package(X11 REQUIRED)
# EGL (src/winsys/egl) is compiled against the system's Khronos headers.
find_path(SOFTGL_EGL_INCLUDE EGL/eglext.h)
if(NOT SOFTGL_EGL_INCLUDE)
  message(FATAL_ERROR "EGL/egl.h and EGL/eglext.h not found: install Debian's libegl-dev (tools/setup-deps.sh)")
endif()
# So are the OpenGL ES 1.1 sources (api/gles1_*.c): Khronos' GLES/gl.h and
# GLES/glext.h, whose prototypes check softgl's ES definitions.
find_path(SOFTGL_GLES_INCLUDE GLES/glext.h)
if(NOT SOFTGL_GLES_INCLUDE)
  message(FATAL_ERROR "GLES/gl.h and GLES/glext.h not found: install Debian's libgles-dev (tools/setup-deps.sh)")
endif()

file(GLOB_RECURSE SOFTGL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.c)
file(GLOB SOFTGL_API_SOURCES_LOCAL CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/api/gl_*.c)
set(SOFTGL_API_SOURCES ${SOFTGL_API_SOURCES_LOCAL} CACHE INTERNAL "entry-point sources (ABI check)")
set(SOFTGL_INTERNAL_INCLUDE ${CMAKE_CURRENT_SOURCE_DIR} CACHE INTERNAL "internal include dir")

# One set of objects, two libraries: the shared drop-in, and a static
# archive that unit tests link to reach the hidden internal functions.
add_library(softgl_objects OBJECT ${SOFTGL_SOURCES})
set_target_properties(softgl_objects PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(softgl_objects PUBLIC ${CMAKE_SOURCE_DIR}/include ${CMAKE_CURRENT_SOURCE_DIR})
# -O3: the per-pixel loops are written to be vectorised.
target_compile_options(softgl_objects PRIVATE -fvisibility=hidden -fno-math-errno -O3)
# The GLSL compiler and its interpreter: no contraction of a*b+c into a
# fused multiply-add on any target, so the interpreter's lanes, the
# constant folder and the C reference in the tests round the same way
# (glsl/builtin_math.h's inline functions are compiled in all of them).
# -fno-trapping-math changes no result (softgl never reads the FP flags);
# it lets GCC if-convert the lane loops' selects (clamp, smoothstep, floor)
# and vectorize them.
file(GLOB SOFTGL_GLSL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/glsl/*.c)
set_source_files_properties(${SOFTGL_GLSL_SOURCES} PROPERTIES COMPILE_OPTIONS "-ffp-contract=off;-fno-trapping-math")

set(SOFTGL_LINK_LIBS m ${X11_LIBRARIES} ${X11_Xext_LIB} pthread)
add_library(softgl SHARED $<TARGET_OBJECTS:softgl_objects>)
target_include_directories(softgl PUBLIC $<BUILD_INTERFACE:${CMAKE_SOURCE_DIR}/include>)
target_link_libraries(softgl PRIVATE ${SOFTGL_LINK_LIBS})

# For unit tests only: the internals (sgl_* functions) without the export filter.
add_library(softgl_internal STATIC $<TARGET_OBJECTS:softgl_objects>)
target_include_directories(softgl_internal PUBLIC ${CMAKE_SOURCE_DIR}/include ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(softgl_internal PUBLIC ${SOFTGL_LINK_LIBS})
set_target_properties(softgl PROPERTIES OUTPUT_NAME softgl)
target_link_options(softgl PRIVATE -Wl,--no-undefined -Wl,-Bsymbolic-functions)

# The registry's extension names of core commands (glActiveTextureARB,
# glPointParameterfARB, ...) are exported as the core functions' own
# addresses: cmake/gen_alias_defsyms.cmake writes --defsym options for the
# pairs whose core function the objects define, before every link.
set(SOFTGL_OBJECT_LIST ${CMAKE_CURRENT_BINARY_DIR}/softgl_objects.txt)
file(GENERATE OUTPUT ${SOFTGL_OBJECT_LIST} CONTENT "$<JOIN:$<TARGET_OBJECTS:softgl_objects>,\n>\n")
set(SOFTGL_ALIAS_RSP ${CMAKE_CURRENT_BINARY_DIR}/softgl_aliases.rsp)
add_custom_command(TARGET softgl PRE_LINK
  COMMAND ${CMAKE_COMMAND} -DNM=${CMAKE_NM} -DPROC_TABLE=${CMAKE_CURRENT_SOURCE_DIR}/api/proc_table.c
          -DOBJECT_LIST=${SOFTGL_OBJECT_LIST} -DOUT=${SOFTGL_ALIAS_RSP}
          -P ${PROJECT_SOURCE_DIR}/cmake/gen_alias_defsyms.cmake
  VERBATIM)
target_link_options(softgl PRIVATE "-Wl,@${SOFTGL_ALIAS_RSP}")

set_target_properties(softgl PROPERTIES
  VERSION ${PROJECT_VERSION}
  SOVERSION ${PROJECT_VERSION_MAJOR})

# The drop-ins: name, SONAME version, and the symbol families each exports
# (as Mesa's libraries do: libGL has GL and GLX, libOSMesa GL and OSMesa,
# glvnd's libOpenGL GL only, libGLX GLX only, libEGL EGL only), and
# libGLESv1_CM.so.1 the OpenGL ES 1.1 library ABI: the names listed in
# api/gles1_exports.txt (family "list"), libGLESv2.so.2 the OpenGL ES 2.0
# one, api/gles2_exports.txt.
set(SOFTGL_DROPINS "GL:1:gl,glX" "OSMesa:8:gl,OSMesa" "OpenGL:0:gl" "GLX:0:glX" "EGL:1:egl" "GLESv1_CM:1:list"
    "GLESv2:2:list")
set(SOFTGL_GLES1_EXPORTS ${CMAKE_CURRENT_SOURCE_DIR}/api/gles1_exports.txt)
set(SOFTGL_GLES2_EXPORTS ${CMAKE_CURRENT_SOURCE_DIR}/api/gles2_exports.txt)
set(SOFTGL_DROPIN_TARGETS "")
foreach(spec ${SOFTGL_DROPINS})
  string(REPLACE ":" ";" parts ${spec})
  list(GET parts 0 base)
  list(GET parts 1 sover)
  list(GET parts 2 families)
  string(REPLACE "," ";" families "${families}")
  set(stub ${CMAKE_CURRENT_BINARY_DIR}/filter_${base}.c)
  set(names_arg "")
  set(names_dep "")
  if(families STREQUAL "list")
    set(names_file ${SOFTGL_GLES1_EXPORTS})
    if(base STREQUAL "GLESv2")
      set(names_file ${SOFTGL_GLES2_EXPORTS})
    endif()
    set(names_arg -DNAMES_FILE=${names_file})
    set(names_dep ${names_file})
  endif()
  add_custom_command(OUTPUT ${stub}
    COMMAND ${CMAKE_COMMAND} -DNM=${CMAKE_NM} -DLIB=$<TARGET_FILE:softgl>
            -DOUT=${stub} -DNAME=lib${base}.so.${sover} "-DPREFIXES=${families}" ${names_arg}
            -P ${PROJECT_SOURCE_DIR}/cmake/gen_filter_stubs.cmake
    DEPENDS softgl ${PROJECT_SOURCE_DIR}/cmake/gen_filter_stubs.cmake ${names_dep}
    COMMENT "Filter stubs for lib${base}.so.${sover}"
    VERBATIM)
  set(target softgl_dropin_${base})
  add_library(${target} SHARED ${stub})
  # The SONAME is lib<base>.so.<sover> and the file has that name too (no
  # longer version suffix), so it cannot be mistaken for Mesa's
  # libGL.so.1.7.0 / libOSMesa.so.8.0.0 in a /proc/PID/maps check.
  set_target_properties(${target} PROPERTIES
    OUTPUT_NAME ${base} VERSION ${sover} SOVERSION ${sover}
    C_VISIBILITY_PRESET hidden
    # The filtee is looked for with the filter's own search path: beside it.
    BUILD_WITH_INSTALL_RPATH ON INSTALL_RPATH "$ORIGIN")
  target_compile_options(${target} PRIVATE -Wno-missing-attributes)
  target_link_options(${target} PRIVATE
    -Wl,--filter=$<TARGET_SONAME_FILE_NAME:softgl> -Wl,--no-undefined -Wl,--enable-new-dtags)
  add_dependencies(${target} softgl)
  list(APPEND SOFTGL_DROPIN_TARGETS ${target})
endforeach()
set(SOFTGL_DROPIN_TARGETS ${SOFTGL_DROPIN_TARGETS} CACHE INTERNAL "drop-in filter libraries")
add_library(softgl::GL ALIAS softgl_dropin_GL)
add_library(softgl::OSMesa ALIAS softgl_dropin_OSMesa)
