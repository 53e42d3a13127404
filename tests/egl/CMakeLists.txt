# EGL (issue 12). Config matching without a display; then softgl's EGL
# through its exported entry points with no X server (DISPLAY unset), in a
# program linked the ordinary way against the system's libEGL.so.1 and
# libGL.so.1 and run with softgl's build/lib first on LD_LIBRARY_PATH;
# X11 window and pixmap surfaces under a private Xvfb without GLX
# (tests/glx/run_x.sh); PyOpenGL's EGL platform headless; glfw's EGL contexts.
find_package(X11 REQUIRED)

add_executable(egl_config_test egl_config_test.cpp)
target_link_libraries(egl_config_test PRIVATE softgl_internal GTest::gtest_main)
gtest_discover_tests(egl_config_test DISCOVERY_MODE PRE_TEST)

if(SOFTGL_MESA_EGL AND SOFTGL_MESA_GL)
  # Mesa's (glvnd's) libraries at link time: NEEDED libEGL.so.1 and
  # libGL.so.1, which LD_LIBRARY_PATH turns into softgl's at run time.
  add_executable(egl_api_test egl_api_test.cpp)
  target_include_directories(egl_api_test PRIVATE ${CMAKE_SOURCE_DIR}/include)
  target_link_libraries(egl_api_test PRIVATE ${SOFTGL_MESA_EGL} ${SOFTGL_MESA_GL} GTest::gtest pthread)
  add_dependencies(egl_api_test softgl_dropin_EGL softgl_dropin_GL)
  # DISPLAY empty: the program unsets it (ctest can only empty it).
  gtest_discover_tests(egl_api_test DISCOVERY_MODE PRE_TEST TEST_PREFIX egl.headless.
    PROPERTIES ENVIRONMENT "LD_LIBRARY_PATH=${SOFTGL_LIB_DIR};DISPLAY=;EGL_PLATFORM=" LABELS egl)

  add_executable(egl_x11_test egl_x11_test.cpp)
  target_include_directories(egl_x11_test PRIVATE ${CMAKE_SOURCE_DIR}/include)
  target_link_libraries(egl_x11_test PRIVATE ${SOFTGL_MESA_EGL} ${SOFTGL_MESA_GL} ${X11_LIBRARIES} GTest::gtest_main)
  add_dependencies(egl_x11_test softgl_dropin_EGL softgl_dropin_GL)
  add_test(NAME egl.x11 COMMAND ${CMAKE_SOURCE_DIR}/tests/glx/run_x.sh --softgl ${SOFTGL_LIB_DIR} --wait
           -- $<TARGET_FILE:egl_x11_test>)
  set_tests_properties(egl.x11 PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 120 LABELS "egl;glx")
endif()

# OpenGL ES 1.1 (api/gles1.h): a C client linked against glvnd's
# libEGL.so.1 and libGLESv1_CM.so.1 (Debian's libegl1, libgles1), run on
# softgl and on Mesa, headless (surfaceless platform) and on X11 pbuffers;
# gles1_compare.py compares the two frames.
find_library(SOFTGL_MESA_GLES1 NAMES libGLESv1_CM.so.1 GLESv1_CM)
find_package(Python3 COMPONENTS Interpreter)
if(SOFTGL_MESA_EGL AND SOFTGL_MESA_GLES1 AND Python3_Interpreter_FOUND)
  add_executable(egl_gles1_client gles1_client.c)
  target_link_libraries(egl_gles1_client PRIVATE ${SOFTGL_MESA_EGL} ${SOFTGL_MESA_GLES1})
  add_dependencies(egl_gles1_client softgl_dropin_EGL softgl_dropin_GLESv1_CM)
  # The ES layer's state and errors, headless.
  add_executable(egl_gles1_state_test gles1_state_test.cpp)
  target_link_libraries(egl_gles1_state_test PRIVATE ${SOFTGL_MESA_EGL} ${SOFTGL_MESA_GLES1} GTest::gtest_main)
  add_dependencies(egl_gles1_state_test softgl_dropin_EGL softgl_dropin_GLESv1_CM)
  gtest_discover_tests(egl_gles1_state_test DISCOVERY_MODE PRE_TEST TEST_PREFIX egl.gles1.
    PROPERTIES ENVIRONMENT "LD_LIBRARY_PATH=${SOFTGL_LIB_DIR};DISPLAY=;EGL_PLATFORM=" LABELS egl)
  add_test(NAME egl.gles1_surfaceless
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/gles1_compare.py $<TARGET_FILE:egl_gles1_client>
            surfaceless ${SOFTGL_LIB_DIR} ${CMAKE_CURRENT_BINARY_DIR}/gles1_surfaceless)
  set_tests_properties(egl.gles1_surfaceless PROPERTIES ENVIRONMENT "DISPLAY=" TIMEOUT 120 LABELS "egl;client")
  if(TARGET softgl_glvnd_EGL)
    add_dependencies(egl_gles1_client softgl_glvnd_EGL)
    # The same through glvnd: its libGLESv1_CM.so.1 finds the ES commands with
    # the vendor library's GetProcAddress (glvnd/, libEGL_softgl.so.0).
    add_test(NAME egl.gles1_glvnd
      COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/gles1_compare.py $<TARGET_FILE:egl_gles1_client>
              surfaceless ${CMAKE_BINARY_DIR}/share/glvnd/egl_vendor.d/60_softgl.json
              ${CMAKE_CURRENT_BINARY_DIR}/gles1_glvnd)
    set_tests_properties(egl.gles1_glvnd PROPERTIES ENVIRONMENT "DISPLAY=" TIMEOUT 120 LABELS "egl;client")
  endif()
  add_test(NAME egl.gles1_x11
    COMMAND ${CMAKE_SOURCE_DIR}/tests/glx/run_x.sh --wait --
            ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/gles1_compare.py $<TARGET_FILE:egl_gles1_client>
            x11 ${SOFTGL_LIB_DIR} ${CMAKE_CURRENT_BINARY_DIR}/gles1_x11)
  set_tests_properties(egl.gles1_x11 PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 120 LABELS "egl;glx;client")
