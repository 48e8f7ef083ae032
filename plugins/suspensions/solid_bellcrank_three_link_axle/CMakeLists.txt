motive_plugin(motive_solid_bellcrank_three_link_axle solid_bellcrank_three_link_axle.cpp
              ../common/three_link_common.cpp ../common/chrono_tsda.cpp ../common/axle_common.cpp ../common/wishbone_common.cpp
              ../common/map_spring_damper.cpp)
