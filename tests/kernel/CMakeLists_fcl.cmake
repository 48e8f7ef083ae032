# Tests of the kernel's general narrow phase through FCL
# (kernel/src/contact_fcl.*), included by tests/CMakeLists.txt.
motive_add_test(test_contact_fcl kernel/test_contact_fcl.cpp)
