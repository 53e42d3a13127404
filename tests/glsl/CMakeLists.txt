# The GLSL compiler's parts (issue 9), unit-tested through their internal C
# interfaces in softgl_internal (no Mesa, no context). Each part keeps its
# own block below.

# --- glsl-ir: the built-in functions (GLSL 1.20 §8) and the IR interpreter ---
add_executable(glsl_builtin_math_tests builtin_math_test.cpp)
target_link_libraries(glsl_builtin_math_tests PRIVATE softgl_internal GTest::gtest_main)
gtest_discover_tests(glsl_builtin_math_tests DISCOVERY_TIMEOUT 60)
add_executable(glsl_ir_tests ir_test.cpp)
target_link_libraries(glsl_ir_tests PRIVATE softgl_internal GTest::gtest_main)
# twice: the interpreter's AVX2 copy (where the CPU has it) and its SSE2 copy
gtest_discover_tests(glsl_ir_tests DISCOVERY_TIMEOUT 60)
gtest_discover_tests(glsl_ir_tests DISCOVERY_TIMEOUT 60 TEST_PREFIX sse2.
                     PROPERTIES ENVIRONMENT SOFTGL_AVX2=0)
# the interpreter's cost per fragment under callgrind (see the file); here
# only a smoke run that checks its result
add_executable(glsl_ir_bench ir_bench.c)
target_link_libraries(glsl_ir_bench PRIVATE softgl_internal)
add_test(NAME glsl.ir_bench_smoke COMMAND glsl_ir_bench 3)
# The C references in these tests compute with builtin_math.h's inline
# functions: no contraction into FMAs there either (src/CMakeLists.txt).
target_compile_options(glsl_builtin_math_tests PRIVATE -ffp-contract=off)
target_compile_options(glsl_ir_tests PRIVATE -ffp-contract=off)
target_compile_options(glsl_ir_bench PRIVATE -ffp-contract=off)
# --- end glsl-ir ---

