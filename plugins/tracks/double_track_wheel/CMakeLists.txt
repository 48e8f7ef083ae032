motive_plugin(motive_double_track_wheel double_track_wheel.cpp ../common/track_wheel_common.cpp ../common/contact_material.cpp)
