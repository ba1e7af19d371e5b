# pytest of the formsim Python module (tools/python, docs/python.md), one CTest test per file,
# label `python`: ctest -L python. Run with the interpreter the module was built for, the
# build tree's package first on PYTHONPATH, and the formsim program for the comparisons.
set(formsim_pytest_files load stepping laws run gil examples)
set(formsim_pytest_env
  "PYTHONPATH=${FORMSIM_PYTHON_BUILD_DIR}"
  "FORMSIM_EXE=$<TARGET_FILE:formsim>"
  "FORMSIM_SOURCE_DIR=${PROJECT_SOURCE_DIR}"
  "PYTHONDONTWRITEBYTECODE=1"
  "FORMSIM_BUILD_DIR=${CMAKE_BINARY_DIR}"
  "FORMSIM_CMAKE=${CMAKE_COMMAND}"
  "FORMSIM_PYTHON_INSTALL_DIR=${FORMSIM_PYTHON_INSTALL_DIR}"
  "MPLBACKEND=Agg")
foreach(name IN LISTS formsim_pytest_files)
  add_test(NAME python.${name}
    COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/test_${name}.py
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(python.${name} PROPERTIES LABELS python ENVIRONMENT "${formsim_pytest_env}" TIMEOUT 120)
endforeach()
