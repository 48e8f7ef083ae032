# Tests of plugins/steering/, included by tests/CMakeLists.txt.  They load
# the steering plugins (and the DoubleWishbone suspension they steer) through
# the registry from the build's plugin folder.
foreach(t pitman_arm rack_pinion)
  motive_add_test(test_steering_${t} steering/test_${t}.cpp)
  target_link_libraries(test_steering_${t} PRIVATE motive_registry)
  target_compile_definitions(test_steering_${t} PRIVATE
    MOTIVE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    MOTIVE_TEST_PLUGIN_DIR="${PROJECT_BINARY_DIR}/lib/motive/plugins")
  add_dependencies(test_steering_${t} motive_pitman_arm motive_rack_pinion motive_double_wishbone)
endforeach()

# RotaryArm (plugins/steering/rotary_arm)
motive_add_test(test_steering_rotary_arm steering/test_rotary_arm.cpp)
target_link_libraries(test_steering_rotary_arm PRIVATE motive_registry)
target_compile_definitions(test_steering_rotary_arm PRIVATE
  MOTIVE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  MOTIVE_TEST_PLUGIN_DIR="${PROJECT_BINARY_DIR}/lib/motive/plugins")
add_dependencies(test_steering_rotary_arm motive_rotary_arm)
