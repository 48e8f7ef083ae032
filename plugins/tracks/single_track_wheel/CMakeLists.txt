motive_plugin(motive_single_track_wheel single_track_wheel.cpp ../common/track_wheel_common.cpp ../common/contact_material.cpp)
