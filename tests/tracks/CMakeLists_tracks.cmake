# Tests of plugins/tracks/, included by tests/CMakeLists.txt.  Each tracked
# helper adds its own lines; plugin tests load the plugins through the
# registry from the build's plugin folder.
function(motive_add_track_test t)
  motive_add_test(test_tracks_${t} tracks/test_${t}.cpp)
  target_link_libraries(test_tracks_${t} PRIVATE motive_registry)
  target_compile_definitions(test_tracks_${t} PRIVATE
    MOTIVE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    MOTIVE_TEST_PLUGIN_DIR="${PROJECT_BINARY_DIR}/lib/motive/plugins")
  add_dependencies(test_tracks_${t} ${ARGN})
endfunction()

# TCORE: the automatic wrap (plugins/tracks/common/track_wrap), compiled in directly
motive_add_test(test_tracks_track_wrap tracks/test_track_wrap.cpp ${PROJECT_SOURCE_DIR}/plugins/tracks/common/track_wrap.cpp)

# TCORE: the single-pin shoe (Chrono M113 file)
motive_add_track_test(track_shoe_single_pin motive_track_shoe_single_pin)
