# Tests of plugins/tracks/, included by tests/CMakeLists.txt.  They load the
# tracked templates through the registry from the build's plugin folder.
function(motive_add_tracks_test t)
  motive_add_test(test_tracks_${t} tracks/test_${t}.cpp)
  target_link_libraries(test_tracks_${t} PRIVATE motive_registry)
  target_compile_definitions(test_tracks_${t} PRIVATE
    MOTIVE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    MOTIVE_TEST_PLUGIN_DIR="${PROJECT_BINARY_DIR}/lib/motive/plugins")
  add_dependencies(test_tracks_${t} ${ARGN})
endfunction()

# the running gear (TGEAR): track wheels, road-wheel suspensions, idlers
motive_add_tracks_test(track_wheel motive_double_track_wheel motive_single_track_wheel)
motive_add_tracks_test(track_suspension motive_translational_damper_suspension motive_rotational_damper_suspension
  motive_double_track_wheel)
motive_add_tracks_test(track_idler motive_translational_idler motive_distance_idler motive_double_track_wheel)

# the core (TCORE): the automatic wrap (plugins/tracks/common/track_wrap), compiled in directly
motive_add_test(test_tracks_track_wrap tracks/test_track_wrap.cpp ${PROJECT_SOURCE_DIR}/plugins/tracks/common/track_wrap.cpp)
# the single-pin shoe, on Chrono's M113 file
motive_add_tracks_test(track_shoe_single_pin motive_track_shoe_single_pin)

# track drivelines and brakes (TDRIVE)
motive_add_tracks_test(track_brake_simple motive_track_brake_simple)
motive_add_tracks_test(track_brake_shafts motive_track_brake_shafts)
motive_add_tracks_test(track_driveline_simple motive_simple_track_driveline)
motive_add_tracks_test(track_driveline_bds motive_track_driveline_bds)

# the M113 (TCORE) built as `motive run` builds it, from configs/vehicles/m113
set(_motive_m113_plugins motive_tracked_vehicle motive_track_assembly_single_pin motive_track_shoe_single_pin
  motive_rigid_chassis motive_track_brake_simple motive_translational_idler motive_double_track_wheel
  motive_translational_damper_suspension motive_simple_track_driveline motive_rigid_terrain motive_data_driver
  motive_engine_simple motive_automatic_transmission_simple_map motive_sprocket_single_pin)
# one executable per file (tests/tracks/test_tracked_vehicle*.cpp, sharing tracked_run_util.h)
find_package(TBB REQUIRED)
function(motive_add_tracked_vehicle_test t)
  motive_add_test(test_tracks_${t} tracks/test_${t}.cpp
    ${PROJECT_SOURCE_DIR}/apps/motive/run_assembly.cpp ${PROJECT_SOURCE_DIR}/apps/motive/run_tires.cpp
    ${PROJECT_SOURCE_DIR}/apps/motive/run_trailer.cpp ${PROJECT_SOURCE_DIR}/apps/motive/session.cpp
    ${PROJECT_SOURCE_DIR}/apps/motive/vehicle_bundle.cpp)
  target_include_directories(test_tracks_${t} PRIVATE ${PROJECT_SOURCE_DIR}/apps/motive)
  target_link_libraries(test_tracks_${t} PRIVATE motive_registry TBB::tbb)
  target_compile_definitions(test_tracks_${t} PRIVATE
    MOTIVE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    MOTIVE_TEST_PLUGIN_DIR="${PROJECT_BINARY_DIR}/lib/motive/plugins")
  add_dependencies(test_tracks_${t} ${_motive_m113_plugins})
endfunction()
motive_add_tracked_vehicle_test(tracked_vehicle)
# parked and braked (TCHECK): weight, creep, tension
motive_add_tracked_vehicle_test(tracked_vehicle_parked)
# the symmetric variant at full throttle, straight and steered (TCHECK)
motive_add_tracked_vehicle_test(tracked_vehicle_drive)

# the sprockets (TSPROCKET): the tooth profiles (plugins/tracks/common/sprocket_profile), compiled in directly
motive_add_test(test_tracks_sprocket_profile tracks/test_sprocket_profile.cpp
  ${PROJECT_SOURCE_DIR}/plugins/tracks/common/sprocket_profile.cpp)
