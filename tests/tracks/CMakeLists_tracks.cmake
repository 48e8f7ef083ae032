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
motive_add_tracks_test(track_suspension motive_translational_damper_suspension motive_double_track_wheel)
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
# double-pin and band-bushing shoes (TDRIVE)
motive_add_tracks_test(track_shoe_double_pin motive_track_shoe_double_pin)
motive_add_tracks_test(track_shoe_band_bushing motive_track_shoe_band_bushing)
