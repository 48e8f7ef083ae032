motive_plugin(motive_rigid_pinned_axle rigid_pinned_axle.cpp ../common/axle_common.cpp ../common/wishbone_common.cpp
              ../common/map_spring_damper.cpp)
