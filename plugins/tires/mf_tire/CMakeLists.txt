# Tire MFTire.  The MF 6.1 force model and the parameter reading form a
# static library of their own, which the plugin, the tests and the bench link.
add_library(motive_mf_model STATIC mf_model.cpp mf_params.cpp)
target_include_directories(motive_mf_model PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(motive_mf_model PUBLIC motive_plugin_api motive_tire_common)
set_target_properties(motive_mf_model PROPERTIES
  POSITION_INDEPENDENT_CODE ON
  CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON)

motive_plugin(motive_mf_tire mf_tire.cpp)
target_link_libraries(motive_mf_tire PRIVATE motive_mf_model motive_tire_common)
