motive_plugin(motive_track_shoe_band_bushing track_shoe_band_bushing.cpp ../common/shoe_shapes.cpp ../common/contact_material.cpp)
