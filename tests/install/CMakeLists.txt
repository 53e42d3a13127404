# Installing softgl and using it as a user of Mesa would (issue 8):
# cmake --install into a private prefix, a client built with pkg-config and
# with the CMake package (NEEDED libOSMesa.so.8 / libGL.so.1, runs on the
# installed softgl and on Mesa), softgl-run glxgears, and the .deb.
set(INSTALL_TEST ${CMAKE_CURRENT_SOURCE_DIR}/install_test.sh)
set(INSTALL_PREFIX ${CMAKE_CURRENT_BINARY_DIR}/prefix)

add_test(NAME install.layout COMMAND ${INSTALL_TEST} install ${CMAKE_BINARY_DIR} ${INSTALL_PREFIX})
set_tests_properties(install.layout PROPERTIES FIXTURES_SETUP softgl_installed LABELS install)

add_test(NAME install.pkgconfig_client
  COMMAND ${INSTALL_TEST} pkgconfig ${INSTALL_PREFIX} ${CMAKE_CURRENT_BINARY_DIR}/pkgconfig)
add_test(NAME install.cmake_package
  COMMAND ${INSTALL_TEST} cmake ${INSTALL_PREFIX} ${CMAKE_CURRENT_BINARY_DIR}/consumer)
set_tests_properties(install.pkgconfig_client install.cmake_package PROPERTIES
  FIXTURES_REQUIRED softgl_installed LABELS install)

# softgl-run glxgears, from the installed prefix, under an Xvfb without the
# GLX extension (only softgl's client-side GLX can draw there): it must
# report softgl's renderer, draw frames for 5 s, and load every GL library
# from the prefix (run_x.sh --wait checks the loader's log).
add_test(NAME install.softgl_run_glxgears
  COMMAND ${CMAKE_SOURCE_DIR}/tests/glx/run_x.sh --softgl ${INSTALL_PREFIX}/lib --wait
          --require-cmd glxgears
          -- sh -c "out=$(timeout -s INT 7 '${INSTALL_PREFIX}/bin/softgl-run' glxgears -info 2>&1); rc=$?; echo \"$out\"; [ $rc = 124 ] && echo \"$out\" | grep -q 'GL_RENDERER *= softgl' && echo \"$out\" | grep -q 'frames in 5'")
set_tests_properties(install.softgl_run_glxgears PROPERTIES
  FIXTURES_REQUIRED softgl_installed LABELS "install;glx" SKIP_RETURN_CODE 77 TIMEOUT 60)

# glvnd chooses the installed softgl by vendor (issue 12): headless EGL
# through Debian's libEGL.so.1, GLX through its libGLX.so.0 (glxinfo).
add_test(NAME install.glvnd_vendor
  COMMAND ${INSTALL_TEST} glvnd ${INSTALL_PREFIX} ${CMAKE_CURRENT_BINARY_DIR}/glvnd)
set_tests_properties(install.glvnd_vendor PROPERTIES
  FIXTURES_REQUIRED softgl_installed LABELS "install;egl;glx" TIMEOUT 120)

add_test(NAME install.deb COMMAND ${INSTALL_TEST} deb ${CMAKE_BINARY_DIR} ${CMAKE_CURRENT_BINARY_DIR}/deb)
set_tests_properties(install.deb PROPERTIES LABELS install TIMEOUT 300)
