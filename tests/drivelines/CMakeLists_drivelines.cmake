# Tests of plugins/drivelines/, plugins/brakes/ and plugins/wheels/, included
# by tests/CMakeLists.txt.  They load the plugins through the registry from
# the build's plugin folder.
foreach(t shafts_driveline_2wd shafts_driveline_4wd simple_driveline simple_driveline_xwd brake_simple brake_shafts wheel)
  if(NOT EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/drivelines/test_${t}.cpp)
    continue()
  endif()
  motive_add_test(test_drivelines_${t} drivelines/test_${t}.cpp)
  target_link_libraries(test_drivelines_${t} PRIVATE motive_registry)
  target_compile_definitions(test_drivelines_${t} PRIVATE
    MOTIVE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    MOTIVE_TEST_PLUGIN_DIR="${PROJECT_BINARY_DIR}/lib/motive/plugins")
  add_dependencies(test_drivelines_${t} motive_shafts_driveline_2wd motive_shafts_driveline_4wd
    motive_simple_driveline motive_simple_driveline_xwd motive_brake_simple motive_brake_shafts motive_wheel)
endforeach()
# The XWD test also reads a vehicle file naming an axle it does not have.
if(TARGET test_drivelines_simple_driveline_xwd)
  add_dependencies(test_drivelines_simple_driveline_xwd motive_wheeled_vehicle motive_rigid_chassis
    motive_double_wishbone)
endif()
