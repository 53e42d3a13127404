# SOFTGL_EXPORT (issue 10, part 2; docs/EXPORT.md): an unmodified freeglut
# program runs on softgl's libGL.so.1 under a private Xvfb (tests/glx's
# run_x.sh) with SOFTGL_EXPORT set; the page it leaves is rasterized
# (rsvg-convert, pdftoppm) and compared with the frame the program read back
# itself before its swap. Bounds: pixels differing by more than 8 of 255 in
# a channel, measured (docs/EXPORT.md) and rounded up; they are the edges,
# which the page's rasterizer antialiases and softgl does not.
find_library(EXPORT_GLUT_LIB glut)
if(EXPORT_GLUT_LIB)
add_executable(export_scene_glut export_scene_glut.c)
target_link_libraries(export_scene_glut PRIVATE ${EXPORT_GLUT_LIB} ${SOFTGL_MESA_GL})

set(EXPORT_RUN ${CMAKE_CURRENT_SOURCE_DIR}/run_export.sh)
function(export_test name format tol max)
  add_test(NAME export.${name}
    COMMAND ${EXPORT_RUN} ${CMAKE_SOURCE_DIR}/tests/glx/run_x.sh ${SOFTGL_LIB_DIR} $<TARGET_FILE:export_scene_glut>
            ${CMAKE_CURRENT_BINARY_DIR}/${name} ${format} ${tol} ${max})
  set_tests_properties(export.${name} PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 120 LABELS glx)
endfunction()
# 320x240 = 76800 pixels; measured 1955 (SVG) and 1429 (PDF: pdftoppm resamples the bitmap text).
export_test(freeglut_svg svg 8 3000)
export_test(freeglut_pdf pdf 8 2000)
export_test(freeglut_eps eps 8 0)
endif()

# In-process: OSMesa contexts of the static library (glFinish and
# OSMesaGetColorBuffer end frames; the pages read back as text).
add_executable(export_tests export_test.cpp)
target_link_libraries(export_tests PRIVATE softgl_internal GTest::gtest_main)
target_include_directories(export_tests PRIVATE ${CMAKE_SOURCE_DIR}/tests/common)
gtest_discover_tests(export_tests TEST_PREFIX export. DISCOVERY_TIMEOUT 60)
