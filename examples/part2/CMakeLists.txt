# softgl_course_part2: one PNG per Part II algorithm of the course notes,
# drawn with the course module (include/softgl/course.h) of libsoftgl.
find_package(PNG REQUIRED)
add_executable(softgl_course_part2 part2.c figures_raster.c figures_colour.c figures_hsr.c
               ${CMAKE_CURRENT_SOURCE_DIR}/../png_out.c)
target_link_libraries(softgl_course_part2 PRIVATE softgl PNG::PNG m)
target_include_directories(softgl_course_part2 PRIVATE ${CMAKE_SOURCE_DIR}/include ${CMAKE_CURRENT_SOURCE_DIR}/..)
