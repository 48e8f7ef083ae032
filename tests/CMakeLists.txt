# One executable per test file; each links the kernel and GoogleTest.
# Those in MOTIVE_FAST_TESTS (fast_tests.cmake) carry the label `fast`.
include(${CMAKE_CURRENT_SOURCE_DIR}/fast_tests.cmake)
function(motive_add_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE motive_kernel GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/kernel/src)
  if(name IN_LIST MOTIVE_FAST_TESTS)
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS fast)
  else()
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
  endif()
endfunction()

include(kernel/CMakeLists_kernel.cmake)
foreach(fragment kernel/CMakeLists_reference.cmake registry/CMakeLists_registry.cmake
                 suspensions/CMakeLists_suspensions.cmake tires/CMakeLists_tires.cmake
                 steering/CMakeLists_steering.cmake powertrain/CMakeLists_powertrain.cmake
                 terrain/CMakeLists_terrain.cmake drivers/CMakeLists_drivers.cmake
                 drivelines/CMakeLists_drivelines.cmake vehicles/CMakeLists_vehicles.cmake
                 kernel/CMakeLists_contact.cmake tires/CMakeLists_tire_common.cmake
                 tires/CMakeLists_fiala_tmsimple.cmake tires/CMakeLists_pacejka.cmake
                 tires/CMakeLists_lugre.cmake tires/CMakeLists_rigid_tire.cmake apps/CMakeLists_apps.cmake
                 terrain/CMakeLists_scm.cmake terrain/CMakeLists_rigid_shapes.cmake
                 kernel/CMakeLists_fcl.cmake terrain/CMakeLists_scm_output.cmake
                 tracks/CMakeLists_tracks.cmake
                 fuzz/CMakeLists_fuzz.cmake)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${fragment})
    include(${fragment})
  endif()
endforeach()
