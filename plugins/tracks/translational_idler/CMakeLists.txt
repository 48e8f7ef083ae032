motive_plugin(motive_translational_idler translational_idler.cpp ../common/idler_common.cpp)
