# Tests of plugins/tires/pac02, plugins/tires/pac89 and the .tir reader
# (plugins/tires/common/tir_file.h), included by tests/CMakeLists.txt.
set(_pacejka_chrono_data ${PROJECT_SOURCE_DIR}/../shared/chrono-vehicle-data)

motive_add_test(test_tir_file tires/test_tir_file.cpp)
target_link_libraries(test_tir_file PRIVATE motive_tire_common)
target_compile_definitions(test_tir_file PRIVATE MOTIVE_CHRONO_DATA="${_pacejka_chrono_data}"
                                                 MOTIVE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# the PAC2002 force model against the documented equations, closed forms, peaks
motive_add_test(test_pac02_model tires/test_pac02_model.cpp)
target_link_libraries(test_pac02_model PRIVATE motive_pac02_model)
target_compile_definitions(test_pac02_model PRIVATE MOTIVE_CHRONO_DATA="${_pacejka_chrono_data}"
                                                    MOTIVE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# parameters: Chrono's JSON forms, the corpus's property files, errors
motive_add_test(test_pac02_params tires/test_pac02_params.cpp)
target_link_libraries(test_pac02_params PRIVATE motive_pac02_model motive_registry)
target_compile_definitions(test_pac02_params PRIVATE MOTIVE_CHRONO_DATA="${_pacejka_chrono_data}"
                                                     MOTIVE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# the plugins through the registry, on a wheel in a System
motive_add_test(test_pac02_tire tires/test_pac02_tire.cpp)
target_link_libraries(test_pac02_tire PRIVATE motive_registry)
target_compile_definitions(test_pac02_tire PRIVATE MOTIVE_TEST_PLUGIN_DIR="${PROJECT_BINARY_DIR}/lib/motive/plugins"
                                                   MOTIVE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(test_pac02_tire motive_pac02_tire)

# the 1989 Magic Formula: the paper's BCD and D, signs, corpus files
motive_add_test(test_pac89_model tires/test_pac89_model.cpp)
target_link_libraries(test_pac89_model PRIVATE motive_pac89_model motive_registry)
target_compile_definitions(test_pac89_model PRIVATE MOTIVE_CHRONO_DATA="${_pacejka_chrono_data}"
                                                    MOTIVE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

motive_add_test(test_pac89_tire tires/test_pac89_tire.cpp)
target_link_libraries(test_pac89_tire PRIVATE motive_registry)
target_compile_definitions(test_pac89_tire PRIVATE MOTIVE_TEST_PLUGIN_DIR="${PROJECT_BINARY_DIR}/lib/motive/plugins"
                                                   MOTIVE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(test_pac89_tire motive_pac89_tire)

# MFTire (plugins/tires/mf_tire): the MF 6.1 model against the independent
# Python evaluation scripts/mf61_reference.py (skipped without python3)
find_package(Python3 COMPONENTS Interpreter QUIET)
set(_mf_python3 "")
if(Python3_Interpreter_FOUND)
  set(_mf_python3 ${Python3_EXECUTABLE})
endif()
motive_add_test(test_mf_tire_reference tires/test_mf_tire_reference.cpp)
target_link_libraries(test_mf_tire_reference PRIVATE motive_mf_model motive_registry)
target_compile_definitions(test_mf_tire_reference PRIVATE MOTIVE_CHRONO_DATA="${_pacejka_chrono_data}"
                                                          MOTIVE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                                          MOTIVE_PYTHON3="${_mf_python3}")

# MFTire, PacejkaTire and the finite element tires' refusal through the
# registry, from every corpus file naming them
motive_add_test(test_mf_tire tires/test_mf_tire.cpp)
target_link_libraries(test_mf_tire PRIVATE motive_registry)
target_compile_definitions(test_mf_tire PRIVATE MOTIVE_TEST_PLUGIN_DIR="${PROJECT_BINARY_DIR}/lib/motive/plugins"
                                                MOTIVE_CHRONO_DATA="${_pacejka_chrono_data}"
                                                MOTIVE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(test_mf_tire motive_mf_tire motive_pacejka_tire motive_fea_tire_refusal)

# the MF 6.1 model against PAC2002 at zero camber and the file's closed forms
motive_add_test(test_mf_tire_model tires/test_mf_tire_model.cpp)
target_link_libraries(test_mf_tire_model PRIVATE motive_mf_model motive_pac02_model motive_registry)
target_compile_definitions(test_mf_tire_model PRIVATE MOTIVE_CHRONO_DATA="${_pacejka_chrono_data}"
                                                      MOTIVE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# the plugin end to end: `motive tire-rig` on Chrono's MF 6.1 set, its rows
# against the independent equations at the slips the rig measured
if(Python3_Interpreter_FOUND AND EXISTS ${_pacejka_chrono_data} AND TARGET motive)
  add_test(NAME mf_tire_rig_vs_reference
           COMMAND sh -c "\"$<TARGET_FILE:motive>\" tire-rig \"${CMAKE_CURRENT_SOURCE_DIR}/tires/mf61_rig.yaml\" --data-root \"${_pacejka_chrono_data}\" --output \"${CMAKE_CURRENT_BINARY_DIR}/mf61_rig.csv\" && \"${Python3_EXECUTABLE}\" \"${PROJECT_SOURCE_DIR}/scripts/mf61_reference.py\" --json \"${_pacejka_chrono_data}/generic/tire/MagicFormula61_Parameters.json\" --rig \"${CMAKE_CURRENT_BINARY_DIR}/mf61_rig.csv\" --pressure 260000 --speed 10")
endif()
