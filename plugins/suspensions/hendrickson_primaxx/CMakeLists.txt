motive_plugin(motive_hendrickson_primaxx hendrickson_primaxx.cpp ../common/chrono_tsda.cpp ../common/axle_common.cpp
              ../common/wishbone_common.cpp ../common/map_spring_damper.cpp)
