# The Python front end: the extension module subtask._core and the package `subtask` around it,
# laid out in build/python/subtask (PYTHONPATH=build/python). Built only where pybind11 and
# Debian's Python (/usr/bin/python3, the interpreter with numpy) are found.
set(PYBIND11_FINDPYTHON ON)
if(EXISTS /usr/bin/python3 AND NOT Python_EXECUTABLE)
  set(Python_EXECUTABLE /usr/bin/python3)
endif()
find_package(pybind11 2.10 CONFIG QUIET)
if(NOT pybind11_FOUND)
  message(STATUS "pybind11 not found: the Python module is not built")
  return()
endif()

set(package_dir ${CMAKE_BINARY_DIR}/python/subtask)
pybind11_add_module(subtask_python NO_EXTRAS src/module.cpp src/model.cpp src/controller.cpp src/simulation.cpp
  src/sweep.cpp src/recording.cpp src/samples.cpp src/participant.cpp src/driver.cpp src/trajectory_node.cpp
  src/controller_node.cpp)
target_link_libraries(subtask_python PRIVATE subtask::core subtask::urdf subtask::runtime subtask::plant_engines
  subtask::dds_recording subtask::plant_node subtask::trajectory_node
  subtask::controller_node subtask_warnings)
set_target_properties(subtask_python PROPERTIES OUTPUT_NAME _core LIBRARY_OUTPUT_DIRECTORY ${package_dir})
foreach(file __init__.py node.py _sweep.py)
  configure_file(subtask/${file} ${package_dir}/${file} COPYONLY)
endforeach()
set(SUBTASK_PYTHON ${Python_EXECUTABLE} CACHE INTERNAL "the interpreter the module is built for")


# `cmake --install build [--component python]`: the package into the interpreter's site
# directory under the prefix (/usr/local/lib/python3.11/dist-packages on Debian 12, on its path).
set(SUBTASK_PYTHON_INSTALL_DIR "lib/python${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}/dist-packages"
  CACHE STRING "where `cmake --install` puts the Python package, relative to the prefix")
install(TARGETS subtask_python LIBRARY DESTINATION ${SUBTASK_PYTHON_INSTALL_DIR}/subtask COMPONENT python)
install(FILES subtask/__init__.py subtask/node.py subtask/_sweep.py DESTINATION ${SUBTASK_PYTHON_INSTALL_DIR}/subtask COMPONENT python)
