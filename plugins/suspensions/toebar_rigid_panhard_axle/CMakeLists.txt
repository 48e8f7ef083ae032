motive_plugin(motive_toebar_rigid_panhard_axle toebar_rigid_panhard_axle.cpp ../common/rigid_panhard_common.cpp
              ../common/chrono_tsda.cpp ../common/axle_common.cpp ../common/toebar_steering.cpp ../common/wishbone_common.cpp
              ../common/map_spring_damper.cpp)
