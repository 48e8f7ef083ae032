# Reading a 20 MB config: time and peak memory (bench_config_reader.cpp).
if(TARGET motive_registry)
  add_executable(bench_config_reader bench_config_reader.cpp)
  target_link_libraries(bench_config_reader PRIVATE motive_registry)
endif()
