# Memory of the SCM soil after a 1 km drive over a 1 km x 1 km patch at
# 2 cm (bench_scm_memory.cpp): stored nodes, resident set, bytes per node.
if(TARGET motive_scm_model)
  add_executable(bench_scm_memory bench_scm_memory.cpp)
  target_link_libraries(bench_scm_memory PRIVATE motive_scm_model motive_kernel benchmark::benchmark)
endif()
