motive_plugin(motive_distance_idler distance_idler.cpp ../common/idler_common.cpp ../common/track_wheel_common.cpp ../common/contact_material.cpp)
