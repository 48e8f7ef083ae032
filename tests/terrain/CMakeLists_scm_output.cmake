# Output files of plugins/terrain/scm/ (scm_output, image_writer): images read
# back with libpng; Chrono's co-simulation SCM files through the registry.
find_package(PNG REQUIRED)
motive_add_test(test_scm_output terrain/test_scm_output.cpp)
target_link_libraries(test_scm_output PRIVATE motive_scm_model motive_registry PNG::PNG)
target_compile_definitions(test_scm_output PRIVATE
  MOTIVE_CHRONO_DATA="${PROJECT_SOURCE_DIR}/../shared/chrono-vehicle-data"
  MOTIVE_CONFIGS="${PROJECT_SOURCE_DIR}/configs"
  MOTIVE_TEST_PLUGIN_DIR="${PROJECT_BINARY_DIR}/lib/motive/plugins")
add_dependencies(test_scm_output motive_scm_terrain)
