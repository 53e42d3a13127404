# Hidden-surface removal inside the pipeline (raster/hsr.h): depth sort
# and scan-line against the z-buffer on the same scenes, through the public
# API on an OSMesa context of the static library (no Mesa involved).
add_library(hsr_scenes STATIC hsr_scenes.c hsr_diff.c)
target_include_directories(hsr_scenes PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_SOURCE_DIR}/include)
target_link_libraries(hsr_scenes PUBLIC m)

add_executable(hsr_tests hsr_test.cpp)
target_link_libraries(hsr_tests PRIVATE hsr_scenes softgl_internal GTest::gtest_main)
target_include_directories(hsr_tests PRIVATE ${CMAKE_SOURCE_DIR}/tests/common)
gtest_discover_tests(hsr_tests TEST_PREFIX hsr. DISCOVERY_TIMEOUT 60)
# The method of new contexts from the environment.
add_test(NAME hsr.env_scanline COMMAND hsr_tests --gtest_filter=HsrEnv.*)
set_tests_properties(hsr.env_scanline PROPERTIES ENVIRONMENT SOFTGL_HSR=scanline)

# tests/ref's scenes under each method against the z-buffer (softgl's
# libOSMesa in a separate process; PNGs compared with Pillow).
find_package(Python3 COMPONENTS Interpreter)
# (tests/ref is configured after this folder: its target is named, not tested for)
if(NOT SOFTGL_SANITIZE AND EXISTS ${CMAKE_SOURCE_DIR}/tests/ref/CMakeLists.txt AND Python3_Interpreter_FOUND)
  add_test(NAME hsr.ref_scenes
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/ref_scenes_hsr.py $<TARGET_FILE:sgl_scene>
            ${SOFTGL_LIB_DIR} ${CMAKE_BINARY_DIR}/hsr-out)
  set_tests_properties(hsr.ref_scenes PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 900)
endif()

# The main job's hidden-surface figure (examples/course.c): the same
# scene's images under each method equal, and no fallback.
if(TARGET softgl_course)
  add_test(NAME hsr.course_figure
           COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/course_figure.sh $<TARGET_FILE:softgl_course>
                   ${CMAKE_CURRENT_BINARY_DIR}/course_figure_out)
endif()
