# The main job: the course's Part I listings rendered headlessly to PNG.
# The hidden-surface figure draws tests/hsr's scene and compares its images
# as tests/hsr does (compiled in, like bench/hsr_bench).
find_package(PNG REQUIRED)
add_executable(softgl_course course.c png_out.c ${CMAKE_SOURCE_DIR}/tests/hsr/hsr_scenes.c
                             ${CMAKE_SOURCE_DIR}/tests/hsr/hsr_diff.c)
target_link_libraries(softgl_course PRIVATE softgl softgl_glu PNG::PNG m)
target_include_directories(softgl_course PRIVATE ${CMAKE_SOURCE_DIR}/include ${CMAKE_SOURCE_DIR}/tests/hsr)
add_subdirectory(part2)
