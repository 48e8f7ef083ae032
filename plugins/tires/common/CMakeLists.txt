# The contact-patch geometry and plugin frame every semi-empirical tire
# shares (tire_contact.h, force_element_tire.h): a static library each tire
# plugin links, so no plugin depends on another's binary.
add_library(motive_tire_common STATIC tire_contact.cpp force_element_tire.cpp tir_file.cpp config_problems.cpp
  tire_estimate.cpp pneumatic_trail.cpp tir_params.cpp)
target_include_directories(motive_tire_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(motive_tire_common PUBLIC motive_plugin_api)
set_target_properties(motive_tire_common PROPERTIES
  POSITION_INDEPENDENT_CODE ON
  CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON)