target_include_directories(test_tracks_sprocket_profile PRIVATE ${PROJECT_SOURCE_DIR}/plugins/tracks/common)
# the band tooth against the notches (plugins/tracks/common/band_tooth_contact), compiled in directly
motive_add_test(test_tracks_band_tooth_contact tracks/test_band_tooth_contact.cpp
  ${PROJECT_SOURCE_DIR}/plugins/tracks/common/band_tooth_contact.cpp
  ${PROJECT_SOURCE_DIR}/plugins/tracks/common/sprocket_profile.cpp)
target_include_directories(test_tracks_band_tooth_contact PRIVATE ${PROJECT_SOURCE_DIR}/plugins/tracks/common)
target_link_libraries(test_tracks_band_tooth_contact PRIVATE motive_plugin_api)
# the sprockets (gear, axle, contact with pins) through the registry
motive_add_tracks_test(sprocket motive_sprocket_single_pin motive_sprocket_double_pin motive_sprocket_band)
# and their drawing (VisualShapesPort: the gear plates of the profile) against the files' geometry
target_sources(test_tracks_sprocket PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/tracks/test_sprocket_visual.cpp
  ${PROJECT_SOURCE_DIR}/plugins/tracks/common/sprocket_contact.cpp
  ${PROJECT_SOURCE_DIR}/plugins/tracks/common/band_tooth_contact.cpp
  ${PROJECT_SOURCE_DIR}/plugins/tracks/common/sprocket_profile.cpp)
target_include_directories(test_tracks_sprocket PRIVATE ${PROJECT_SOURCE_DIR}/plugins/tracks/common)

# double-pin and band-bushing shoes (TDRIVE)
motive_add_tracks_test(track_shoe_double_pin motive_track_shoe_double_pin)
motive_add_tracks_test(track_shoe_band_bushing motive_track_shoe_band_bushing)

# the M113's double-pin and band-bushing variants and the Marder (TVAR),
# from Chrono's corpus, built as `motive run` builds them
set(_motive_track_variant_plugins ${_motive_m113_plugins} motive_track_assembly_double_pin
  motive_track_shoe_double_pin motive_sprocket_double_pin motive_track_assembly_band_bushing
  motive_track_shoe_band_bushing motive_sprocket_band motive_track_driveline_bds motive_track_brake_shafts
  motive_scm_terrain)
function(motive_add_tracked_run_test t)
  motive_add_test(test_tracks_${t} tracks/test_${t}.cpp
    ${PROJECT_SOURCE_DIR}/apps/motive/run_assembly.cpp ${PROJECT_SOURCE_DIR}/apps/motive/run_tires.cpp
    ${PROJECT_SOURCE_DIR}/apps/motive/run_trailer.cpp ${PROJECT_SOURCE_DIR}/apps/motive/session.cpp
    ${PROJECT_SOURCE_DIR}/apps/motive/vehicle_bundle.cpp)
  target_include_directories(test_tracks_${t} PRIVATE ${PROJECT_SOURCE_DIR}/apps/motive ${PROJECT_SOURCE_DIR}/tests)
  target_link_libraries(test_tracks_${t} PRIVATE motive_registry TBB::tbb)
  target_compile_definitions(test_tracks_${t} PRIVATE
    MOTIVE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    MOTIVE_TEST_PLUGIN_DIR="${PROJECT_BINARY_DIR}/lib/motive/plugins")
  add_dependencies(test_tracks_${t} ${_motive_track_variant_plugins})
endfunction()
motive_add_tracked_run_test(tracked_variants)
motive_add_tracked_run_test(tracked_scm)
# what the replay draws of a tracked vehicle (apps/motive/scene*), against its files' numbers
motive_add_tracked_run_test(tracked_scene)
target_sources(test_tracks_tracked_scene PRIVATE ${PROJECT_SOURCE_DIR}/apps/motive/scene.cpp
  ${PROJECT_SOURCE_DIR}/apps/motive/scene_meshes.cpp)
