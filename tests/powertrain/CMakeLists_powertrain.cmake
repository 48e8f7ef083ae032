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

# The templates added for issue 16 (EngineSimple, AutomaticTransmissionSimpleCVT,
# ManualTransmissionShafts), one test file each.
foreach(t engine_simple transmission_simple_cvt manual_transmission_shafts)
  if(NOT EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/powertrain/test_${t}.cpp)
    continue()
  endif()
  motive_add_test(test_powertrain_${t} powertrain/test_${t}.cpp)
  target_link_libraries(test_powertrain_${t} PRIVATE motive_registry)
  target_compile_definitions(test_powertrain_${t} PRIVATE
    MOTIVE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    MOTIVE_TEST_PLUGIN_DIR="${PROJECT_BINARY_DIR}/lib/motive/plugins")
  foreach(p motive_engine_simple motive_automatic_transmission_simple_cvt motive_manual_transmission_shafts)
    if(TARGET ${p})
      add_dependencies(test_powertrain_${t} ${p})
    endif()
  endforeach()
endforeach()
