motive_plugin(motive_three_link_irs three_link_irs.cpp ../common/independent_common.cpp ../common/wishbone_common.cpp
              ../common/map_spring_damper.cpp)
