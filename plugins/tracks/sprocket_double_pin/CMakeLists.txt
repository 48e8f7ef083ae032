motive_plugin(motive_sprocket_double_pin sprocket_double_pin.cpp ../common/sprocket_common.cpp
  ../common/sprocket_contact.cpp ../common/band_tooth_contact.cpp ../common/sprocket_profile.cpp ../common/sprocket_visual.cpp ../common/contact_material.cpp)
target_include_directories(motive_sprocket_double_pin PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../common)
