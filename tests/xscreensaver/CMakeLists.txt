# Debian's xscreensaver GL hacks (issue 12) on softgl's EGL and on Mesa, side
# by side (run_hacks.py): every hack that renders on Mesa must render on
# softgl, with libsoftgl and no Mesa library mapped. make test runs the fixed
# sample in sample.txt (about 2 minutes); all 125 hacks take about 17
# minutes: configure with -DSOFTGL_LONG_TESTS=ON for xscreensaver.all, or run
#   tests/xscreensaver/run_hacks.py --libdir build/lib --all --out out/xss
find_package(Python3 COMPONENTS Interpreter REQUIRED)
add_test(NAME xscreensaver.sample
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/run_hacks.py
          --libdir ${SOFTGL_LIB_DIR}
          --hacks ${CMAKE_CURRENT_SOURCE_DIR}/sample.txt
          --expected ${CMAKE_CURRENT_SOURCE_DIR}/expected.txt
          --out ${CMAKE_CURRENT_BINARY_DIR}/sample)
set_tests_properties(xscreensaver.sample PROPERTIES LABELS "xscreensaver;egl" SKIP_RETURN_CODE 77 TIMEOUT 600)
if(SOFTGL_LONG_TESTS)
  add_test(NAME xscreensaver.all
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/run_hacks.py
            --libdir ${SOFTGL_LIB_DIR} --all
            --expected ${CMAKE_CURRENT_SOURCE_DIR}/expected.txt
            --out ${CMAKE_CURRENT_BINARY_DIR}/all)
  set_tests_properties(xscreensaver.all PROPERTIES LABELS "xscreensaver;egl;long" SKIP_RETURN_CODE 77 TIMEOUT 2400)
endif()
