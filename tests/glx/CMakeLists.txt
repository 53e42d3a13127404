# GLX over Xlib (issue 5). Unit tests without a display, then real clients
# under a private Xvfb without the GLX extension (run_x.sh starts and stops
# it), on softgl's libGL.so.1 through LD_LIBRARY_PATH. Tests whose client
# needs a GL function softgl does not define yet report SKIP (exit 77).
find_package(X11 REQUIRED)
set(GLX_RUN ${CMAKE_CURRENT_SOURCE_DIR}/run_x.sh)
set(GLX_LIB ${SOFTGL_LIB_DIR})

add_executable(glx_config_test glx_config_test.cpp)
target_link_libraries(glx_config_test PRIVATE softgl_internal GTest::gtest_main)
gtest_discover_tests(glx_config_test DISCOVERY_MODE PRE_TEST)

add_executable(glx_shot glx_shot.c)
target_link_libraries(glx_shot PRIVATE ${X11_LIBRARIES})

# Links libsoftgl.so itself: the GLX calls under test are the exported ones.
add_executable(glx_display_test glx_display_test.cpp)
target_include_directories(glx_display_test PRIVATE ${CMAKE_SOURCE_DIR}/include)
target_link_libraries(glx_display_test PRIVATE softgl ${X11_LIBRARIES} GTest::gtest_main pthread)

function(glx_test name)
  add_test(NAME ${name} COMMAND ${GLX_RUN} ${ARGN})
  set_tests_properties(${name} PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 120 LABELS glx)
endfunction()

glx_test(glx.display --softgl ${GLX_LIB} --wait -- $<TARGET_FILE:glx_display_test>)
glx_test(glx.display_noshm --softgl ${GLX_LIB} --wait --env SOFTGL_NO_SHM=1 -- $<TARGET_FILE:glx_display_test>)

glx_test(glx.glxinfo --softgl ${GLX_LIB} --wait
  --output "OpenGL vendor string: softgl"
  -- glxinfo)
glx_test(glx.glxinfo_visuals --softgl ${GLX_LIB} --wait
  --output "[0-9]+ GLXFBConfigs"
  -- glxinfo -v)

# ---- real clients ----
set(GLX_SHOT --shot-bin $<TARGET_FILE:glx_shot>)
# The course's red triangle in a 640x480 window at (0,0) with the course's
# gluPerspective: the triangle covers about 6670 pixels right of and above
# the centre; compared with Mesa pixel by pixel (edges may differ).
set(RED_SHOT "-t 15 -e 255,0,0,8,5000 -a 340,230,255,0,0,8 -a 100,100,0,0,0,8")

# Clients are linked the ordinary way, against the system's libGL.so
# (GLVND/Mesa); at run time LD_LIBRARY_PATH puts softgl's libGL.so.1 in its
# place — unmodified binaries, as the issue asks.
find_library(GLX_GLUT_LIB glut)
find_library(GLX_GLU_LIB GLU)
set(GLX_SYSTEM_GL_LIB "${SOFTGL_MESA_GL}")  # Mesa's libGL.so.1, found in tests/CMakeLists.txt
if(GLX_GLUT_LIB AND GLX_GLU_LIB)
  add_executable(glx_red_triangle_glut red_triangle_glut.c)
  target_link_libraries(glx_red_triangle_glut PRIVATE ${GLX_GLUT_LIB} ${GLX_GLU_LIB} ${GLX_SYSTEM_GL_LIB})
  glx_test(glx.freeglut_red_triangle --softgl ${GLX_LIB} --need $<TARGET_FILE:glx_red_triangle_glut> ${GLX_SHOT}
    --shot "-o ${CMAKE_CURRENT_BINARY_DIR}/freeglut.ppm ${RED_SHOT}" --compare 8,200
    -- $<TARGET_FILE:glx_red_triangle_glut>)
  glx_test(glx.freeglut_single_buffered --softgl ${GLX_LIB} --need $<TARGET_FILE:glx_red_triangle_glut> ${GLX_SHOT}
    --shot "-o ${CMAKE_CURRENT_BINARY_DIR}/freeglut_single.ppm ${RED_SHOT}"
    -- $<TARGET_FILE:glx_red_triangle_glut> single)
  # Bitmap fonts (glutBitmapString -> glRasterPos/glBitmap), directly and
  # from a display list: yellow, cyan and pink text, exactly Mesa's pixels.
  add_executable(glx_text_glut text_glut.c)
  target_link_libraries(glx_text_glut PRIVATE ${GLX_GLUT_LIB} ${GLX_SYSTEM_GL_LIB})
  glx_test(glx.freeglut_bitmap_text --softgl ${GLX_LIB} --need $<TARGET_FILE:glx_text_glut> ${GLX_SHOT}
    --shot "-o ${CMAKE_CURRENT_BINARY_DIR}/freeglut_text.ppm -t 15 -e 255,255,0,8,150 -e 0,255,255,8,150 -e 255,128,255,8,150"
    --compare 0,0
    -- $<TARGET_FILE:glx_text_glut>)
