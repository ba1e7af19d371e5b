# The formsim program links no GL library (GitHub issue 17): OSMesa, LLVM, Mesa's glapi,
# glvnd's libGL/libOpenGL/libEGL and FreeType are loaded only with a GL module, when frames
# are asked for. ldd lists what the dynamic loader maps at start-up, direct and indirect.
# As a control, the OSMesa module must list libOSMesa and libLLVM (so the pattern matches
# what ldd prints here).
# Usage: cmake -DFORMSIM=<program> -DMODULE=<libformsim-gl-osmesa.so> -P check_no_gl_linked.cmake
set(gl_pattern "lib(OSMesa|LLVM|glapi|GL|GLX|OpenGL|EGL|gallium|gbm|freetype)[-.0-9]*\\.so")
foreach(file IN ITEMS "${FORMSIM}" "${MODULE}")
  execute_process(COMMAND ldd "${file}" OUTPUT_VARIABLE out ERROR_VARIABLE err RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "ldd ${file} failed (${rc}): ${err}")
  endif()
  set(ldd_${file} "${out}")
endforeach()
string(REGEX MATCHALL "${gl_pattern}" found "${ldd_${FORMSIM}}")
if(found)
  message(FATAL_ERROR "formsim links GL libraries: ${found}\n${ldd_${FORMSIM}}")
endif()
foreach(lib IN ITEMS libOSMesa libLLVM)
  if(NOT ldd_${MODULE} MATCHES "${lib}")
    message(FATAL_ERROR "control failed: ${MODULE} does not list ${lib}:\n${ldd_${MODULE}}")
  endif()
endforeach()
string(REGEX MATCHALL "\n" lines "${ldd_${FORMSIM}}")
list(LENGTH lines n)
message(STATUS "formsim maps ${n} libraries, none of them GL; the OSMesa module lists OSMesa and LLVM")
