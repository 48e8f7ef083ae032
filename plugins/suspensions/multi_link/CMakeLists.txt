motive_plugin(motive_multi_link multi_link.cpp ../common/independent_common.cpp ../common/wishbone_common.cpp
              ../common/map_spring_damper.cpp)
