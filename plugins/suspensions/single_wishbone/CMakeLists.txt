motive_plugin(motive_single_wishbone single_wishbone.cpp ../common/independent_common.cpp
              ../common/wishbone_common.cpp ../common/map_spring_damper.cpp)
