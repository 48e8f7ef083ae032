# Cost of one pair query of the kernel's general narrow phase through FCL
# (kernel/src/contact_fcl.*) next to the fast paths (bench_contact_fcl.cpp).
add_executable(bench_contact_fcl bench_contact_fcl.cpp)
target_include_directories(bench_contact_fcl PRIVATE ${PROJECT_SOURCE_DIR}/kernel/src ${PROJECT_SOURCE_DIR}/tests)
target_compile_definitions(bench_contact_fcl PRIVATE MOTIVE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(bench_contact_fcl PRIVATE motive_kernel benchmark::benchmark)
