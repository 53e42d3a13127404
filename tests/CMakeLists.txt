# Each test area lives in its own folder with its own CMakeLists.txt; a folder
# is picked up as soon as it exists, so areas can be worked on independently.
find_package(GTest REQUIRED)
include(GoogleTest)

file(GLOB SOFTGL_TEST_AREAS LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(area ${SOFTGL_TEST_AREAS})
  if(IS_DIRECTORY ${area} AND EXISTS ${area}/CMakeLists.txt)
    add_subdirectory(${area})
  endif()
endforeach()
