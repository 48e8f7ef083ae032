motive_plugin(motive_solid_axle solid_axle.cpp ../common/axle_common.cpp ../common/wishbone_common.cpp
              ../common/map_spring_damper.cpp)
