# Tests of plugins/tires/fiala and plugins/tires/tmsimple, included by
# tests/CMakeLists.txt.
set(_ft_chrono_data ${PROJECT_SOURCE_DIR}/../shared/chrono-vehicle-data)

# force models, slip relaxation, parameters and the corpus's files
motive_add_test(test_fiala tires/test_fiala.cpp)
target_link_libraries(test_fiala PRIVATE motive_fiala_model motive_registry)
target_compile_definitions(test_fiala PRIVATE MOTIVE_CHRONO_DATA="${_ft_chrono_data}")

motive_add_test(test_tmsimple tires/test_tmsimple.cpp)
target_link_libraries(test_tmsimple PRIVATE motive_tmsimple_model motive_registry)
target_compile_definitions(test_tmsimple PRIVATE MOTIVE_CHRONO_DATA="${_ft_chrono_data}")

# both plugins through the registry, on a wheel in a System
motive_add_test(test_fiala_tmsimple_tire tires/test_fiala_tmsimple_tire.cpp)
target_link_libraries(test_fiala_tmsimple_tire PRIVATE motive_registry)
target_compile_definitions(test_fiala_tmsimple_tire PRIVATE
  MOTIVE_TEST_PLUGIN_DIR="${PROJECT_BINARY_DIR}/lib/motive/plugins"
  MOTIVE_CHRONO_DATA="${_ft_chrono_data}")
add_dependencies(test_fiala_tmsimple_tire motive_fiala_tire motive_tmsimple_tire)

# TMsimpleTire's aligning moment: the pneumatic trail and its estimate, and
# the plugin on a rolling wheel
motive_add_test(test_tmsimple_trail tires/test_tmsimple_trail.cpp)
target_link_libraries(test_tmsimple_trail PRIVATE motive_tmsimple_model motive_registry)
target_compile_definitions(test_tmsimple_trail PRIVATE MOTIVE_TEST_PLUGIN_DIR="${PROJECT_BINARY_DIR}/lib/motive/plugins")
add_dependencies(test_tmsimple_trail motive_tmsimple_tire)
