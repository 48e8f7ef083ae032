# Tests of plugins/tires/lugre/, included by tests/CMakeLists.txt.

# the friction law and the parameters alone: no registry, no System
motive_add_test(test_lugre_model tires/test_lugre_model.cpp)
target_link_libraries(test_lugre_model PRIVATE motive_lugre_model motive_registry)

# the plugin through the registry, on a wheel in a System
motive_add_test(test_lugre_tire tires/test_lugre_tire.cpp)
target_link_libraries(test_lugre_tire PRIVATE motive_lugre_model motive_registry)
target_compile_definitions(test_lugre_tire PRIVATE
  MOTIVE_TEST_PLUGIN_DIR="${PROJECT_BINARY_DIR}/lib/motive/plugins"
  MOTIVE_CONFIGS="${PROJECT_SOURCE_DIR}/configs")
add_dependencies(test_lugre_tire motive_lugre_tire)
