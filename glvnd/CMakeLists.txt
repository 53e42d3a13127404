# The glvnd vendor libraries (issue 12): libGLX_softgl.so.0 for glvnd's
# libGLX.so.0 (__GLX_VENDOR_LIBRARY_NAME=softgl) and libEGL_softgl.so.0
# for glvnd's libEGL.so.1 (its JSON file in __EGL_VENDOR_LIBRARY_FILENAMES
# or an egl_vendor.d folder). Each exports only its __glx_Main /
# __egl_Main and reaches libsoftgl.so.0 with dlopen (softgl_dl.h). The ABI
# headers are Debian's libglvnd-dev's (glvnd/libglxabi.h, libeglabi.h).
find_path(SOFTGL_GLVND_INCLUDE glvnd/libglxabi.h)
if(NOT SOFTGL_GLVND_INCLUDE)
  message(WARNING "glvnd/libglxabi.h not found (Debian: libglvnd-dev): the glvnd vendor libraries are not built")
  return()
endif()
foreach(api GLX EGL)
  string(TOLOWER ${api} lower)
  set(target softgl_glvnd_${api})
  add_library(${target} SHARED ${lower}_vendor.c)
  target_include_directories(${target} PRIVATE ${CMAKE_SOURCE_DIR}/include ${SOFTGL_GLVND_INCLUDE})
  target_link_libraries(${target} PRIVATE ${CMAKE_DL_LIBS})
  # In their own folder below libsoftgl.so.0's, in the build tree
  # (build/lib/glvnd) as installed (<libdir>/glvnd, cmake/install.cmake):
  # that folder can go on the loader's path (glvnd finds GLX vendors only
  # there) without softgl's libGL.so.1 and libEGL.so.1 coming with it.
  set_target_properties(${target} PROPERTIES
    OUTPUT_NAME ${api}_softgl VERSION 0 SOVERSION 0
    LIBRARY_OUTPUT_DIRECTORY ${SOFTGL_LIB_DIR}/glvnd
    C_VISIBILITY_PRESET hidden
    BUILD_WITH_INSTALL_RPATH ON INSTALL_RPATH "$ORIGIN:$ORIGIN/..")
  target_link_options(${target} PRIVATE -Wl,--no-undefined -Wl,--enable-new-dtags)
  add_dependencies(${target} softgl)
endforeach()
set(SOFTGL_GLVND_TARGETS softgl_glvnd_GLX softgl_glvnd_EGL CACHE INTERNAL "glvnd vendor libraries")

# The build tree's vendor JSON (glvnd's format 1.0.0: the library's path),
# which build/bin/softgl-run --glvnd names; the installed one is written by
# cmake/install.cmake with the installed path.
set(SOFTGL_GLVND_EGL_LIB ${SOFTGL_LIB_DIR}/glvnd/libEGL_softgl.so.0)
configure_file(${PROJECT_SOURCE_DIR}/cmake/60_softgl.json.in
               ${CMAKE_BINARY_DIR}/share/glvnd/egl_vendor.d/60_softgl.json @ONLY)
