motive_plugin(motive_track_shoe_double_pin track_shoe_double_pin.cpp ../common/shoe_shapes.cpp ../common/contact_material.cpp)
