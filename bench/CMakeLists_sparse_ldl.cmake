# The kernel's sparse LDL^T (kernel/src/sparse_ldl*.cpp) on KKT matrices with
# the structure of a two- and a three-axle wheeled vehicle and of the M113
# (tests/kernel/vehicle_kkt_patterns.h): factorization and the two-RHS solve.
add_executable(bench_sparse_ldl bench_sparse_ldl.cpp)
target_include_directories(bench_sparse_ldl PRIVATE ${PROJECT_SOURCE_DIR}/kernel/src ${PROJECT_SOURCE_DIR}/tests/kernel)
target_link_libraries(bench_sparse_ldl PRIVATE motive_kernel benchmark::benchmark)
