# The libraries of the softgl Python package (python/softgl, built into a
# wheel by scikit-build-core from pyproject.toml with -DSOFTGL_PYTHON=ON).
# Component "python" only, so the wheel gets these files and nothing of the
# ordinary install (headers, pkg-config, CMake package, softgl-run).
#
# Each file is installed under its SONAME (a wheel is a zip: it cannot hold
# the libsoftgl.so -> libsoftgl.so.0 -> libsoftgl.so.0.1.0 symlink chain),
# all in one folder, softgl/_libs. That keeps the RUNPATH $ORIGIN of the
# drop-in filters and of libGLU working unchanged: libOSMesa.so.8 and
# libGL.so.1 find their filtee libsoftgl.so.0, and libGLU.so.1 its NEEDED
# libGL.so.1, beside themselves. softgl/_lib.py loads them by absolute path.
set(SOFTGL_PYTHON_LIBDIR softgl/_libs)
set(SOFTGL_PYTHON_LIBS "softgl:libsoftgl.so.${PROJECT_VERSION_MAJOR}" "softgl_dropin_OSMesa:libOSMesa.so.8"
                       "softgl_dropin_GL:libGL.so.1")
if(TARGET softgl_glu)
  list(APPEND SOFTGL_PYTHON_LIBS "softgl_glu:libGLU.so.1")
endif()
set(SOFTGL_PYTHON_TARGETS "")
foreach(spec ${SOFTGL_PYTHON_LIBS})
  string(REPLACE ":" ";" parts ${spec})
  list(GET parts 0 t)
  list(GET parts 1 soname)
  install(FILES $<TARGET_FILE:${t}> DESTINATION ${SOFTGL_PYTHON_LIBDIR} RENAME ${soname} COMPONENT python)
  list(APPEND SOFTGL_PYTHON_TARGETS ${t})
endforeach()
# What the wheel build asks for (tool.scikit-build build.targets): these
# libraries only, not the examples or the test suite.
add_custom_target(softgl_python_libs)
add_dependencies(softgl_python_libs ${SOFTGL_PYTHON_TARGETS})
