# per-call cost of the MF 6.1 force model (plugins/tires/mf_tire) next to PAC2002
if(TARGET motive_mf_model AND TARGET motive_pac02_model)
  add_executable(bench_mf_tire bench_mf_tire.cpp)
  target_link_libraries(bench_mf_tire PRIVATE motive_mf_model motive_pac02_model motive_registry benchmark::benchmark)
  target_compile_definitions(bench_mf_tire PRIVATE MOTIVE_CHRONO_DATA="${PROJECT_SOURCE_DIR}/../shared/chrono-vehicle-data")
endif()
