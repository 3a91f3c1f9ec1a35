# Tools/Python: the module `acres` (pybind11, Debian pybind11-dev / python3-pybind11), built into build/python so that
#   PYTHONPATH=build/python python3 -c "import acres"
# works after Tools/Terramechanics/build.sh. Docs/Sweeps.md, README.md.
# Debian's pybind11, numpy, pandas and pytest are installed for /usr/bin/python3; a python3 earlier on the PATH
# (pyenv, a venv) has none of them, so the module is built for Debian's interpreter when there is one.
if(NOT Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module QUIET)
find_package(pybind11 CONFIG QUIET)
if(NOT pybind11_FOUND OR NOT Python3_FOUND)
  message(STATUS "pybind11 or the Python headers not found (pybind11-dev, python3-dev): the module acres is not built")
  return()
endif()
pybind11_add_module(acres MODULE AcresModule.cpp)
target_link_libraries(acres PRIVATE TerramechanicsTooling acres_warnings)
set_target_properties(acres PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python)
