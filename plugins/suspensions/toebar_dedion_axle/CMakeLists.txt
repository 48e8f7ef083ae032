motive_plugin(motive_toebar_dedion_axle toebar_dedion_axle.cpp ../common/ball_axle_common.cpp
              ../common/leafspring_common.cpp ../common/chrono_tsda.cpp ../common/axle_common.cpp
              ../common/wishbone_common.cpp ../common/map_spring_damper.cpp)
