motive_plugin(motive_automatic_transmission_simple_cvt automatic_transmission_simple_cvt.cpp
  ../common/powertrain_common.cpp)
