# The Python module `ardl` (pybind11): a package folder in the build tree, python/ardl with the
# extension _ardl next to __init__.py. Use it with PYTHONPATH=<build>/python. NO_EXTRAS: no link-time
# optimisation (it tripled the build time; the bindings only forward to libardl).
find_package(Python3 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 CONFIG REQUIRED)
pybind11_add_module(ardl_python MODULE NO_EXTRAS
  src/module.cpp src/bind_model.cpp src/bind_dynamics.cpp src/bind_regressors.cpp
  src/bind_identification.cpp src/bind_control.cpp src/bind_learning.cpp)
set_target_properties(ardl_python PROPERTIES OUTPUT_NAME _ardl
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python/ardl)
target_link_libraries(ardl_python PRIVATE ardl::ardl)
if(TARGET ardl::sim)
  target_sources(ardl_python PRIVATE src/bind_sim.cpp)
  target_link_libraries(ardl_python PRIVATE ardl::sim)
  target_compile_definitions(ardl_python PRIVATE ARDL_PYTHON_SIM)
endif()
target_compile_options(ardl_python PRIVATE -Wall -Wextra)
configure_file(ardl/__init__.py ${CMAKE_BINARY_DIR}/python/ardl/__init__.py COPYONLY)
configure_file(ardl/plot.py ${CMAKE_BINARY_DIR}/python/ardl/plot.py COPYONLY)

# Installed as Debian lays out Python packages (<prefix>/lib/python3/dist-packages/ardl: on the
# path of /usr/bin/python3 for the prefix /usr, else through PYTHONPATH); the extension finds
# libardl relative to itself.
set(ARDL_PYTHON_INSTALL_DIR lib/python3/dist-packages CACHE STRING
    "Where the Python package ardl is installed, relative to the prefix")
file(RELATIVE_PATH ARDL_PYTHON_TO_LIB /${ARDL_PYTHON_INSTALL_DIR}/ardl /${CMAKE_INSTALL_LIBDIR})
set_target_properties(ardl_python PROPERTIES INSTALL_RPATH "$ORIGIN/${ARDL_PYTHON_TO_LIB}")
install(TARGETS ardl_python LIBRARY DESTINATION ${ARDL_PYTHON_INSTALL_DIR}/ardl)
install(FILES ardl/__init__.py ardl/plot.py DESTINATION ${ARDL_PYTHON_INSTALL_DIR}/ardl)
set(ARDL_PYTHON_PATH ${CMAKE_BINARY_DIR}/python PARENT_SCOPE)
