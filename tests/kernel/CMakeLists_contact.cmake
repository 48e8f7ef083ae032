# Tests of the kernel's smooth contact (kernel/src/contact_*), included by
# tests/CMakeLists.txt.
motive_add_test(test_contact kernel/test_contact.cpp)
motive_add_test(test_contact_smc_friction kernel/test_contact_smc_friction.cpp)
motive_add_test(test_contact_body_blocks kernel/test_contact_body_blocks.cpp)
motive_add_test(test_contact_cylinder_box kernel/test_contact_cylinder_box.cpp)
motive_add_test(test_contact_broad_phase kernel/test_contact_broad_phase.cpp)
