# Install-time step (install(SCRIPT)): writes softgl's EGL vendor JSON for
# glvnd (format 1.0.0) with the installed libEGL_softgl.so.0's absolute
# path, which is only known once the --prefix of this install is.
# In: SOFTGL_GLVND_LIB (relative to the prefix or absolute), SOFTGL_GLVND_JSON
# (relative to the prefix), SOFTGL_GLVND_TEMPLATE.
if(IS_ABSOLUTE "${SOFTGL_GLVND_LIB}")
  set(SOFTGL_GLVND_EGL_LIB "${SOFTGL_GLVND_LIB}")
else()
  set(SOFTGL_GLVND_EGL_LIB "${CMAKE_INSTALL_PREFIX}/${SOFTGL_GLVND_LIB}")
endif()
set(json "$ENV{DESTDIR}${CMAKE_INSTALL_PREFIX}/${SOFTGL_GLVND_JSON}")
message(STATUS "Installing: ${json}")
configure_file("${SOFTGL_GLVND_TEMPLATE}" "${json}" @ONLY)
