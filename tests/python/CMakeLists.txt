# The softgl Python package (python/softgl, pyproject.toml): pytest against
# the build tree's libraries (SOFTGL_LIBDIR=build/lib), plus the wheel built
# and installed in a fresh venv (test_wheel.py). Label "python".
#
# The Python is the one tools/setup-deps.sh installed the test packages for
# (numpy, pytest, scikit-image, dask[distributed], tqdm, PyOpenGL,
# scikit-build-core, build): python3 on PATH.
find_package(Python3 COMPONENTS Interpreter)
if(NOT Python3_Interpreter_FOUND)
  add_test(NAME python.missing COMMAND sh -c "echo 'no Python 3 interpreter: run tools/setup-deps.sh test'; exit 1")
  return()
endif()

# The C half of the PyOpenGL comparison: the same scene from C on softgl's
# OSMesa (the drop-in, found beside itself through the build's RUNPATH).
add_executable(python_c_triangle c_triangle.c)
target_link_libraries(python_c_triangle PRIVATE softgl_dropin_OSMesa)
target_include_directories(python_c_triangle PRIVATE ${PROJECT_SOURCE_DIR}/include)

# Two ctest entries so that ctest -j runs them side by side: the package
# against build/lib, and the wheel (which compiles the libraries again, in
# its own incremental build folder under work/).
set(PY_ENV "SOFTGL_LIBDIR=${SOFTGL_LIB_DIR};PYTHONPATH=${PROJECT_SOURCE_DIR}/python;SOFTGL_C_TRIANGLE=$<TARGET_FILE:python_c_triangle>;SOFTGL_SOURCE_DIR=${PROJECT_SOURCE_DIR};SOFTGL_PY_WORK=${CMAKE_CURRENT_BINARY_DIR}/work")
add_test(NAME python.package
  COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider --ignore=${CMAKE_CURRENT_SOURCE_DIR}/test_wheel.py
          ${CMAKE_CURRENT_SOURCE_DIR}
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
add_test(NAME python.wheel
  COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/test_wheel.py
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(python.package python.wheel PROPERTIES LABELS python TIMEOUT 900 ENVIRONMENT "${PY_ENV}")