endif()

# The course's SDL program on sdl12-compat.
find_program(GLX_SDL_CONFIG sdl-config)
if(GLX_SDL_CONFIG AND GLX_GLU_LIB)
  execute_process(COMMAND ${GLX_SDL_CONFIG} --cflags OUTPUT_VARIABLE SDL12_CFLAGS OUTPUT_STRIP_TRAILING_WHITESPACE)
  execute_process(COMMAND ${GLX_SDL_CONFIG} --libs OUTPUT_VARIABLE SDL12_LIBS OUTPUT_STRIP_TRAILING_WHITESPACE)
  separate_arguments(SDL12_CFLAGS)
  separate_arguments(SDL12_LIBS)
  add_executable(glx_course_sdl course_sdl.cpp)
  target_compile_options(glx_course_sdl PRIVATE ${SDL12_CFLAGS} -Wno-unused-parameter)
  target_link_libraries(glx_course_sdl PRIVATE ${SDL12_LIBS} ${GLX_GLU_LIB} ${GLX_SYSTEM_GL_LIB})
  glx_test(glx.course_sdl12 --softgl ${GLX_LIB} --need $<TARGET_FILE:glx_course_sdl> --env SOFTGL_TRACE_GETPROC=1 ${GLX_SHOT}
    --shot "-o ${CMAKE_CURRENT_BINARY_DIR}/course_sdl.ppm ${RED_SHOT}" --compare 8,200
    -- $<TARGET_FILE:glx_course_sdl>)
endif()

