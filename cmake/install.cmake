# Install rules, pkg-config and CMake package files, the softgl-run launcher
# and the Debian package (cpack -G DEB). GNUInstallDirs paths throughout.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

# ---- libraries -------------------------------------------------------------
set_target_properties(softgl PROPERTIES EXPORT_NAME softgl)
set_target_properties(softgl_dropin_GL PROPERTIES EXPORT_NAME GL)
set_target_properties(softgl_dropin_OSMesa PROPERTIES EXPORT_NAME OSMesa)
set_target_properties(softgl_dropin_OpenGL PROPERTIES EXPORT_NAME OpenGL)
set_target_properties(softgl_dropin_GLX PROPERTIES EXPORT_NAME GLX)
set(SOFTGL_INSTALL_TARGETS softgl ${SOFTGL_DROPIN_TARGETS})
if(TARGET softgl_glu)
  set_target_properties(softgl_glu PROPERTIES EXPORT_NAME GLU)
  list(APPEND SOFTGL_INSTALL_TARGETS softgl_glu)
endif()
foreach(t ${SOFTGL_INSTALL_TARGETS})
  target_include_directories(${t} INTERFACE $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
endforeach()
# What a user runs programs with (make course builds this, not the tests).
add_custom_target(softgl_runtime)
add_dependencies(softgl_runtime ${SOFTGL_INSTALL_TARGETS})
install(TARGETS ${SOFTGL_INSTALL_TARGETS} EXPORT softglTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT runtime NAMELINK_COMPONENT runtime)

# ---- glvnd vendor libraries --------------------------------------------------
# libGLX_softgl.so.0 and libEGL_softgl.so.0 in a folder of their own
# (SOFTGL_GLVND_LIBDIR, default <libdir>/glvnd: RUNPATH $ORIGIN/.. finds
# libsoftgl.so.0), and the EGL vendor JSON in <datadir>/glvnd/egl_vendor.d,
# Debian's glvnd's folder relative to the prefix (/usr/share/glvnd/...).
# The JSON is written at install time with the installed library's
# absolute path, so it is right for any --prefix. Its name sorts after
# 50_mesa.json: in a folder glvnd reads by itself, Mesa stays the default.
set(SOFTGL_GLVND_LIBDIR ${CMAKE_INSTALL_LIBDIR}/glvnd CACHE STRING
    "where the glvnd vendor libraries are installed (relative to the prefix, or absolute)")
set(SOFTGL_GLVND_JSON_DIR ${CMAKE_INSTALL_DATADIR}/glvnd/egl_vendor.d)
if(SOFTGL_GLVND_TARGETS)
  add_dependencies(softgl_runtime ${SOFTGL_GLVND_TARGETS})
  install(TARGETS ${SOFTGL_GLVND_TARGETS} LIBRARY DESTINATION ${SOFTGL_GLVND_LIBDIR} COMPONENT runtime
          NAMELINK_SKIP)
  install(CODE "set(SOFTGL_GLVND_LIB \"${SOFTGL_GLVND_LIBDIR}/libEGL_softgl.so.0\")
set(SOFTGL_GLVND_JSON \"${SOFTGL_GLVND_JSON_DIR}/60_softgl.json\")
set(SOFTGL_GLVND_TEMPLATE \"${PROJECT_SOURCE_DIR}/cmake/60_softgl.json.in\")" COMPONENT runtime)
  install(SCRIPT ${PROJECT_SOURCE_DIR}/cmake/install_glvnd_json.cmake COMPONENT runtime)
endif()

# ---- headers ---------------------------------------------------------------
install(FILES ${PROJECT_SOURCE_DIR}/include/GL/gl.h ${PROJECT_SOURCE_DIR}/include/GL/glext.h
              ${PROJECT_SOURCE_DIR}/include/GL/glx.h ${PROJECT_SOURCE_DIR}/include/GL/osmesa.h
              ${PROJECT_SOURCE_DIR}/include/GL/glu.h
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/GL COMPONENT runtime)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/include/softgl/
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/softgl COMPONENT runtime FILES_MATCHING PATTERN "*.h")

# ---- pkg-config ------------------------------------------------------------
# prefix=${pcfiledir}/<this>: the .pc files work under any --prefix.
file(RELATIVE_PATH SOFTGL_PC_TO_PREFIX /softgl-prefix/${CMAKE_INSTALL_LIBDIR}/pkgconfig /softgl-prefix)
string(REGEX REPLACE "/$" "" SOFTGL_PC_TO_PREFIX "${SOFTGL_PC_TO_PREFIX}")
if(NOT SOFTGL_GL_VERSION)
  file(STRINGS ${PROJECT_SOURCE_DIR}/src/api/version.h _vmaj REGEX "define SGL_GL_VERSION_MAJOR")
  file(STRINGS ${PROJECT_SOURCE_DIR}/src/api/version.h _vmin REGEX "define SGL_GL_VERSION_MINOR")
  string(REGEX MATCH "[0-9]+$" _vmaj "${_vmaj}")
  string(REGEX MATCH "[0-9]+$" _vmin "${_vmin}")
  set(SOFTGL_GL_VERSION "${_vmaj}.${_vmin}")
endif()
foreach(pc gl glx osmesa glu softgl)
  configure_file(${PROJECT_SOURCE_DIR}/cmake/pkgconfig/${pc}.pc.in
                 ${PROJECT_BINARY_DIR}/pkgconfig/${pc}.pc @ONLY)
  install(FILES ${PROJECT_BINARY_DIR}/pkgconfig/${pc}.pc
          DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig COMPONENT runtime)
endforeach()

# ---- CMake package: find_package(softgl) -> softgl::GL, softgl::OSMesa,
#      softgl::OpenGL, softgl::GLX, softgl::GLU, softgl::softgl
set(SOFTGL_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/softgl)
install(EXPORT softglTargets NAMESPACE softgl:: DESTINATION ${SOFTGL_CMAKE_DIR} COMPONENT runtime)
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/softglConfig.cmake.in
  ${PROJECT_BINARY_DIR}/softglConfig.cmake INSTALL_DESTINATION ${SOFTGL_CMAKE_DIR})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/softglConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMajorVersion)
