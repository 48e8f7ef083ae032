motive_plugin(motive_engine_simple engine_simple.cpp ../common/powertrain_common.cpp)
