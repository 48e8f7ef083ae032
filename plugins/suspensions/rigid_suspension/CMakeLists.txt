motive_plugin(motive_rigid_suspension rigid_suspension.cpp ../common/axle_common.cpp ../common/wishbone_common.cpp
              ../common/map_spring_damper.cpp)
