motive_plugin(motive_sae_leafspring_axle sae_leafspring_axle.cpp ../common/sae_leafspring_common.cpp
              ../common/leafspring_common.cpp ../common/chrono_tsda.cpp ../common/axle_common.cpp
              ../common/wishbone_common.cpp ../common/map_spring_damper.cpp)
