# Tests of plugins/vehicles/, included by tests/CMakeLists.txt.
motive_add_test(test_vehicles_wheeled_vehicle vehicles/test_wheeled_vehicle.cpp)
target_link_libraries(test_vehicles_wheeled_vehicle PRIVATE motive_registry)
target_compile_definitions(test_vehicles_wheeled_vehicle PRIVATE
  MOTIVE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  MOTIVE_TEST_PLUGIN_DIR="${PROJECT_BINARY_DIR}/lib/motive/plugins")
add_dependencies(test_vehicles_wheeled_vehicle motive_wheeled_vehicle motive_rigid_chassis motive_double_wishbone)

motive_add_test(test_vehicles_hmmwv_static vehicles/test_hmmwv_static.cpp)
target_link_libraries(test_vehicles_hmmwv_static PRIVATE motive_registry)
target_compile_definitions(test_vehicles_hmmwv_static PRIVATE
  MOTIVE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  MOTIVE_TEST_PLUGIN_DIR="${PROJECT_BINARY_DIR}/lib/motive/plugins")
add_dependencies(test_vehicles_hmmwv_static motive_wheeled_vehicle motive_tmeasy_tire motive_rigid_terrain)

# `motive run` end to end (about 2 s of CPU a run, two runs)
motive_add_test(test_vehicles_hmmwv_dlc vehicles/test_hmmwv_dlc.cpp)
target_compile_definitions(test_vehicles_hmmwv_dlc PRIVATE
  MOTIVE_SOURCE_DIR="${PROJECT_SOURCE_DIR}" MOTIVE_CLI="$<TARGET_FILE:motive>")
add_dependencies(test_vehicles_hmmwv_dlc motive)

# Motive's own HMMWV configs against Chrono's files
motive_add_test(test_vehicles_motive_hmmwv_configs vehicles/test_motive_hmmwv_configs.cpp)
target_link_libraries(test_vehicles_motive_hmmwv_configs PRIVATE motive_registry)
target_compile_definitions(test_vehicles_motive_hmmwv_configs PRIVATE
  MOTIVE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  MOTIVE_TEST_PLUGIN_DIR="${PROJECT_BINARY_DIR}/lib/motive/plugins")
add_dependencies(test_vehicles_motive_hmmwv_configs motive_wheeled_vehicle motive_tmeasy_tire motive_rigid_terrain
  motive_engine_shafts motive_automatic_transmission_shafts motive_rigid_chassis motive_double_wishbone
  motive_pitman_arm motive_wheel motive_brake_simple motive_shafts_driveline_4wd)

# open-loop manoeuvres through `motive run`: braked, full throttle, full
# steering, and the HTML report (about 2 s of CPU each)
motive_add_test(test_vehicles_hmmwv_maneuvers vehicles/test_hmmwv_maneuvers.cpp)
target_link_libraries(test_vehicles_hmmwv_maneuvers PRIVATE Eigen3::Eigen)
target_compile_definitions(test_vehicles_hmmwv_maneuvers PRIVATE
  MOTIVE_SOURCE_DIR="${PROJECT_SOURCE_DIR}" MOTIVE_CLI="$<TARGET_FILE:motive>")
add_dependencies(test_vehicles_hmmwv_maneuvers motive)

# plugins/antirollbars/antiroll_bar_rsd on a rig and in Chrono's generic vehicle
motive_add_test(test_antiroll_bar_rsd vehicles/test_antiroll_bar_rsd.cpp)
target_link_libraries(test_antiroll_bar_rsd PRIVATE motive_registry)
target_compile_definitions(test_antiroll_bar_rsd PRIVATE
  MOTIVE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  MOTIVE_TEST_PLUGIN_DIR="${PROJECT_BINARY_DIR}/lib/motive/plugins")
add_dependencies(test_antiroll_bar_rsd motive_antiroll_bar_rsd motive_wheeled_vehicle motive_double_wishbone
  motive_rigid_chassis motive_rack_pinion motive_pitman_arm motive_wheel motive_brake_simple)

