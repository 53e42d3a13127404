# Multisample rendering (GL_ARB_multisample; fb/sample_store.h,
# fragment/multisample.h, raster/multisample.h) on softgl's headless EGL
# pbuffers, linked like tests/egl's egl_api_test. Run by hand without
# LD_LIBRARY_PATH, the same program measures Mesa's llvmpipe.
if(SOFTGL_MESA_EGL AND SOFTGL_MESA_GL)
  add_executable(multisample_test multisample_test.cpp)
  target_include_directories(multisample_test PRIVATE ${CMAKE_SOURCE_DIR}/include)
  target_link_libraries(multisample_test PRIVATE ${SOFTGL_MESA_EGL} ${SOFTGL_MESA_GL} GTest::gtest)
  add_dependencies(multisample_test softgl_dropin_EGL softgl_dropin_GL)
  gtest_discover_tests(multisample_test DISCOVERY_MODE PRE_TEST TEST_PREFIX multisample.
    PROPERTIES ENVIRONMENT "LD_LIBRARY_PATH=${SOFTGL_LIB_DIR};DISPLAY=;EGL_PLATFORM=" LABELS multisample)
endif()
