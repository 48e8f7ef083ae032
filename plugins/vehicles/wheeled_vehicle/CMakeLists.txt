motive_plugin(motive_wheeled_vehicle wheeled_vehicle.cpp ../common/axle_wheels.cpp)
