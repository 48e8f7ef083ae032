motive_plugin(motive_track_assembly_band_bushing track_assembly_band_bushing.cpp ../common/track_common.cpp ../common/track_wrap.cpp)