else()
  add_test(NAME egl.gles1_surfaceless COMMAND sh -c "echo 'libGLESv1_CM.so.1 (libgles1) was not found when configuring: tests/egl/DEPENDENCIES'; exit 1")
endif()

# OpenGL ES 2.0 (api/gles2.h): a C client linked against glvnd's
# libEGL.so.1 and libGLESv2.so.2 (Debian's libegl1, libgles2) drawing with
# GLSL ES 1.00 shaders, compared with Mesa the same way, headless.
find_library(SOFTGL_MESA_GLES2 NAMES libGLESv2.so.2 GLESv2)
if(SOFTGL_MESA_EGL AND SOFTGL_MESA_GLES2 AND Python3_Interpreter_FOUND)
  add_executable(egl_gles2_client gles2_client.c)
  target_link_libraries(egl_gles2_client PRIVATE ${SOFTGL_MESA_EGL} ${SOFTGL_MESA_GLES2})
  add_dependencies(egl_gles2_client softgl_dropin_EGL softgl_dropin_GLESv2)
  add_test(NAME egl.gles2_surfaceless
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/gles1_compare.py $<TARGET_FILE:egl_gles2_client>
            surfaceless ${SOFTGL_LIB_DIR} ${CMAKE_CURRENT_BINARY_DIR}/gles2_surfaceless)
  set_tests_properties(egl.gles2_surfaceless PROPERTIES ENVIRONMENT "DISPLAY=" TIMEOUT 120 LABELS "egl;client")
  if(TARGET softgl_glvnd_EGL)
    add_dependencies(egl_gles2_client softgl_glvnd_EGL)
    add_test(NAME egl.gles2_glvnd
      COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/gles1_compare.py $<TARGET_FILE:egl_gles2_client>
              surfaceless ${CMAKE_BINARY_DIR}/share/glvnd/egl_vendor.d/60_softgl.json
              ${CMAKE_CURRENT_BINARY_DIR}/gles2_glvnd)
    set_tests_properties(egl.gles2_glvnd PROPERTIES ENVIRONMENT "DISPLAY=" TIMEOUT 120 LABELS "egl;client")
  endif()
else()
  add_test(NAME egl.gles2_surfaceless COMMAND sh -c "echo 'libGLESv2.so.2 (libgles2) was not found when configuring: tests/egl/DEPENDENCIES'; exit 1")
endif()

if(Python3_Interpreter_FOUND)
  add_test(NAME egl.pyopengl_headless
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/pyopengl_egl.py ${SOFTGL_LIB_DIR})
  # 77: PyOpenGL or numpy not importable (the script says which).
  set_tests_properties(egl.pyopengl_headless PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 120 LABELS "egl;client")
endif()

# glfw's EGL context creation on X11 (a real toolkit, unmodified: it
# dlopens libEGL.so.1 itself), under an Xvfb without GLX.
find_library(EGL_GLFW_LIB glfw)
find_path(EGL_GLFW_INCLUDE GLFW/glfw3native.h)
if(EGL_GLFW_LIB AND EGL_GLFW_INCLUDE)
  add_executable(egl_glfw glfw_egl.c)
  target_include_directories(egl_glfw PRIVATE ${EGL_GLFW_INCLUDE})
  target_link_libraries(egl_glfw PRIVATE ${EGL_GLFW_LIB} ${X11_LIBRARIES})
  add_test(NAME egl.glfw COMMAND ${CMAKE_SOURCE_DIR}/tests/glx/run_x.sh --softgl ${SOFTGL_LIB_DIR} --wait
           --output "GL_RENDERER: softgl" -- $<TARGET_FILE:egl_glfw>)
  set_tests_properties(egl.glfw PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 60 LABELS "egl;glx;client")
else()
  add_test(NAME egl.glfw COMMAND sh -c "echo 'glfw (libglfw3-dev) was not found when configuring: tests/egl/DEPENDENCIES'; exit 1")
endif()
