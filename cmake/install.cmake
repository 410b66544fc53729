# `cmake --install build --prefix P`: libraries and headers (with the CMake package
# subtask::*), the executables, the Python package, and in P/share/subtask the data every
# program finds relative to itself (subtask/runtime/data_files.hpp): the configs, the DDS
# profiles, the URDF and the plotting script. Nothing installed refers to the source tree.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

# The build tree's own share/subtask, so that built programs find the data the same way.
set(share_files robots configs python)
file(MAKE_DIRECTORY ${CMAKE_BINARY_DIR}/share/subtask)
foreach(dir ${share_files})
  file(CREATE_LINK ${PROJECT_SOURCE_DIR}/${dir} ${CMAKE_BINARY_DIR}/share/subtask/${dir} SYMBOLIC)
endforeach()

set(libraries core urdf dds_config runtime recording idl dds dds_node dds_recording simbody mujoco plant_engines
  plant_node controller_node trajectory_node)
foreach(name ${libraries})
  set_target_properties(subtask_${name} PROPERTIES EXPORT_NAME ${name})
endforeach()
set_target_properties(subtask_c PROPERTIES EXPORT_NAME c)
list(TRANSFORM libraries PREPEND subtask_ OUTPUT_VARIABLE library_targets)
# subtask_warnings: a private, compile-only dependency of each library; exported because a
# static library's private links are part of its interface.
install(TARGETS ${library_targets} subtask_c subtask_warnings EXPORT subtaskTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}/subtask COMPONENT dev
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT c
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
foreach(dir core runtime recording dds simbody mujoco plant_node controller_node trajectory_node)
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/${dir}/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} COMPONENT dev)
endforeach()
install(DIRECTORY ${CMAKE_BINARY_DIR}/idl/generated/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} COMPONENT dev
  FILES_MATCHING PATTERN "*.h" PATTERN "*.hpp")
install(EXPORT subtaskTargets NAMESPACE subtask:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/subtask COMPONENT dev)
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/subtaskConfig.cmake.in
  ${CMAKE_BINARY_DIR}/subtaskConfig.cmake INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/subtask)
write_basic_package_version_file(${CMAKE_BINARY_DIR}/subtaskConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_BINARY_DIR}/subtaskConfig.cmake ${CMAKE_BINARY_DIR}/subtaskConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/subtask COMPONENT dev)

install(TARGETS subtask plant_node controller_node trajectory_node RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
  COMPONENT programs)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/configs ${PROJECT_SOURCE_DIR}/robots DESTINATION ${CMAKE_INSTALL_DATADIR}/subtask
  COMPONENT programs)
install(FILES ${PROJECT_SOURCE_DIR}/python/subtask_plot.py ${PROJECT_SOURCE_DIR}/python/subtask_sweep_plot.py DESTINATION ${CMAKE_INSTALL_DATADIR}/subtask/python
  COMPONENT programs)
