# Tests of the `motive` commands (apps/motive), included by tests/CMakeLists.txt.
motive_add_test(test_tire_rig apps/test_tire_rig.cpp)
target_compile_definitions(test_tire_rig PRIVATE MOTIVE_CLI="$<TARGET_FILE:motive>")
add_dependencies(test_tire_rig motive)
target_compile_definitions(test_tire_rig PRIVATE MOTIVE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
motive_add_test(test_suspension_rig apps/test_suspension_rig.cpp)
target_compile_definitions(test_suspension_rig PRIVATE MOTIVE_CLI="$<TARGET_FILE:motive>"
                                                     MOTIVE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(test_suspension_rig motive)
motive_add_test(test_rig_measures apps/test_rig_measures.cpp ${PROJECT_SOURCE_DIR}/apps/motive/rig_measures.cpp)
target_include_directories(test_rig_measures PRIVATE ${PROJECT_SOURCE_DIR}/apps/motive)
target_link_libraries(test_rig_measures PRIVATE motive_plugin_api)
# Issue 16: vehicle bundles, the validate listing, and every corpus vehicle
# through configs/scenarios/straight_line.yaml (tests/support/chrono_data.h)
foreach(t test_vehicle_bundle test_corpus_drive)
  motive_add_test(${t} apps/${t}.cpp)
  target_compile_definitions(${t} PRIVATE MOTIVE_CLI="$<TARGET_FILE:motive>" MOTIVE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_dependencies(${t} motive)
endforeach()
