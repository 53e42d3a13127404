# Benchmark (not a test): bench/run.sh runs sgl_bench on softgl and Mesa.
# Linked by soname without rpath, like tests/ref, so LD_LIBRARY_PATH alone
# chooses the implementation; system headers only.
set_property(DIRECTORY PROPERTY INCLUDE_DIRECTORIES "")
set_property(DIRECTORY PROPERTY LINK_DIRECTORIES "")
add_executable(sgl_bench sgl_bench.c)
target_compile_options(sgl_bench PRIVATE -O2)
set_target_properties(sgl_bench PROPERTIES SKIP_BUILD_RPATH TRUE)
target_link_libraries(sgl_bench PRIVATE -l:libOSMesa.so.8 m)
