# libsoftgl.so: the whole pipeline plus every window-system front end
# (OSMesa, GLX). One file on disk, many names: a process that loads
# libOSMesa.so.8, libGL.so.1 and libOpenGL.so.0 (PyOpenGL does; Debian's
# libGLU needs libOpenGL.so.0) gets one copy of the GL state, because the
# dynamic loader recognises the same file behind each symlink.
find_package(X11 REQUIRED)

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

set(SOFTGL_LINK_LIBS m ${X11_LIBRARIES} ${X11_Xext_LIB} pthread)
add_library(softgl SHARED $<TARGET_OBJECTS:softgl_objects>)
target_include_directories(softgl PUBLIC ${CMAKE_SOURCE_DIR}/include)
target_link_libraries(softgl PRIVATE ${SOFTGL_LINK_LIBS})

# For unit tests only: the internals (sgl_* functions) without the export filter.
add_library(softgl_internal STATIC $<TARGET_OBJECTS:softgl_objects>)
target_include_directories(softgl_internal PUBLIC ${CMAKE_SOURCE_DIR}/include ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(softgl_internal PUBLIC ${SOFTGL_LINK_LIBS})
set_target_properties(softgl PROPERTIES OUTPUT_NAME softgl)
target_link_options(softgl PRIVATE -Wl,--no-undefined -Wl,-Bsymbolic-functions)

set(SOFTGL_DROPIN_NAMES
    libOSMesa.so.8 libOSMesa.so libGL.so.1 libGL.so libOpenGL.so.0 libOpenGL.so
    libGLX.so.0 libGLX.so)
foreach(name ${SOFTGL_DROPIN_NAMES})
  add_custom_command(TARGET softgl POST_BUILD
    COMMAND ${CMAKE_COMMAND} -E create_symlink libsoftgl.so ${SOFTGL_LIB_DIR}/${name}
    VERBATIM)
endforeach()
