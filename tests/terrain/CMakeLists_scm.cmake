# Tests of plugins/terrain/scm/, included by tests/CMakeLists.txt.
set(_scm_chrono_data ${PROJECT_SOURCE_DIR}/../shared/chrono-vehicle-data)

# the soil model, the rays and the terrain class, linked statically
motive_add_test(test_scm_soil terrain/test_scm_soil.cpp)
target_link_libraries(test_scm_soil PRIVATE motive_scm_model)

# the tiled node store against a std::map of the stored nodes
motive_add_test(test_scm_node_store terrain/test_scm_node_store.cpp)
target_link_libraries(test_scm_node_store PRIVATE motive_scm_model)

# parameters (Chrono's SCM JSON, bad input), the plugin through the registry,
# leaving the patch, a rigid wheel's rut
motive_add_test(test_scm_terrain terrain/test_scm_terrain.cpp)
target_link_libraries(test_scm_terrain PRIVATE motive_scm_model motive_registry)
target_compile_definitions(test_scm_terrain PRIVATE
  MOTIVE_CHRONO_DATA="${_scm_chrono_data}"
  MOTIVE_CONFIGS="${PROJECT_SOURCE_DIR}/configs"
  MOTIVE_TEST_PLUGIN_DIR="${PROJECT_BINARY_DIR}/lib/motive/plugins")
add_dependencies(test_scm_terrain motive_scm_terrain)

# the 1 cm scenario through `motive run`, cut to 2.5 s, on 1 and 2 threads:
# the same bytes (about 2 s of CPU)
motive_add_test(test_scm_scenario terrain/test_scm_scenario.cpp)
target_compile_definitions(test_scm_scenario PRIVATE
  MOTIVE_SOURCE_DIR="${PROJECT_SOURCE_DIR}" MOTIVE_CLI="$<TARGET_FILE:motive>")
add_dependencies(test_scm_scenario motive motive_scm_terrain)