# --- glsl-pp: the preprocessor's rules one by one, a run over every piglit
# shader (when Debian's piglit is installed), a bounded mutation fuzz and
# allocation-failure injection ---
add_executable(glsl_preprocess_tests preprocess_test.cpp preprocess_corpus_test.cpp preprocess_fuzz_test.cpp)
target_compile_definitions(glsl_preprocess_tests PRIVATE SOFTGL_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
target_link_libraries(glsl_preprocess_tests PRIVATE softgl_internal GTest::gtest_main)
gtest_discover_tests(glsl_preprocess_tests DISCOVERY_TIMEOUT 60)

# Allocation-failure injection: malloc, calloc and realloc of the
# preprocessor's objects (from the static softgl_internal) go through the
# test's __wrap_ functions.
add_executable(glsl_pp_alloc_tests preprocess_alloc_test.cpp)
target_link_libraries(glsl_pp_alloc_tests PRIVATE softgl_internal GTest::gtest_main)
target_link_options(glsl_pp_alloc_tests PRIVATE -Wl,--wrap=malloc,--wrap=calloc,--wrap=realloc)
gtest_discover_tests(glsl_pp_alloc_tests DISCOVERY_TIMEOUT 60)
# --- end glsl-pp ---


# --- glsl-front: the front end (lexer, parser, types, semantics, constant
# folding), its driver softgl-glslc, the piglit glslparser verdicts and a
# mutation fuzz ---
add_executable(softgl-glslc softgl_glslc.c)
target_link_libraries(softgl-glslc PRIVATE softgl_internal)

add_executable(glsl_frontend_tests frontend_test.cpp)
target_link_libraries(glsl_frontend_tests PRIVATE softgl_internal GTest::gtest_main)
gtest_discover_tests(glsl_frontend_tests DISCOVERY_TIMEOUT 60)

# piglit's 2,161 core glslparser shaders against the checked-in verdicts
# (skipped, saying why, when piglit is not installed).
add_executable(glsl_glslparser_tests glslparser_test.cpp)
target_link_libraries(glsl_glslparser_tests PRIVATE softgl_internal GTest::gtest_main)
target_compile_definitions(glsl_glslparser_tests PRIVATE
  SOFTGL_GLSL_EXPECTED="${CMAKE_CURRENT_SOURCE_DIR}/glslparser_expected.tsv")
gtest_discover_tests(glsl_glslparser_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "glsl;piglit")

# Bounded, deterministic mutation fuzz of the whole compile (ASan/UBSan in
# the sanitizer build).
add_executable(glsl_frontend_fuzz_tests frontend_fuzz_test.cpp)
target_link_libraries(glsl_frontend_fuzz_tests PRIVATE softgl_internal GTest::gtest_main)
target_compile_definitions(glsl_frontend_fuzz_tests PRIVATE
  SOFTGL_GLSL_EXPECTED="${CMAKE_CURRENT_SOURCE_DIR}/glslparser_expected.tsv")
gtest_discover_tests(glsl_frontend_fuzz_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS glsl)
# --- end glsl-front ---

# --- glsl-lower: lowering the typed tree into the IR, run on 64 lanes and one
# (lower_harness.h is the test linker the built-in library's tests share),
# and every piglit shader that compiles lowered without a crash ---
add_executable(glsl_lower_tests lower_test.cpp)
target_link_libraries(glsl_lower_tests PRIVATE softgl_internal GTest::gtest_main)
target_compile_options(glsl_lower_tests PRIVATE -ffp-contract=off)
gtest_discover_tests(glsl_lower_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS glsl)
add_executable(glsl_lower_corpus_tests lower_corpus_test.cpp)
target_link_libraries(glsl_lower_corpus_tests PRIVATE softgl_internal GTest::gtest_main)
gtest_discover_tests(glsl_lower_corpus_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "glsl;piglit")
add_executable(glsl_lower_piglit_exec_tests lower_piglit_exec_test.cpp)
target_link_libraries(glsl_lower_piglit_exec_tests PRIVATE softgl_internal GTest::gtest_main)
gtest_discover_tests(glsl_lower_piglit_exec_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "glsl;piglit")
# --- end glsl-lower ---

# --- glsl-builtins: lowering's built-in functions (GLSL 1.20 §8) from GLSL
# source, against builtin_math and the constant folder ---
add_executable(glsl_lower_builtin_tests lower_builtin_test.cpp)
target_link_libraries(glsl_lower_builtin_tests PRIVATE softgl_internal GTest::gtest_main)
# the C references compute with builtin_math.h's inline functions
target_compile_options(glsl_lower_builtin_tests PRIVATE -ffp-contract=off)
# twice, like glsl_ir_tests: the interpreter's AVX2 copy and its SSE2 copy
gtest_discover_tests(glsl_lower_builtin_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS glsl)
gtest_discover_tests(glsl_lower_builtin_tests DISCOVERY_TIMEOUT 60 TEST_PREFIX sse2.
                     PROPERTIES LABELS glsl ENVIRONMENT SOFTGL_AVX2=0)
# --- end glsl-builtins ---

# --- glsl-link: the program linker's tables and errors from real shaders ---
add_executable(glsl_link_tests link_test.cpp)
target_link_libraries(glsl_link_tests PRIVATE softgl_internal GTest::gtest_main)
gtest_discover_tests(glsl_link_tests DISCOVERY_TIMEOUT 60)
# --- end glsl-link ---

# GLSL ES 1.00 (an OpenGL ES 2.0 context's shaders, docs/GLES2.md).
add_executable(glsl_es_tests glsl_es_test.cpp)
target_link_libraries(glsl_es_tests PRIVATE softgl_internal GTest::gtest_main)
gtest_discover_tests(glsl_es_tests DISCOVERY_TIMEOUT 60)
