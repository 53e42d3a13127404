# The main job: the course's Part I listings rendered headlessly to PNG.
find_package(PNG REQUIRED)
add_executable(softgl_course course.c png_out.c)
target_link_libraries(softgl_course PRIVATE softgl softgl_glu PNG::PNG m)
target_include_directories(softgl_course PRIVATE ${CMAKE_SOURCE_DIR}/include)
add_subdirectory(part2)
