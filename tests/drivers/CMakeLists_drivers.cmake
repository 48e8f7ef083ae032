# Tests of plugins/drivers/, included by tests/CMakeLists.txt.
set(_drivers_chrono_data ${PROJECT_SOURCE_DIR}/../shared/chrono-vehicle-data)
set(_drivers_src ${PROJECT_SOURCE_DIR}/plugins/drivers)

# the pure pieces, compiled into the tests: Bezier path and path files, the
# control law on model vehicles, driver data files
motive_add_test(test_bezier_path drivers/test_bezier_path.cpp
  ${_drivers_src}/common/bezier_path.cpp ${_drivers_src}/common/text_table.cpp)
motive_add_test(test_path_follower_control drivers/test_path_follower_control.cpp
  ${_drivers_src}/path_follower/path_follower_control.cpp
  ${_drivers_src}/common/bezier_path.cpp ${_drivers_src}/common/text_table.cpp)
motive_add_test(test_driver_data drivers/test_driver_data.cpp
  ${_drivers_src}/common/driver_data.cpp ${_drivers_src}/common/text_table.cpp)
foreach(t test_bezier_path test_path_follower_control test_driver_data)
  target_link_libraries(${t} PRIVATE motive_plugin_api)
  target_include_directories(${t} PRIVATE ${PROJECT_SOURCE_DIR}/plugins)
  target_compile_definitions(${t} PRIVATE MOTIVE_CHRONO_DATA="${_drivers_chrono_data}")
endforeach()

# the two templates through the registry, with configs/drivers/ examples
motive_add_test(test_driver_plugins drivers/test_driver_plugins.cpp)
target_link_libraries(test_driver_plugins PRIVATE motive_registry)
target_include_directories(test_driver_plugins PRIVATE ${PROJECT_SOURCE_DIR}/plugins)
target_compile_definitions(test_driver_plugins PRIVATE
  MOTIVE_CHRONO_DATA="${_drivers_chrono_data}"
  MOTIVE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  MOTIVE_TEST_PLUGIN_DIR="${PROJECT_BINARY_DIR}/lib/motive/plugins")
add_dependencies(test_driver_plugins motive_path_follower motive_data_driver)

# InteractiveDriver (the operator's driver of `motive run --live`) through the
# registry: its ramps against their hand integration
motive_add_test(test_interactive_driver drivers/test_interactive_driver.cpp)
target_link_libraries(test_interactive_driver PRIVATE motive_registry)
target_compile_definitions(test_interactive_driver PRIVATE
  MOTIVE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  MOTIVE_TEST_PLUGIN_DIR="${PROJECT_BINARY_DIR}/lib/motive/plugins")
add_dependencies(test_interactive_driver motive_interactive_driver)
