# Tire Pac02Tire.  The force model, the parameter reading and the formula
# at the slip states (which PacejkaTire shares) form a static
# library of their own, which the plugin, the tests and the bench link.
add_library(motive_pac02_model STATIC pac02_model.cpp pac02_params.cpp pac02_formula.cpp)
target_include_directories(motive_pac02_model PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(motive_pac02_model PUBLIC motive_plugin_api motive_tire_common)
set_target_properties(motive_pac02_model PROPERTIES
  POSITION_INDEPENDENT_CODE ON
  CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON)

motive_plugin(motive_pac02_tire pac02_tire.cpp)
target_link_libraries(motive_pac02_tire PRIVATE motive_pac02_model motive_tire_common)
