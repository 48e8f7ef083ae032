motive_plugin(motive_semi_trailing_arm semi_trailing_arm.cpp ../common/independent_common.cpp
              ../common/wishbone_common.cpp ../common/map_spring_damper.cpp)
