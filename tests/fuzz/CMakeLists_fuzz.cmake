# Fuzzing the loaders (issue 17), included by tests/CMakeLists.txt.
#
# Always: test_fuzz_regressions, every input that ever crashed a loader
# (tests/fuzz/regressions/<target>/), run through the same loader calls as
# the fuzz targets, in the ordinary suite.
# With MOTIVE_FUZZ=ON (the `fuzz` preset, clang only): one libFuzzer
# executable per loader, fuzz_<target>, built with ASan and UBSan;
# scripts/fuzz.sh builds and runs them.
option(MOTIVE_FUZZ "Build the libFuzzer targets (clang; the fuzz preset)" OFF)

set(_fuzz_targets json yaml tir bmp obj driver_data path scenario)
set(_fuzz_dir ${CMAKE_CURRENT_SOURCE_DIR}/fuzz)
# the loaders that live in plugins, compiled once for every fuzz target and
# the regression test (as the plugins' own tests compile them)
add_library(motive_fuzz_loaders STATIC
  ${PROJECT_SOURCE_DIR}/plugins/terrain/rigid_terrain/bmp_reader.cpp
  ${PROJECT_SOURCE_DIR}/plugins/tires/common/tir_file.cpp
  ${PROJECT_SOURCE_DIR}/plugins/drivers/common/driver_data.cpp
  ${PROJECT_SOURCE_DIR}/plugins/drivers/common/bezier_path.cpp
  ${PROJECT_SOURCE_DIR}/plugins/drivers/common/text_table.cpp)
target_link_libraries(motive_fuzz_loaders PUBLIC motive_plugin_api)
target_include_directories(motive_fuzz_loaders PUBLIC ${_fuzz_dir} ${PROJECT_SOURCE_DIR}/plugins
                                                      ${PROJECT_SOURCE_DIR}/plugins/tires/common)

function(_motive_fuzz_setup target)
  target_link_libraries(${target} PRIVATE motive_fuzz_loaders motive_registry motive_kernel)
  target_compile_definitions(${target} PRIVATE MOTIVE_FUZZ_CONFIGS_DIR="${PROJECT_SOURCE_DIR}/configs")
endfunction()

set(_fuzz_sources)
foreach(t ${_fuzz_targets})
  list(APPEND _fuzz_sources ${_fuzz_dir}/target_${t}.cpp)
endforeach()
motive_add_test(test_fuzz_regressions fuzz/test_fuzz_regressions.cpp ${_fuzz_sources})
_motive_fuzz_setup(test_fuzz_regressions)
target_compile_definitions(test_fuzz_regressions PRIVATE MOTIVE_FUZZ_NO_ENTRY
  MOTIVE_FUZZ_REGRESSIONS_DIR="${_fuzz_dir}/regressions")

if(MOTIVE_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "MOTIVE_FUZZ needs clang (libFuzzer); use the fuzz preset")
  endif()
  # every library is instrumented by the preset's flags
  # (-fsanitize=fuzzer-no-link,address,undefined); the targets add libFuzzer's main
  add_custom_target(fuzz_targets)
  foreach(t ${_fuzz_targets})
    add_executable(fuzz_${t} ${_fuzz_dir}/target_${t}.cpp)
    _motive_fuzz_setup(fuzz_${t})
    target_link_options(fuzz_${t} PRIVATE -fsanitize=fuzzer)
    set_target_properties(fuzz_${t} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/fuzz)
    add_dependencies(fuzz_targets fuzz_${t})
  endforeach()
endif()
