motive_plugin(motive_translational_idler translational_idler.cpp ../common/idler_common.cpp ../common/track_wheel_common.cpp ../common/contact_material.cpp)
