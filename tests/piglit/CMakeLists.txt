# piglit, the conformance suite Mesa is tested with, on softgl: the GL 1.0-1.5
# groups and their extensions (groups_gl1x.txt), one test per process under
# a private Xvfb without GLX, each result checked against expected_gl1x.txt.
# The list changes only with the change that explains it (run_piglit.py
# --record). Run alone: it uses both cores itself.
find_package(Python3 COMPONENTS Interpreter REQUIRED)
add_test(NAME piglit.gl1x
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/run_piglit.py
          --libdir ${SOFTGL_LIB_DIR}
          --groups ${CMAKE_CURRENT_SOURCE_DIR}/groups_gl1x.txt
          --expected ${CMAKE_CURRENT_SOURCE_DIR}/expected_gl1x.txt
          --out ${CMAKE_CURRENT_BINARY_DIR}/gl1x)
set_tests_properties(piglit.gl1x PROPERTIES LABELS piglit SKIP_RETURN_CODE 77 RUN_SERIAL ON TIMEOUT 900)

# The tests of issue 9's shader-free data paths (groups_gl21_data.txt:
# pixel buffer objects, sRGB textures, generic vertex attributes); about
# half a minute.
add_test(NAME piglit.gl21_data
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/run_piglit.py
          --libdir ${SOFTGL_LIB_DIR}
          --groups ${CMAKE_CURRENT_SOURCE_DIR}/groups_gl21_data.txt
          --expected ${CMAKE_CURRENT_SOURCE_DIR}/expected_gl21_data.txt
          --out ${CMAKE_CURRENT_BINARY_DIR}/gl21_data)
set_tests_properties(piglit.gl21_data PROPERTIES LABELS piglit SKIP_RETURN_CODE 77 RUN_SERIAL ON TIMEOUT 300)

# Issue 9's shader tests: GLSL 1.10/1.20 execution (.shader_test files of
# the quick_shader profile) and the GL 2.0/2.1 C tests; a minute together.
add_test(NAME piglit.glsl_exec
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/run_piglit.py
          --profile quick_shader --timeout 30
          --libdir ${SOFTGL_LIB_DIR}
          --groups ${CMAKE_CURRENT_SOURCE_DIR}/groups_glsl_exec.txt
          --expected ${CMAKE_CURRENT_SOURCE_DIR}/expected_glsl_exec.txt
          --out ${CMAKE_CURRENT_BINARY_DIR}/glsl_exec)
set_tests_properties(piglit.glsl_exec PROPERTIES LABELS piglit SKIP_RETURN_CODE 77 RUN_SERIAL ON TIMEOUT 600)
add_test(NAME piglit.gl20
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/run_piglit.py
          --timeout 30
          --libdir ${SOFTGL_LIB_DIR}
          --groups ${CMAKE_CURRENT_SOURCE_DIR}/groups_gl20.txt
          --expected ${CMAKE_CURRENT_SOURCE_DIR}/expected_gl20.txt
          --out ${CMAKE_CURRENT_BINARY_DIR}/gl20)
set_tests_properties(piglit.gl20 PROPERTIES LABELS piglit SKIP_RETURN_CODE 77 RUN_SERIAL ON TIMEOUT 300)

# piglit's EGL tests (groups_egl.txt: every spec@egl* test) on softgl's
# EGL, on the X11 platform under that Xvfb and on the surfaceless platform
# with no X server (issue 12). Most of what Mesa passes and softgl does not
# needs OpenGL ES (the tests' default EGL_RENDERABLE_TYPE) or EGLImage;
# docs/ARCHITECTURE.md lists them. A few seconds each.
foreach(platform x11 surfaceless)
  add_test(NAME piglit.egl_${platform}
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/run_piglit.py
            --libdir ${SOFTGL_LIB_DIR} --platform ${platform}_egl
            --groups ${CMAKE_CURRENT_SOURCE_DIR}/groups_egl.txt
            --expected ${CMAKE_CURRENT_SOURCE_DIR}/expected_egl_${platform}.txt
            --out ${CMAKE_CURRENT_BINARY_DIR}/egl_${platform})
  set_tests_properties(piglit.egl_${platform} PROPERTIES LABELS "piglit;egl" SKIP_RETURN_CODE 77 TIMEOUT 300)
endforeach()

# piglit's OpenGL ES 2.0 tests (groups_gles2.txt) through softgl's EGL on
# the X11 platform: ES 2.0 contexts and GLSL ES 1.00 (docs/GLES2.md).
add_test(NAME piglit.gles2
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/run_piglit.py
          --libdir ${SOFTGL_LIB_DIR} --platform x11_egl
          --groups ${CMAKE_CURRENT_SOURCE_DIR}/groups_gles2.txt
          --expected ${CMAKE_CURRENT_SOURCE_DIR}/expected_gles2.txt
          --out ${CMAKE_CURRENT_BINARY_DIR}/gles2)
set_tests_properties(piglit.gles2 PROPERTIES LABELS "piglit;egl" SKIP_RETURN_CODE 77 TIMEOUT 300)
