motive_plugin(motive_track_assembly_single_pin track_assembly_single_pin.cpp ../common/track_common.cpp ../common/track_wrap.cpp)
