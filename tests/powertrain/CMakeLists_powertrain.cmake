# Tests of plugins/powertrain/, included by tests/CMakeLists.txt.  They load
# the powertrain plugins through the registry from the build's plugin folder.
foreach(t engines transmissions corpus launch)
  motive_add_test(test_powertrain_${t} powertrain/test_${t}.cpp)
  target_link_libraries(test_powertrain_${t} PRIVATE motive_registry)
  target_include_directories(test_powertrain_${t} PRIVATE ${PROJECT_SOURCE_DIR}/plugins/powertrain)
  target_compile_definitions(test_powertrain_${t} PRIVATE
    MOTIVE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    MOTIVE_TEST_PLUGIN_DIR="${PROJECT_BINARY_DIR}/lib/motive/plugins")
  add_dependencies(test_powertrain_${t} motive_engine_simple_map motive_engine_shafts
    motive_automatic_transmission_simple_map motive_automatic_transmission_shafts)
endforeach()
