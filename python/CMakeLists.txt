# The Python module `hexgap` for Debian's python3 (pybind11 from Debian):
# the compiled core _hexgap next to the pure-Python package in
# ${CMAKE_CURRENT_BINARY_DIR}/hexgap, importable with that folder's parent on
# PYTHONPATH. Skipped, with a warning, when pybind11 or the Python headers
# are missing (scripts/install-deps.sh installs them).
if(NOT Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3)  # Debian's, with numpy and meshio (not a pyenv build first on PATH)
endif()
find_package(Python 3 COMPONENTS Interpreter Development.Module)
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 CONFIG QUIET)
if(NOT Python_FOUND OR NOT pybind11_FOUND)
  message(WARNING "hexgap: the Python module is not built (needs python3-dev and pybind11-dev)")
  return()
endif()
pybind11_add_module(_hexgap hexgap_module.cpp)
target_link_libraries(_hexgap PRIVATE hexgap_cli_options hexgap_cli_validation hexgap_algorithms hexgap_robust
  hexgap_io hexgap_kernel nlohmann_json::nlohmann_json)
set_target_properties(_hexgap PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/hexgap)
configure_file(hexgap/__init__.py ${CMAKE_CURRENT_BINARY_DIR}/hexgap/__init__.py COPYONLY)
# `cmake --install`: the package under PREFIX/lib/python3/dist-packages
# (Debian's layout for its python3; put that folder on PYTHONPATH for
# another prefix than /usr).
install(TARGETS _hexgap LIBRARY DESTINATION lib/python3/dist-packages/hexgap)
install(FILES hexgap/__init__.py DESTINATION lib/python3/dist-packages/hexgap)
set(HEXGAP_PYTHON_PATH ${CMAKE_CURRENT_BINARY_DIR} PARENT_SCOPE)
set(HEXGAP_PYTHON_EXECUTABLE ${Python_EXECUTABLE} PARENT_SCOPE)