# PyOpenGL + GLUT: the system python3 with python3-opengl.
find_program(GLX_PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(GLX_PYTHON3)
  glx_test(glx.pyopengl_red_triangle --softgl ${GLX_LIB} --require-python-module OpenGL ${GLX_SHOT}
    --shot "-o ${CMAKE_CURRENT_BINARY_DIR}/pyopengl.ppm ${RED_SHOT}" --compare 8,200
    -- ${GLX_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/red_triangle_glut.py)
endif()

# SDL2's testshader (libsdl2-tests): GLSL through the ARB shader-object
# entry points it fetches with SDL_GL_GetProcAddress; a smooth triangle and
# a quad through its first shader, run from its directory (it loads
# icon.bmp), compared with Mesa pixel by pixel.
set(GLX_SDL2_TESTS /usr/libexec/installed-tests/SDL2)
if(EXISTS ${GLX_SDL2_TESTS}/testshader)
  glx_test(glx.SDL2_testshader --softgl ${GLX_LIB} --need ${GLX_SDL2_TESTS}/testshader ${GLX_SHOT}
    --shot "-o ${CMAKE_CURRENT_BINARY_DIR}/SDL2_testshader.ppm -t 15 -e 255,255,255,0,40000 -e 0,0,255,60,100 -e 255,0,0,60,100"
    --compare 8,200
    -- sh -c "cd ${GLX_SDL2_TESTS} && exec ./testshader")
endif()

# PyOpenGL-Demo 3.1.1's GLSL demos, unmodified (tests/glx/PIP_SOURCES;
# tools/setup-deps.sh test unpacks them), on the system python3 with
# python3-opengl; each is run from its own directory, as its README says.
# shader_test.py: Lighthouse 3D's toon shader on a glutSolidSphere and cube,
# five intensity steps of (1, 0.5, 0.5), compared with Mesa pixel by pixel.
# torusShader.py: the Orange Book's brick shader on an animated torus (time
# uniform, so the frame depends on when it is grabbed): brick and mortar
# colours present. textureShader.py: a random texture through a colour
# matrix uniform that drifts randomly: the textured quad is there.
if(DEFINED ENV{XDG_CACHE_HOME})
  set(GLX_PYDEMO_DIR "$ENV{XDG_CACHE_HOME}/softgl/sources/PyOpenGL-Demo-3.1.1/OpenGL_Demo")
else()
  set(GLX_PYDEMO_DIR "$ENV{HOME}/.cache/softgl/sources/PyOpenGL-Demo-3.1.1/OpenGL_Demo")
endif()
function(glx_pydemo name script)
  get_filename_component(dir ${GLX_PYDEMO_DIR}/${script} DIRECTORY)
  get_filename_component(file ${script} NAME)
  glx_test(glx.pyopengl_demo_${name} --softgl ${GLX_LIB} --require-python-module OpenGL
    --require-file ${GLX_PYDEMO_DIR}/${script} ${GLX_SHOT} ${ARGN}
    -- ${GLX_PYTHON3} -c "import os, runpy, sys\nos.chdir('${dir}')\nsys.argv = ['${file}']\nrunpy.run_path('${file}', run_name='__main__')")
endfunction()
if(GLX_PYTHON3)
  glx_pydemo(shader_test GLUT/shader_test.py
    --shot "-o ${CMAKE_CURRENT_BINARY_DIR}/pydemo_shader_test.ppm -t 20 -e 255,128,128,8,500 -e 191,96,96,8,500 -e 128,64,64,8,500"
    --compare 8,200)
  glx_pydemo(torus_shader proesch/shaderProg/torusShader.py
    --shot "-o ${CMAKE_CURRENT_BINARY_DIR}/pydemo_torus_shader.ppm -t 20 -e 77,77,77,2,30000 -e 200,60,40,60,2000 -e 150,150,150,60,400")
  glx_pydemo(texture_shader proesch/shaderProg/textureShader.py
    --shot "-o ${CMAKE_CURRENT_BINARY_DIR}/pydemo_texture_shader.ppm -t 20 -e 128,128,128,127,8000")
endif()

# glXUseXFont: the server's "fixed" font as display lists of glBitmap,
# drawn with glCallLists; exactly Mesa's pixels.
if(GLX_SYSTEM_GL_LIB)
  add_executable(glx_usexfont usexfont.c)
  target_link_libraries(glx_usexfont PRIVATE ${GLX_SYSTEM_GL_LIB} ${X11_LIBRARIES})
  glx_test(glx.usexfont --softgl ${GLX_LIB} --need $<TARGET_FILE:glx_usexfont> ${GLX_SHOT}
    --shot "-o ${CMAKE_CURRENT_BINARY_DIR}/usexfont.ppm -t 15 -e 255,255,0,8,150 -e 0,255,0,8,150 -e 0,255,255,8,150"
    --compare 0,0
    -- $<TARGET_FILE:glx_usexfont>)
endif()

# glxgears (mesa-utils): the three gears in their colours (red 0.8,0.1,0;
# green 0,0.8,0.2; blue 0.2,0.2,1, lit) in the 300x300 window, and its
# frame-rate report. Counts are a third of what Mesa's frame shows.
# (No ';' inside the sh -c script: CMake would split the argument there.)
find_program(GLX_GEARS glxgears)
if(GLX_GEARS)
  glx_test(glx.glxgears --softgl ${GLX_LIB} --need ${GLX_GEARS} ${GLX_SHOT}
    --shot "-o ${CMAKE_CURRENT_BINARY_DIR}/glxgears.ppm -t 20 -e 200,30,0,60,5000 -e 0,200,50,60,1200 -e 50,50,230,60,1000"
    -- ${GLX_GEARS})
  glx_test(glx.glxgears_fps --softgl ${GLX_LIB} --need ${GLX_GEARS} --wait --output "frames in [0-9.]+ seconds"
    -- sh -c "timeout -s INT 7 ${GLX_GEARS} || test $? = 124")
  # The same unmodified glxgears with the course's hidden-surface methods
  # (GL_SOFTGL_hidden_surface): the gears are there, and SOFTGL_DEBUG's
  # line says the method drew every frame with no fallback.
  foreach(method depth_sort scanline)
    glx_test(glx.glxgears_${method} --softgl ${GLX_LIB} --need ${GLX_GEARS} ${GLX_SHOT}
      --env SOFTGL_HSR=${method} --env SOFTGL_DEBUG=1
      --output "softgl: hsr ${method}: [0-9]+ polygons, [0-9]+ splits, 0 fallbacks"
      --shot "-o ${CMAKE_CURRENT_BINARY_DIR}/glxgears_${method}.ppm -t 30 -e 200,30,0,60,5000 -e 0,200,50,60,1200 -e 50,50,230,60,1000"
      -- ${GLX_GEARS})
  endforeach()
endif()

# SDL2's and sdl12-compat's own GL test programs (libsdl2-tests,
# libsdl1.2-compat-tests); they fetch GL through glXGetProcAddress.
foreach(prog /usr/libexec/installed-tests/SDL2/testgl2 /usr/libexec/installed-tests/libsdl1.2-compat/testgl)
  if(EXISTS ${prog})
    get_filename_component(pname ${prog} NAME)
    get_filename_component(pdir ${prog} DIRECTORY)
    get_filename_component(pkg ${pdir} NAME)
    glx_test(glx.${pkg}_${pname} --softgl ${GLX_LIB} --need ${prog} --env SOFTGL_TRACE_GETPROC=1 ${GLX_SHOT}
      --shot "-o ${CMAKE_CURRENT_BINARY_DIR}/${pkg}_${pname}.ppm -t 15 -e 255,0,0,90,500 -e 0,0,255,90,500"
      -- ${prog})
  endif()
endforeach()
