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

# TSPROCKET: the tooth profiles (plugins/tracks/common/sprocket_profile), compiled in directly
motive_add_test(test_tracks_sprocket_profile tracks/test_sprocket_profile.cpp
  ${PROJECT_SOURCE_DIR}/plugins/tracks/common/sprocket_profile.cpp)
target_include_directories(test_tracks_sprocket_profile PRIVATE ${PROJECT_SOURCE_DIR}/plugins/tracks/common)
# TSPROCKET: the sprockets (gear, axle, contact with pins) through the registry
motive_add_track_test(sprocket motive_sprocket_single_pin motive_sprocket_double_pin motive_sprocket_band)
target_sources(test_tracks_sprocket PRIVATE ${PROJECT_SOURCE_DIR}/plugins/tracks/common/sprocket_contact.cpp
  ${PROJECT_SOURCE_DIR}/plugins/tracks/common/sprocket_profile.cpp)
target_include_directories(test_tracks_sprocket PRIVATE ${PROJECT_SOURCE_DIR}/plugins/tracks/common)
