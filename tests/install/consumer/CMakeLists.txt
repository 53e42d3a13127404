# A downstream project using the installed CMake package.
cmake_minimum_required(VERSION 3.16)
project(softgl_consumer C)
find_package(softgl 0 REQUIRED)
add_executable(consumer ../osmesa_client.c)
target_link_libraries(consumer PRIVATE softgl::OSMesa softgl::GL)