# the lane change with each tire model's scenario (about 0.5 s of CPU each)
motive_add_test(test_vehicles_hmmwv_dlc_tires vehicles/test_hmmwv_dlc_tires.cpp)
target_compile_definitions(test_vehicles_hmmwv_dlc_tires PRIVATE
  MOTIVE_SOURCE_DIR="${PROJECT_SOURCE_DIR}" MOTIVE_CLI="$<TARGET_FILE:motive>")
add_dependencies(test_vehicles_hmmwv_dlc_tires motive)

# calm straights of the lane change with the Fiala, rigid, rigid mesh and
# LuGre tires (about 1 s of CPU each)
motive_add_test(test_vehicles_hmmwv_dlc_calm_straights vehicles/test_hmmwv_dlc_calm_straights.cpp)
target_compile_definitions(test_vehicles_hmmwv_dlc_calm_straights PRIVATE
  MOTIVE_SOURCE_DIR="${PROJECT_SOURCE_DIR}" MOTIVE_CLI="$<TARGET_FILE:motive>")
add_dependencies(test_vehicles_hmmwv_dlc_calm_straights motive)
# Chrono's vehicles on the independent suspensions through `motive run`:
# settled loads against the weight, a straight run (about 2 s of CPU each)
motive_add_test(test_vehicles_independent_suspensions vehicles/test_independent_suspension_vehicles.cpp)
target_link_libraries(test_vehicles_independent_suspensions PRIVATE motive_registry)
target_compile_definitions(test_vehicles_independent_suspensions PRIVATE
  MOTIVE_SOURCE_DIR="${PROJECT_SOURCE_DIR}" MOTIVE_CLI="$<TARGET_FILE:motive>"
  MOTIVE_TEST_PLUGIN_DIR="${PROJECT_BINARY_DIR}/lib/motive/plugins")
add_dependencies(test_vehicles_independent_suspensions motive)
# braking from speed (issue 14, item 5): momentum balance and a hand
# calculation per wheel; builds the scenario as `motive run` does
motive_add_test(test_vehicles_hmmwv_braking vehicles/test_hmmwv_braking.cpp
  ${PROJECT_SOURCE_DIR}/apps/motive/run_assembly.cpp ${PROJECT_SOURCE_DIR}/apps/motive/run_tires.cpp
  ${PROJECT_SOURCE_DIR}/apps/motive/run_trailer.cpp ${PROJECT_SOURCE_DIR}/apps/motive/session.cpp
  ${PROJECT_SOURCE_DIR}/apps/motive/vehicle_bundle.cpp)
target_include_directories(test_vehicles_hmmwv_braking PRIVATE ${PROJECT_SOURCE_DIR}/apps/motive)
target_link_libraries(test_vehicles_hmmwv_braking PRIVATE motive_registry)
target_compile_definitions(test_vehicles_hmmwv_braking PRIVATE
  MOTIVE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  MOTIVE_TEST_PLUGIN_DIR="${PROJECT_BINARY_DIR}/lib/motive/plugins")
add_dependencies(test_vehicles_hmmwv_braking motive_wheeled_vehicle motive_tmeasy_tire motive_rigid_terrain
  motive_engine_shafts motive_automatic_transmission_shafts motive_rigid_chassis motive_double_wishbone
  motive_pitman_arm motive_wheel motive_brake_simple motive_brake_shafts motive_shafts_driveline_4wd
  motive_data_driver)
# Chrono's generic solid- and rigid-axle vehicles through `motive run` (about 1 s of CPU each, seven runs)
motive_add_test(test_vehicles_axle_vehicles vehicles/test_axle_vehicles.cpp)
target_link_libraries(test_vehicles_axle_vehicles PRIVATE motive_registry)
target_compile_definitions(test_vehicles_axle_vehicles PRIVATE
  MOTIVE_SOURCE_DIR="${PROJECT_SOURCE_DIR}" MOTIVE_CLI="$<TARGET_FILE:motive>")
add_dependencies(test_vehicles_axle_vehicles motive motive_solid_axle motive_rigid_suspension motive_rigid_pinned_axle
  motive_leafspring_axle motive_toebar_leafspring_axle motive_rotary_arm)
