motive_plugin(motive_distance_idler distance_idler.cpp ../common/idler_common.cpp)
