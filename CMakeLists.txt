cmake_minimum_required(VERSION 3.25)
project(Motive VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Template-based wheeled and tracked vehicle simulation engine")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  # base_dir: paths under the source tree hash as relative ones, so a fresh
  # clone elsewhere (CI's) reuses what another clone compiled
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CMAKE_COMMAND} -E env CCACHE_BASEDIR=${PROJECT_SOURCE_DIR} ${CCACHE_PROGRAM})
endif()

option(MOTIVE_BUILD_TESTS "Build the GoogleTest suite" ON)
option(MOTIVE_BUILD_BENCH "Build the Google Benchmark programs" ON)
option(MOTIVE_SANITIZE "Build with AddressSanitizer and UBSan" OFF)

add_compile_options(-Wall -Wextra)
if(MOTIVE_SANITIZE)
  # UBSan's vptr check needs the typeinfo of every class it sees cast, and
  # plugins keep theirs hidden by design (-fvisibility=hidden), so it is off
  add_compile_options(-fsanitize=address,undefined -fno-sanitize=vptr -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)

include(GNUInstallDirs)

add_subdirectory(kernel)
foreach(dir plugin_api registry plugins)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
add_subdirectory(apps)

if(MOTIVE_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_subdirectory(tests)
endif()
if(MOTIVE_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