# Chrono's generic Vehicle_HendricksonPRIMAXX through `motive run` (one run)
motive_add_test(test_vehicles_hendrickson_primaxx_vehicle vehicles/test_hendrickson_primaxx_vehicle.cpp)
target_link_libraries(test_vehicles_hendrickson_primaxx_vehicle PRIVATE motive_registry)
target_compile_definitions(test_vehicles_hendrickson_primaxx_vehicle PRIVATE
  MOTIVE_SOURCE_DIR="${PROJECT_SOURCE_DIR}" MOTIVE_CLI="$<TARGET_FILE:motive>")
add_dependencies(test_vehicles_hendrickson_primaxx_vehicle motive motive_hendrickson_primaxx motive_pitman_arm)
# issue 14: full throttle to top gear through `motive run` (shift jolts,
# momentum balance of the launch; about 3 s of CPU)
motive_add_test(test_vehicles_hmmwv_launch vehicles/test_hmmwv_launch.cpp)
target_compile_definitions(test_vehicles_hmmwv_launch PRIVATE
  MOTIVE_SOURCE_DIR="${PROJECT_SOURCE_DIR}" MOTIVE_CLI="$<TARGET_FILE:motive>")
add_dependencies(test_vehicles_hmmwv_launch motive)

# issue 14: Chrono's Audi at half throttle through `motive run` (drive
# ratio in first gear, momentum balance, the engine map's torque balance
# through the ratios and inertias, the undriven wheels' rolling radius;
# skipped without the corpus)
motive_add_test(test_vehicles_audi_launch vehicles/test_audi_launch.cpp)
target_compile_definitions(test_vehicles_audi_launch PRIVATE
  MOTIVE_SOURCE_DIR="${PROJECT_SOURCE_DIR}" MOTIVE_CLI="$<TARGET_FILE:motive>")
add_dependencies(test_vehicles_audi_launch motive)
# Chrono's MAN trucks and 6x4 truck on three-link solid axles, and the G500 on rigid Panhard axles,
# through `motive run` (five runs)
motive_add_test(test_vehicles_three_link_axle_vehicles vehicles/test_three_link_axle_vehicles.cpp)
target_link_libraries(test_vehicles_three_link_axle_vehicles PRIVATE motive_registry)
target_compile_definitions(test_vehicles_three_link_axle_vehicles PRIVATE
  MOTIVE_SOURCE_DIR="${PROJECT_SOURCE_DIR}" MOTIVE_CLI="$<TARGET_FILE:motive>")
add_dependencies(test_vehicles_three_link_axle_vehicles motive motive_solid_three_link_axle
  motive_solid_bellcrank_three_link_axle motive_rigid_panhard_axle motive_toebar_rigid_panhard_axle motive_rotary_arm)

# Chrono's Duro (De Dion axles) and UAZBUS_VehicleT (push-pipe axles)
# through `motive run`.
motive_add_test(test_vehicles_ball_axle_vehicles vehicles/test_ball_axle_vehicles.cpp)
target_link_libraries(test_vehicles_ball_axle_vehicles PRIVATE motive_registry)
target_compile_definitions(test_vehicles_ball_axle_vehicles PRIVATE
  MOTIVE_SOURCE_DIR="${PROJECT_SOURCE_DIR}" MOTIVE_CLI="$<TARGET_FILE:motive>")
add_dependencies(test_vehicles_ball_axle_vehicles motive motive_dedion_axle motive_toebar_dedion_axle
  motive_push_pipe_axle motive_toebar_push_pipe_axle motive_rotary_arm)
# the HMMWV whose front is a GenericWheeledSuspension against the HMMWV
motive_add_test(test_vehicles_generic_suspension vehicles/test_generic_suspension_vehicles.cpp)
target_link_libraries(test_vehicles_generic_suspension PRIVATE motive_registry)
target_compile_definitions(test_vehicles_generic_suspension PRIVATE
  MOTIVE_SOURCE_DIR="${PROJECT_SOURCE_DIR}" MOTIVE_CLI="$<TARGET_FILE:motive>"
  MOTIVE_TEST_PLUGIN_DIR="${PROJECT_BINARY_DIR}/lib/motive/plugins")
