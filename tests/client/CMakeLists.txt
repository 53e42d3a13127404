# A real client: PyOpenGL on OSMesa, softgl (build/lib) against Mesa.
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  add_test(NAME client.pyopengl_osmesa
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/osmesa_client.py
            compare ${SOFTGL_LIB_DIR} ${CMAKE_BINARY_DIR}/ref-out/client ${SOFTGL_MESA_OSMESA})
  # 77: PyOpenGL not importable (the script says so); .ci/run installs it
  set_tests_properties(client.pyopengl_osmesa PROPERTIES
    SKIP_RETURN_CODE 77 LABELS "ref;client" TIMEOUT 600)
else()
  message(WARNING "tests/client: no Python 3 interpreter, PyOpenGL client test not registered")
endif()
