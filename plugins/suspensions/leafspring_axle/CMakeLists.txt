motive_plugin(motive_leafspring_axle leafspring_axle.cpp ../common/leafspring_common.cpp ../common/chrono_tsda.cpp ../common/axle_common.cpp
              ../common/wishbone_common.cpp ../common/map_spring_damper.cpp)
