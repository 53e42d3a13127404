# ctest bench.sgl_bench_smoke: sgl_bench renders one 64x48 frame of each
# scene on softgl (LD_LIBRARY_PATH=LIBDIR) and prints one result line per
# scene, with no GL error. Times are printed, never checked.
execute_process(COMMAND ${BENCH} --list OUTPUT_VARIABLE scenes RESULT_VARIABLE rc)
if(NOT rc EQUAL 0 OR scenes STREQUAL "")
  message(FATAL_ERROR "sgl_bench --list failed (${rc})")
endif()
string(REPLACE "\n" ";" scenes "${scenes}")
list(FILTER scenes EXCLUDE REGEX "^$")
execute_process(COMMAND ${CMAKE_COMMAND} -E env LD_LIBRARY_PATH=${LIBDIR} SOFTGL_THREADS=2
                        ${BENCH} --size 64x48 --frames 1 --runs 1
                OUTPUT_VARIABLE out ERROR_VARIABLE err RESULT_VARIABLE rc)
message("${out}${err}")
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "sgl_bench exited with ${rc}")
endif()
if(NOT out MATCHES "(^|\n)# lib [^\n]*libsoftgl")
  message(FATAL_ERROR "sgl_bench did not run libsoftgl from ${LIBDIR}")
endif()
if(out MATCHES "GL error|does not hold")
  message(FATAL_ERROR "a scene raised a GL error or left its buffer unwritten")
endif()
foreach(s IN LISTS scenes)
  # name, ms/frame, fragments, primitives, unit, target
  if(NOT out MATCHES "\n${s} +[0-9.]+ +-?[0-9]+ +[0-9]+ +[a-z]+ +[0-9.]+\n")
    message(FATAL_ERROR "no result line for scene ${s}")
  endif()
endforeach()
list(LENGTH scenes n)
message("all ${n} scenes printed a result line")
