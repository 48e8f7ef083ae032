motive_plugin(motive_track_shoe_single_pin track_shoe_single_pin.cpp ../common/contact_material.cpp)
