motive_plugin(motive_balancer balancer.cpp)
