# Cost of the sprocket's tooth-profile contact (plugins/tracks/common/
# sprocket_profile, sprocket_contact): per profile query and per element
# evaluation, a shoe far from the gear vs a pin engaged in a gap
# (bench_sprocket_contact.cpp).
add_executable(bench_sprocket_contact bench_sprocket_contact.cpp
  ${PROJECT_SOURCE_DIR}/plugins/tracks/common/sprocket_profile.cpp
  ${PROJECT_SOURCE_DIR}/plugins/tracks/common/sprocket_contact.cpp
  ${PROJECT_SOURCE_DIR}/plugins/tracks/common/band_tooth_contact.cpp)
target_include_directories(bench_sprocket_contact PRIVATE ${PROJECT_SOURCE_DIR}/plugins/tracks/common)
target_link_libraries(bench_sprocket_contact PRIVATE motive_plugin_api benchmark::benchmark)
