# Tests of plugins/tracks/, included by tests/CMakeLists.txt.  They load the
# track plugins through the registry from the build's plugin folder.
function(motive_add_track_test t)
  motive_add_test(test_tracks_${t} tracks/test_${t}.cpp)
  target_link_libraries(test_tracks_${t} PRIVATE motive_registry)
  target_compile_definitions(test_tracks_${t} PRIVATE
    MOTIVE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    MOTIVE_TEST_PLUGIN_DIR="${PROJECT_BINARY_DIR}/lib/motive/plugins")
  add_dependencies(test_tracks_${t} ${ARGN})
endfunction()

# TDRIVE: track drivelines and brakes
motive_add_track_test(track_brake_simple motive_track_brake_simple)
motive_add_track_test(track_brake_shafts motive_track_brake_shafts)
motive_add_track_test(track_driveline_simple motive_simple_track_driveline)
motive_add_track_test(track_driveline_bds motive_track_driveline_bds)