install(FILES ${PROJECT_BINARY_DIR}/softglConfig.cmake ${PROJECT_BINARY_DIR}/softglConfigVersion.cmake
        DESTINATION ${SOFTGL_CMAKE_DIR} COMPONENT runtime)

# ---- softgl-run ------------------------------------------------------------
# The build tree's copy finds build/lib; the installed one finds the
# installed libdir, by the same relative step from its own folder.
set(SOFTGL_RUN_LIBDIR ../lib)
set(SOFTGL_RUN_GLVNDDIR ../lib/glvnd)
set(SOFTGL_RUN_JSON ../share/glvnd/egl_vendor.d/60_softgl.json)
configure_file(${PROJECT_SOURCE_DIR}/tools/softgl-run.in ${CMAKE_BINARY_DIR}/bin/softgl-run @ONLY
               FILE_PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE
                                WORLD_READ WORLD_EXECUTE)
file(RELATIVE_PATH SOFTGL_RUN_LIBDIR /softgl-prefix/${CMAKE_INSTALL_BINDIR} /softgl-prefix/${CMAKE_INSTALL_LIBDIR})
if(IS_ABSOLUTE "${SOFTGL_GLVND_LIBDIR}")
  set(SOFTGL_RUN_GLVNDDIR ${SOFTGL_GLVND_LIBDIR})
else()
  file(RELATIVE_PATH SOFTGL_RUN_GLVNDDIR /softgl-prefix/${CMAKE_INSTALL_BINDIR} /softgl-prefix/${SOFTGL_GLVND_LIBDIR})
endif()
file(RELATIVE_PATH SOFTGL_RUN_JSON /softgl-prefix/${CMAKE_INSTALL_BINDIR}
     /softgl-prefix/${SOFTGL_GLVND_JSON_DIR}/60_softgl.json)
configure_file(${PROJECT_SOURCE_DIR}/tools/softgl-run.in ${PROJECT_BINARY_DIR}/install/softgl-run @ONLY)
install(PROGRAMS ${PROJECT_BINARY_DIR}/install/softgl-run DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT runtime)

# ---- softgl-inspect ----------------------------------------------------------
# The pipeline inspector's page writer (Python 3, standard library only;
# docs/INSPECTOR.md): beside softgl-run in the build tree and installed.
configure_file(${PROJECT_SOURCE_DIR}/tools/softgl-inspect ${CMAKE_BINARY_DIR}/bin/softgl-inspect COPYONLY
               FILE_PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE
                                WORLD_READ WORLD_EXECUTE)
install(PROGRAMS ${PROJECT_SOURCE_DIR}/tools/softgl-inspect DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT runtime)

# ---- Debian package --------------------------------------------------------
# Everything under /opt/softgl: nothing in the loader's default path, no file
# that Mesa's packages own (libgl1, libosmesa6, libglu1-mesa, mesa-common-dev
# ship libGL.so.1, libOSMesa.so.8, GL/gl.h ...), so it installs beside Mesa
# and changes no other program. Programs choose softgl with
# /opt/softgl/bin/softgl-run (or LD_LIBRARY_PATH=/opt/softgl/lib). An
# alternatives-based package would switch every GL program on the machine
# at once, which is not what a user installing it beside Mesa asks for.
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME softgl)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_CONTACT "softgl developers <softgl@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "OpenGL in software: drop-in libGL/libOSMesa/libGLU, installed under /opt/softgl")
set(CPACK_PACKAGING_INSTALL_PREFIX /opt/softgl)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS OFF)
set(CPACK_DEBIAN_PACKAGE_DEPENDS "libc6, libx11-6, libxext6")
set(CPACK_DEBIAN_PACKAGE_SECTION libs)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_INSTALL_CMAKE_PROJECTS "${PROJECT_BINARY_DIR};${PROJECT_NAME};runtime;/")
include(CPack)