add_dependencies(test_vehicles_generic_suspension motive motive_generic_wheeled_suspension)
# plugins/chassis/chassis_connector_*: each connector on a two-body rig
# against its analytic motion (torsion oscillator, hitch pendulum, imposed
# articulation angle); bad files refused naming file and key
motive_add_test(test_vehicles_chassis_connectors vehicles/test_chassis_connectors.cpp)
target_link_libraries(test_vehicles_chassis_connectors PRIVATE motive_registry)
target_compile_definitions(test_vehicles_chassis_connectors PRIVATE
  MOTIVE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  MOTIVE_TEST_PLUGIN_DIR="${PROJECT_BINARY_DIR}/lib/motive/plugins")
add_dependencies(test_vehicles_chassis_connectors motive_chassis_connector_articulated motive_chassis_connector_hitch
  motive_chassis_connector_torsion)
# Chrono's articulated vehicle (ACV) built as `motive run` builds it: its
# turning circle at full articulation against the geometry by hand
motive_add_test(test_vehicles_articulated_vehicle vehicles/test_articulated_vehicle.cpp
  ${PROJECT_SOURCE_DIR}/apps/motive/run_assembly.cpp ${PROJECT_SOURCE_DIR}/apps/motive/run_tires.cpp
  ${PROJECT_SOURCE_DIR}/apps/motive/run_trailer.cpp ${PROJECT_SOURCE_DIR}/apps/motive/session.cpp
  ${PROJECT_SOURCE_DIR}/apps/motive/vehicle_bundle.cpp)
target_include_directories(test_vehicles_articulated_vehicle PRIVATE ${PROJECT_SOURCE_DIR}/apps/motive)
target_link_libraries(test_vehicles_articulated_vehicle PRIVATE motive_registry)
target_compile_definitions(test_vehicles_articulated_vehicle PRIVATE
  MOTIVE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  MOTIVE_TEST_PLUGIN_DIR="${PROJECT_BINARY_DIR}/lib/motive/plugins")
add_dependencies(test_vehicles_articulated_vehicle motive_wheeled_vehicle motive_rigid_chassis
  motive_rigid_chassis_rear motive_chassis_connector_articulated motive_rigid_suspension motive_wheel
  motive_brake_simple motive_shafts_driveline_2wd motive_rigid_tire motive_rigid_terrain motive_engine_simple_map
  motive_automatic_transmission_simple_map motive_data_driver)
# Chrono's Gator through `motive run`: parked load against the files' masses
# by hand, a straight run (about 1 s of CPU)
motive_add_test(test_vehicles_gator vehicles/test_gator_vehicle.cpp)
target_compile_definitions(test_vehicles_gator PRIVATE
  MOTIVE_SOURCE_DIR="${PROJECT_SOURCE_DIR}" MOTIVE_CLI="$<TARGET_FILE:motive>")
add_dependencies(test_vehicles_gator motive)
# the lane change run on past the end of its path (issue 17; one `motive
# run` of 24 s, about 0.5 s of CPU)
motive_add_test(test_vehicles_hmmwv_dlc_past_the_end vehicles/test_hmmwv_dlc_past_the_end.cpp)
target_compile_definitions(test_vehicles_hmmwv_dlc_past_the_end PRIVATE
  MOTIVE_SOURCE_DIR="${PROJECT_SOURCE_DIR}" MOTIVE_CLI="$<TARGET_FILE:motive>")
add_dependencies(test_vehicles_hmmwv_dlc_past_the_end motive)
# the scenario's rate limits on the driver's inputs (issue 17; three short
# `motive run`s)
motive_add_test(test_vehicles_driver_rate_limits vehicles/test_driver_rate_limits.cpp)
target_compile_definitions(test_vehicles_driver_rate_limits PRIVATE
  MOTIVE_SOURCE_DIR="${PROJECT_SOURCE_DIR}" MOTIVE_CLI="$<TARGET_FILE:motive>")
