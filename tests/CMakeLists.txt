# Each test area lives in its own folder with its own CMakeLists.txt; a folder
# is picked up as soon as it exists, so areas can be worked on independently.
find_package(GTest REQUIRED)
include(GoogleTest)

# In the sanitizer build (SOFTGL_SANITIZE=ON) only the areas whose tests
# run softgl inside their own instrumented process are built: a test that
# starts an uninstrumented program (Mesa reference runs, X clients, Python)
# cannot load an ASan-built libsoftgl.
set(SOFTGL_SANITIZER_AREAS pipeline api light lists pixels eval texture course fuzz)

file(GLOB SOFTGL_TEST_AREAS LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(area ${SOFTGL_TEST_AREAS})
  get_filename_component(area_name ${area} NAME)
  if(SOFTGL_SANITIZE AND NOT area_name IN_LIST SOFTGL_SANITIZER_AREAS)
    continue()
  endif()
  if(IS_DIRECTORY ${area} AND EXISTS ${area}/CMakeLists.txt)
    add_subdirectory(${area})
  endif()
endforeach()
