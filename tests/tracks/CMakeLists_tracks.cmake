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
