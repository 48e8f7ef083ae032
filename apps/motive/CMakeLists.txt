# The `motive` command line (docs/cli.md).
add_executable(motive main.cpp cmd_inspect.cpp cmd_new_plugin.cpp cmd_run.cpp run_assembly.cpp
  channel_table.cpp report_html.cpp cmd_tire_rig.cpp session.cpp vehicle_bundle.cpp validate_listing.cpp
  cmd_suspension_rig.cpp rig_config.cpp rig_assembly.cpp rig_measures.cpp rig_channels.cpp rig_report.cpp)
# TBB: --threads caps its workers (tbb::global_control)
find_package(TBB REQUIRED)
target_link_libraries(motive PRIVATE motive_registry motive_kernel TBB::tbb)
set_target_properties(motive PROPERTIES
  RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin
  INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")

# Installing Motive (headers, libraries, plugins, the CMake package).  Kept
# here until the top-level CMakeLists includes it after all targets exist.
if(NOT COMMAND motive_install_package)
  include(${PROJECT_SOURCE_DIR}/cmake/MotiveInstall.cmake)
endif()

# `motive` is useless without Motive's own plugins: build them with it.
get_property(_motive_plugins GLOBAL PROPERTY MOTIVE_PLUGIN_TARGETS)
if(_motive_plugins)
  add_dependencies(motive ${_motive_plugins})
endif()
