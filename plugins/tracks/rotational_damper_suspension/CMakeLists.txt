motive_plugin(motive_rotational_damper_suspension rotational_damper_suspension.cpp ../common/road_wheel_arm.cpp ../common/track_wheel_common.cpp ../common/contact_material.cpp)
