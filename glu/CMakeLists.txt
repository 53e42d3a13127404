# softgl's GLU: a separate library layered only on the public GL API, as a real
# GLU is.  Produces lib/libGLU.so.1 (SONAME libGLU.so.1) and lib/libGLU.so.
file(GLOB SOFTGL_GLU_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.c)

add_library(softgl_glu SHARED ${SOFTGL_GLU_SOURCES})
set_target_properties(softgl_glu PROPERTIES
  OUTPUT_NAME GLU
  SOVERSION 1
  C_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON
  # Find softgl next to ourselves in build/lib, wherever the tree is moved.
  BUILD_WITH_INSTALL_RPATH ON
  INSTALL_RPATH "$ORIGIN")
target_include_directories(softgl_glu
  PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_options(softgl_glu PRIVATE -Wl,--enable-new-dtags)

if(TARGET softgl_dropin_GL)
  # Through the libGL.so.1 filter, so libGLU.so.1 records NEEDED libGL.so.1
  # and runs on any libGL, softgl's or Mesa's, as a real GLU does.
  target_link_libraries(softgl_glu PRIVATE softgl_dropin_GL)
else()
  # softgl is not built in this tree (yet): fall back to the system libGL.
  find_library(SOFTGL_GLU_SYSTEM_GL NAMES GL OpenGL REQUIRED)
  target_link_libraries(softgl_glu PRIVATE ${SOFTGL_GLU_SYSTEM_GL})
endif()
target_link_libraries(softgl_glu PRIVATE m)
