motive_plugin(motive_wheeled_trailer wheeled_trailer.cpp ../common/axle_wheels.cpp)
