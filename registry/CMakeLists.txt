# Config reading (JSON with comments, YAML), the data search path, parameter
# validation, and plugin discovery and instantiation.
find_package(Boost 1.74 REQUIRED COMPONENTS filesystem)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3.11 REQUIRED)

add_library(motive_registry SHARED
  src/config_tree.cpp
  src/data_path.cpp
  src/diagnostics.cpp
  src/config_file.cpp
  src/json_reader.cpp
  src/json_syntax.cpp
  src/plugin_registry.cpp
  src/text.cpp
  src/validate.cpp
  src/yaml_reader.cpp)
add_library(Motive::registry ALIAS motive_registry)
target_include_directories(motive_registry PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(motive_registry
  PUBLIC motive_plugin_api
  PRIVATE Boost::filesystem yaml-cpp nlohmann_json::nlohmann_json ${CMAKE_DL_LIBS})
set_target_properties(motive_registry PROPERTIES
  EXPORT_NAME registry
  VERSION ${PROJECT_VERSION}
  SOVERSION ${PROJECT_VERSION_MAJOR}
  LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib)
# Where plugins and Motive's own configs are: the build tree's when running
# from it, the install's otherwise (plugin_registry.h, data_path.h).
target_compile_definitions(motive_registry PRIVATE
  MOTIVE_BUILD_DIR="${PROJECT_BINARY_DIR}"
  MOTIVE_BUILD_PLUGIN_DIR="${PROJECT_BINARY_DIR}/lib/motive/plugins"
  MOTIVE_INSTALL_PLUGIN_DIR="${CMAKE_INSTALL_FULL_LIBDIR}/motive/plugins"
  MOTIVE_CONFIGS_DIR="${PROJECT_SOURCE_DIR}/configs")
