# python/: the `formsim` Python module (pybind11, numpy): loading, runs, stepping, control laws
# written in Python (docs/python.md). Built for the interpreter that has numpy: Debian's
# /usr/bin/python3 by default (a python3 earlier on PATH, e.g. pyenv's, may lack it); another
# one with -DPython3_EXECUTABLE=..., none with -DFORMSIM_PYTHON=OFF.
# Uses scenario, sim, plot and os; nothing includes it (tests/tools/check_layering.cmake).
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python the formsim module is built for")
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module NumPy)
if(NOT Python3_Interpreter_FOUND OR NOT Python3_Development.Module_FOUND OR NOT Python3_NumPy_FOUND)
  message(FATAL_ERROR
    "formsim: the Python module needs a Python 3 with its headers and numpy (Debian: python3-dev python3-numpy, "
    "for /usr/bin/python3). Interpreter: '${Python3_EXECUTABLE}' (found: ${Python3_Interpreter_FOUND}), "
    "headers found: ${Python3_Development.Module_FOUND}, numpy found: ${Python3_NumPy_FOUND}. "
    "Pick another interpreter with -DPython3_EXECUTABLE=/path/to/python3, or build without the module: "
    "-DFORMSIM_PYTHON=OFF.")
endif()
set(PYBIND11_NOPYTHON ON)  # Python is found above (FindPython3); pybind11 gives its headers only
find_package(pybind11 2.6 CONFIG)
if(NOT pybind11_FOUND)
  message(FATAL_ERROR "formsim: the Python module needs pybind11 (Debian: pybind11-dev), or -DFORMSIM_PYTHON=OFF.")
endif()

# The static libraries the module links go into a shared object.
set_target_properties(formsim_core formsim_physics formsim_render formsim_os formsim_scenario formsim_sim formsim_plot
  PROPERTIES POSITION_INDEPENDENT_CODE ON)

# The package as Python imports it: <dir>/formsim/{__init__.py, _formsim*.so, _paths.py}. In the
# build tree <dir> is build/python (PYTHONPATH=build/python); installed, FORMSIM_PYTHON_INSTALL_DIR.
set(FORMSIM_PYTHON_BUILD_DIR ${CMAKE_BINARY_DIR}/python CACHE INTERNAL "PYTHONPATH of the build tree's formsim module")
set(FORMSIM_PYTHON_INSTALL_DIR "lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/dist-packages" CACHE STRING
  "Where `cmake --install` puts the formsim Python package, relative to the prefix (on PYTHONPATH: <prefix>/<this>)")

Python3_add_library(formsim_python MODULE WITH_SOABI
  module.cpp step_view.cpp python_law.cpp simulation.cpp run.cpp)
target_include_directories(formsim_python PRIVATE ${FORMSIM_TOOLS_INCLUDES})
target_link_libraries(formsim_python PRIVATE pybind11::headers Python3::NumPy formsim_sim formsim_scenario formsim_plot
  formsim_os formsim_warnings)
set_target_properties(formsim_python PROPERTIES OUTPUT_NAME _formsim LIBRARY_OUTPUT_DIRECTORY ${FORMSIM_PYTHON_BUILD_DIR}/formsim
  CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
# pybind11 code at -O2 gives GCC 12 -Wmaybe-uninitialized false positives in its own headers.
target_compile_options(formsim_python PRIVATE -Wno-maybe-uninitialized)
add_dependencies(formsim_python formsim_gl_osmesa formsim_gl_egl)  # frames=True loads them

# The Python files, copied into the build tree's package on every build.
set(formsim_python_sources __init__.py _yaml.py)
set(formsim_python_outputs)
foreach(f IN LISTS formsim_python_sources)
  add_custom_command(OUTPUT ${FORMSIM_PYTHON_BUILD_DIR}/formsim/${f}
    COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/formsim/${f} ${FORMSIM_PYTHON_BUILD_DIR}/formsim/${f}
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/formsim/${f})
  list(APPEND formsim_python_outputs ${FORMSIM_PYTHON_BUILD_DIR}/formsim/${f})
endforeach()
add_custom_target(formsim_python_files ALL DEPENDS ${formsim_python_outputs})
add_dependencies(formsim_python formsim_python_files)

# Where the GL modules are (frames, video): the interpreter is not next to them, so the package
# tells the loader (render/gl_module.hpp's FORMSIM_GL_MODULE_DIR): in the build tree the build's
# folder, installed the path relative to the package.
set(FORMSIM_PY_GL_DIR "${FORMSIM_GL_MODULE_BUILD_DIR}")
set(FORMSIM_PY_GL_DIR_RELATIVE False)
configure_file(formsim/_paths.py.in ${FORMSIM_PYTHON_BUILD_DIR}/formsim/_paths.py @ONLY)
file(RELATIVE_PATH FORMSIM_PY_GL_DIR /prefix/${FORMSIM_PYTHON_INSTALL_DIR}/formsim /prefix/${CMAKE_INSTALL_LIBDIR}/formsim)
set(FORMSIM_PY_GL_DIR_RELATIVE True)
configure_file(formsim/_paths.py.in ${CMAKE_CURRENT_BINARY_DIR}/install/_paths.py @ONLY)

install(TARGETS formsim_python LIBRARY DESTINATION ${FORMSIM_PYTHON_INSTALL_DIR}/formsim COMPONENT python)
list(TRANSFORM formsim_python_sources PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/formsim/)
install(FILES ${formsim_python_sources} ${CMAKE_CURRENT_BINARY_DIR}/install/_paths.py
  DESTINATION ${FORMSIM_PYTHON_INSTALL_DIR}/formsim COMPONENT python)
