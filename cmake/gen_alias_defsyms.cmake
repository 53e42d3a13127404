# Writes the linker options that export the registry's extension names of
# core commands (glActiveTextureARB = glActiveTexture, glBlendEquationEXT =
# glBlendEquation, ...) from libsoftgl, as Mesa exports them (cmake -P).
#
# The pairs come from src/api/proc_table.c (generated from the registry's
# <alias> elements for the extensions softgl lists). An alias is exported
# as the same address as its core function (ld --defsym): one function,
# so display-list semantics and errors are the core command's. A pair is
# written only when the core function is defined in softgl's objects and
# the alias is not (a hand-written glFooEXT wins), so nothing is exported
# that softgl does not implement. Runs before every link of libsoftgl.
#
# -DNM=<nm> -DPROC_TABLE=<proc_table.c> -DOBJECT_LIST=<file, one .o a line>
# -DOUT=<response file for ld>
cmake_policy(SET CMP0057 NEW)
file(STRINGS ${OBJECT_LIST} objects)
execute_process(COMMAND ${NM} --defined-only ${objects} OUTPUT_VARIABLE syms RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "nm failed on softgl's objects")
endif()
string(REGEX MATCHALL "[0-9a-f]+ [TW] [A-Za-z_][A-Za-z0-9_]*" defs "${syms}")
set(defined "")
foreach(d ${defs})
  string(REGEX REPLACE "^[0-9a-f]+ [TW] " "" name "${d}")
  list(APPEND defined ${name})
endforeach()
file(STRINGS ${PROC_TABLE} rows REGEX "^    {\"[A-Za-z0-9_]+\", [A-Za-z0-9_]+, [A-Za-z0-9_]+},$")
set(out "")
set(count 0)
foreach(row ${rows})
  string(REGEX MATCH "^    {\"([A-Za-z0-9_]+)\", [A-Za-z0-9_]+, ([A-Za-z0-9_]+)},$" m "${row}")
  set(alias ${CMAKE_MATCH_1})
  set(core ${CMAKE_MATCH_2})
  if(core STREQUAL "NULL" OR alias IN_LIST defined OR NOT core IN_LIST defined)
    continue()
  endif()
  string(APPEND out "--defsym=${alias}=${core}\n")
  math(EXPR count "${count} + 1")
endforeach()
set(tmp ${OUT}.tmp)
file(WRITE ${tmp} "${out}")
execute_process(COMMAND ${CMAKE_COMMAND} -E copy_if_different ${tmp} ${OUT})
file(REMOVE ${tmp})
