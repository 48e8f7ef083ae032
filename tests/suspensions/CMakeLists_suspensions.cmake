# Tests of plugins/suspensions/, included by tests/CMakeLists.txt.  They load
# the suspension plugins through the registry from the build's plugin folder.
function(motive_add_suspension_test t)
  motive_add_test(test_suspensions_${t} suspensions/test_${t}.cpp)
  target_link_libraries(test_suspensions_${t} PRIVATE motive_registry)
  target_compile_definitions(test_suspensions_${t} PRIVATE
    MOTIVE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    MOTIVE_TEST_PLUGIN_DIR="${PROJECT_BINARY_DIR}/lib/motive/plugins")
  add_dependencies(test_suspensions_${t} ${ARGN})
endfunction()

foreach(t double_wishbone double_wishbone_reduced)
  motive_add_suspension_test(${t} motive_double_wishbone motive_double_wishbone_reduced)
endforeach()

# The templates' shared pieces, compiled into the test directly.
motive_add_test(test_suspensions_wishbone_common suspensions/test_wishbone_common.cpp
  ${PROJECT_SOURCE_DIR}/plugins/suspensions/common/wishbone_common.cpp
  ${PROJECT_SOURCE_DIR}/plugins/suspensions/common/map_spring_damper.cpp)
target_link_libraries(test_suspensions_wishbone_common PRIVATE motive_plugin_api)

# The independent suspensions without a double wishbone (each its own plugin).
foreach(t macpherson_strut semi_trailing_arm multi_link three_link_irs single_wishbone)
  motive_add_suspension_test(${t} motive_${t})
endforeach()

# The solid axles (plugins/suspensions/solid_axle, ...); their tests build
# whole axles with a steering on a fixed chassis.
foreach(t solid_axle rigid_axles leafspring_axle toebar_leafspring_axle)
  motive_add_suspension_test(${t} motive_solid_axle motive_rigid_suspension motive_rigid_pinned_axle
    motive_leafspring_axle motive_toebar_leafspring_axle motive_rotary_arm motive_rack_pinion
    motive_wheeled_vehicle motive_rigid_chassis motive_double_wishbone motive_pitman_arm motive_wheel
    motive_brake_simple motive_shafts_driveline_2wd)
endforeach()

# The data-driven GenericWheeledSuspension, checked against DoubleWishbone.
motive_add_suspension_test(generic_wheeled_suspension motive_generic_wheeled_suspension motive_double_wishbone)
