motive_plugin(motive_push_pipe_axle push_pipe_axle.cpp ../common/ball_axle_common.cpp ../common/leafspring_common.cpp
              ../common/chrono_tsda.cpp ../common/axle_common.cpp ../common/wishbone_common.cpp
              ../common/map_spring_damper.cpp)
