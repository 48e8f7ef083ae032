motive_plugin(motive_generic_wheeled_suspension generic_wheeled_suspension.cpp ../common/wishbone_common.cpp
              ../common/map_spring_damper.cpp ../common/chrono_tsda.cpp)
