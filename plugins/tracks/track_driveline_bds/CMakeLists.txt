motive_plugin(motive_track_driveline_bds track_driveline_bds.cpp ../../drivelines/common/shafts_common.cpp)
