motive_plugin(motive_rotary_arm rotary_arm.cpp ../common/steering_common.cpp)
