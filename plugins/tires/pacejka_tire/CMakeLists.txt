# Tire PacejkaTire: Chrono's older JSON form of the PAC2002 Magic Formula,
# a thin plugin over Pac02Tire's model library (pacejka_tire.cpp says why).
motive_plugin(motive_pacejka_tire pacejka_tire.cpp)
target_link_libraries(motive_pacejka_tire PRIVATE motive_pac02_model motive_tire_common)
