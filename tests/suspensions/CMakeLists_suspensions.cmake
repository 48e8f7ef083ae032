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

# The three-link solid axles (plugins/suspensions/solid_three_link_axle,
# solid_bellcrank_three_link_axle); the refusal of a steering uses RotaryArm.
motive_add_suspension_test(three_link_axles motive_solid_three_link_axle motive_solid_bellcrank_three_link_axle
  motive_rotary_arm)
# the spring and shock laws (chrono_tsda), compiled into the test directly
target_sources(test_suspensions_three_link_axles PRIVATE
  ${PROJECT_SOURCE_DIR}/plugins/suspensions/common/chrono_tsda.cpp)

# The rigid Panhard axles (plugins/suspensions/rigid_panhard_axle,
# toebar_rigid_panhard_axle); the refusal of a steering uses RotaryArm.
motive_add_suspension_test(rigid_panhard_axles motive_rigid_panhard_axle motive_toebar_rigid_panhard_axle
  motive_rotary_arm)
# The axles on a push bar's ball joint (plugins/suspensions/dedion_axle,
# toebar_dedion_axle, push_pipe_axle, toebar_push_pipe_axle).
motive_add_suspension_test(ball_axles motive_dedion_axle motive_toebar_dedion_axle motive_push_pipe_axle
  motive_toebar_push_pipe_axle motive_rotary_arm)
# The data-driven GenericWheeledSuspension, checked against DoubleWishbone.
motive_add_suspension_test(generic_wheeled_suspension motive_generic_wheeled_suspension motive_double_wishbone)
# The Hendrickson PRIMAXX truck axle (plugins/suspensions/hendrickson_primaxx).
motive_add_suspension_test(hendrickson_primaxx motive_hendrickson_primaxx)
# The SAE leaf-spring axles (plugins/suspensions/sae_leafspring_axle,
# sae_toebar_leafspring_axle) against Chrono's replica of the front one.
motive_add_suspension_test(sae_leafspring_axle motive_sae_leafspring_axle motive_sae_toebar_leafspring_axle
  motive_generic_wheeled_suspension)

# The walking-beam subchassis (plugins/subchassis/balancer) on a rig: the
# lever's moment balance against the ground loads, and its bad geometry.
motive_add_suspension_test(balancer motive_balancer)
# The subchassis port in the axles Chrono hangs from a subchassis beam.
motive_add_suspension_test(subchassis_port motive_leafspring_axle motive_dedion_axle motive_push_pipe_axle
  motive_rigid_panhard_axle motive_solid_three_link_axle motive_generic_wheeled_suspension)
