motive_plugin(motive_sae_toebar_leafspring_axle sae_toebar_leafspring_axle.cpp ../common/sae_leafspring_common.cpp
              ../common/leafspring_common.cpp ../common/chrono_tsda.cpp ../common/axle_common.cpp
              ../common/toebar_steering.cpp ../common/wishbone_common.cpp ../common/map_spring_damper.cpp)
