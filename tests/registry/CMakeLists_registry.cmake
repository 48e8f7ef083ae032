# Tests of plugin_api/ and registry/, included by tests/CMakeLists.txt.
# Test-only plugins go to their own folders so each test picks its set.
set(_reg_plugins ${CMAKE_CURRENT_BINARY_DIR}/registry_plugins)
function(_motive_test_plugin target folder)
  add_library(${target} MODULE ${ARGN})
  target_link_libraries(${target} PRIVATE motive_plugin_api)
  set_target_properties(${target} PROPERTIES
    PREFIX "lib"
    CXX_VISIBILITY_PRESET hidden
    VISIBILITY_INLINES_HIDDEN ON
    LIBRARY_OUTPUT_DIRECTORY ${_reg_plugins}/${folder})
endfunction()
_motive_test_plugin(wrong_api_plugin refused registry/plugins/wrong_api_plugin.cpp)
_motive_test_plugin(wrong_fingerprint_plugin refused registry/plugins/wrong_fingerprint_plugin.cpp)
_motive_test_plugin(not_a_plugin refused registry/plugins/not_a_plugin.cpp)
_motive_test_plugin(duplicate_chassis_plugin duplicate registry/plugins/duplicate_chassis_plugin.cpp)
_motive_test_plugin(composite_plugin composite registry/plugins/composite_plugin.cpp)
_motive_test_plugin(nonsense_manifest_plugin nonsense registry/plugins/nonsense_manifest_plugin.cpp)

set(_reg_defs
  MOTIVE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  MOTIVE_TEST_PLUGIN_DIR="${PROJECT_BINARY_DIR}/lib/motive/plugins"
  MOTIVE_TEST_REFUSED_DIR="${_reg_plugins}/refused"
  MOTIVE_TEST_DUPLICATE_DIR="${_reg_plugins}/duplicate"
  MOTIVE_TEST_COMPOSITE_DIR="${_reg_plugins}/composite"
  MOTIVE_TEST_NONSENSE_DIR="${_reg_plugins}/nonsense")

foreach(t plugin_api config_reader config_memory config_tree validate plugin_registry chrono_corpus)
  motive_add_test(test_registry_${t} registry/test_${t}.cpp)
  target_link_libraries(test_registry_${t} PRIVATE motive_registry)
  target_compile_definitions(test_registry_${t} PRIVATE ${_reg_defs})
endforeach()
# the registry tests load these at run time
add_dependencies(test_registry_plugin_registry motive_rigid_chassis wrong_api_plugin
  wrong_fingerprint_plugin not_a_plugin duplicate_chassis_plugin composite_plugin nonsense_manifest_plugin)
add_dependencies(test_registry_chrono_corpus motive_rigid_chassis)

# A third party's plugin built against an installed Motive (slow: it
# installs and builds two small projects).
add_test(NAME registry_third_party_plugin
  COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
          -DCXX=${CMAKE_CXX_COMPILER} -DCTEST=${CMAKE_CTEST_COMMAND} -P ${CMAKE_CURRENT_SOURCE_DIR}/registry/install_test.cmake)
set_tests_properties(registry_third_party_plugin PROPERTIES TIMEOUT 900 LABELS "install;slow")

# The command line's exit codes, help and messages.
add_test(NAME registry_cli
  COMMAND ${CMAKE_COMMAND} -DMOTIVE=$<TARGET_FILE:motive> -DDUPLICATE_DIR=${_reg_plugins}/duplicate
          -DCORPUS=${PROJECT_SOURCE_DIR}/../shared/chrono-vehicle-data
          -P ${CMAKE_CURRENT_SOURCE_DIR}/registry/cli_test.cmake)
set_tests_properties(registry_cli PROPERTIES TIMEOUT 120)