add_dependencies(test_vehicles_driver_rate_limits motive)
# runs that survive a full steering or braking step in one step (issue 17:
# the kernel's step control; four short `motive run`s)
motive_add_test(test_vehicles_step_inputs vehicles/test_step_inputs.cpp)
target_compile_definitions(test_vehicles_step_inputs PRIVATE
  MOTIVE_SOURCE_DIR="${PROJECT_SOURCE_DIR}" MOTIVE_CLI="$<TARGET_FILE:motive>")
add_dependencies(test_vehicles_step_inputs motive)
# Chrono's UAZBUS on SAE leaf springs and its replica through `motive run` (two runs)
motive_add_test(test_vehicles_sae_leafspring_vehicles vehicles/test_sae_leafspring_vehicles.cpp)
target_link_libraries(test_vehicles_sae_leafspring_vehicles PRIVATE motive_registry)
target_compile_definitions(test_vehicles_sae_leafspring_vehicles PRIVATE
  MOTIVE_SOURCE_DIR="${PROJECT_SOURCE_DIR}" MOTIVE_CLI="$<TARGET_FILE:motive>")
add_dependencies(test_vehicles_sae_leafspring_vehicles motive motive_sae_leafspring_axle
  motive_sae_toebar_leafspring_axle motive_generic_wheeled_suspension motive_rotary_arm)
# every shipped scenario: the same state hash twice and on two threads
# (issue 17; three 0.5 s `motive run`s each)
motive_add_test(test_vehicles_determinism vehicles/test_determinism.cpp)
target_compile_definitions(test_vehicles_determinism PRIVATE
  MOTIVE_SOURCE_DIR="${PROJECT_SOURCE_DIR}" MOTIVE_CLI="$<TARGET_FILE:motive>")
add_dependencies(test_vehicles_determinism motive)

# Chrono's MTV (a rear unit whose tandem axles hang from a walking-beam
# Balancer) through `motive run`.
motive_add_test(test_vehicles_mtv_vehicle vehicles/test_mtv_vehicle.cpp)
target_link_libraries(test_vehicles_mtv_vehicle PRIVATE motive_registry)
target_compile_definitions(test_vehicles_mtv_vehicle PRIVATE
  MOTIVE_SOURCE_DIR="${PROJECT_SOURCE_DIR}" MOTIVE_CLI="$<TARGET_FILE:motive>")
add_dependencies(test_vehicles_mtv_vehicle motive motive_balancer motive_solid_three_link_axle
  motive_toebar_leafspring_axle motive_rigid_chassis_rear motive_chassis_connector_torsion motive_rotary_arm)

# issue 16: a trailer (WheeledTrailer) and per-axle tires through `motive run`
# on Motive's HMMWV and Ultra Tow configs (about 10 s of CPU)
motive_add_test(test_vehicles_trailer vehicles/test_trailer.cpp)
target_compile_definitions(test_vehicles_trailer PRIVATE
  MOTIVE_SOURCE_DIR="${PROJECT_SOURCE_DIR}" MOTIVE_CLI="$<TARGET_FILE:motive>")
add_dependencies(test_vehicles_trailer motive)

# issue 16: dual wheels on Chrono's city bus, built as `motive run` builds it
# (about 10 s of CPU)
motive_add_test(test_vehicles_dual_wheels vehicles/test_dual_wheels.cpp
  ${PROJECT_SOURCE_DIR}/apps/motive/run_assembly.cpp ${PROJECT_SOURCE_DIR}/apps/motive/run_tires.cpp
  ${PROJECT_SOURCE_DIR}/apps/motive/run_trailer.cpp ${PROJECT_SOURCE_DIR}/apps/motive/session.cpp
  ${PROJECT_SOURCE_DIR}/apps/motive/vehicle_bundle.cpp)
target_include_directories(test_vehicles_dual_wheels PRIVATE ${PROJECT_SOURCE_DIR}/apps/motive)
target_link_libraries(test_vehicles_dual_wheels PRIVATE motive_registry)
target_compile_definitions(test_vehicles_dual_wheels PRIVATE
  MOTIVE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  MOTIVE_TEST_PLUGIN_DIR="${PROJECT_BINARY_DIR}/lib/motive/plugins")
add_dependencies(test_vehicles_dual_wheels motive)
