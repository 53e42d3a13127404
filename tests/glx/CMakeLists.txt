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
