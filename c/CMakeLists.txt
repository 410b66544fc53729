# subtask::c — the C ABI (include/subtask.h): libsubtask.so, exporting only subtask_* symbols,
# with the core linked in. For C, Rust (rust/), Julia, Go; installed with a pkg-config file.
add_library(subtask_c SHARED src/boundary.cpp src/model.cpp src/controller.cpp src/setpoint.cpp src/node.cpp
  src/plant_node.cpp src/trajectory_node.cpp src/controller_node.cpp)
add_library(subtask::c ALIAS subtask_c)
target_include_directories(subtask_c PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_link_libraries(subtask_c PRIVATE subtask::core subtask::urdf subtask::dds_node subtask::plant_node
  subtask::trajectory_node subtask::controller_node subtask_warnings)
set_target_properties(subtask_c PROPERTIES OUTPUT_NAME subtask VERSION ${PROJECT_VERSION} SOVERSION 0
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
target_link_options(subtask_c PRIVATE "-Wl,--version-script=${CMAKE_CURRENT_SOURCE_DIR}/exports.map")
set_property(TARGET subtask_c APPEND PROPERTY LINK_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/exports.map)

include(GNUInstallDirs)
# Relocatable: the prefix is found from the .pc file's own place (cmake --install --prefix DIR).
file(RELATIVE_PATH pc_to_prefix "${CMAKE_INSTALL_FULL_LIBDIR}/pkgconfig" "${CMAKE_INSTALL_PREFIX}")
configure_file(subtask.pc.in ${CMAKE_CURRENT_BINARY_DIR}/subtask.pc @ONLY)
install(FILES include/subtask.h DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} COMPONENT c)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/subtask.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig COMPONENT c)
