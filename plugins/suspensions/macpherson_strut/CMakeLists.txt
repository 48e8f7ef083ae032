motive_plugin(motive_macpherson_strut macpherson_strut.cpp ../common/independent_common.cpp
              ../common/wishbone_common.cpp ../common/map_spring_damper.cpp)
