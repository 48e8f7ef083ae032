# The `motive` command line (docs/cli.md).
add_executable(motive main.cpp cmd_inspect.cpp cmd_new_plugin.cpp cmd_run.cpp run_assembly.cpp run_tires.cpp run_trailer.cpp
  channel_table.cpp report_html.cpp cmd_tire_rig.cpp session.cpp vehicle_bundle.cpp validate_listing.cpp
  cmd_suspension_rig.cpp rig_config.cpp rig_assembly.cpp rig_measures.cpp rig_channels.cpp rig_report.cpp
  smooth_move.cpp cmd_track_rig.cpp track_rig_config.cpp track_rig_assembly.cpp track_rig_channels.cpp track_rig_report.cpp
  scene.cpp scene_meshes.cpp scene_recorder.cpp replay_html.cpp replay_assets.cpp povray_writer.cpp scene_output.cpp
  checkpoint_file.cpp run_checkpoint.cpp)
include(${CMAKE_CURRENT_SOURCE_DIR}/web/ReplayAssets.cmake)
# --output run.h5: libhdf5's C API (Debian's libhdf5-dev, scripts/install-deps.sh).
# FindHDF5 test-compiles a C file; motive_hdf5 carries the result to the
# tests, which read the files back with the same API.
enable_language(C)
find_package(HDF5 REQUIRED COMPONENTS C)
add_library(motive_hdf5 INTERFACE)
target_include_directories(motive_hdf5 SYSTEM INTERFACE ${HDF5_INCLUDE_DIRS})
target_link_libraries(motive_hdf5 INTERFACE ${HDF5_LIBRARIES})
target_compile_definitions(motive_hdf5 INTERFACE ${HDF5_DEFINITIONS})
target_sources(motive PRIVATE output_hdf5.cpp run_output.cpp run_divergence.cpp)
target_link_libraries(motive PRIVATE motive_hdf5)
target_compile_definitions(motive PRIVATE MOTIVE_VERSION="${PROJECT_VERSION}")
# TBB: --threads caps its workers (tbb::global_control)
find_package(TBB REQUIRED)
target_link_libraries(motive PRIVATE motive_registry motive_kernel TBB::tbb)
# --live: the live view's server, Boost.Beast (header-only, Debian's
# libboost-dev) on a thread of its own; its message checks use nlohmann's JSON
find_package(Threads REQUIRED)
find_package(nlohmann_json 3.11 REQUIRED)
target_sources(motive PRIVATE live_protocol.cpp live_server.cpp live_session.cpp live_page.cpp live_run.cpp)
target_link_libraries(motive PRIVATE Threads::Threads nlohmann_json::nlohmann_json)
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
