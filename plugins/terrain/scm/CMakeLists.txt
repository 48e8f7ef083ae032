# Terrain SCMTerrain (deformable soil).  The soil model, its parameter
# reading, the ray casts and the output files form a static library that the
# plugin and the tests link; scm_plugin.cpp holds the registration alone.
find_package(TBB REQUIRED)
add_library(motive_scm_model STATIC scm_params.cpp vertical_ray.cpp scm_soil.cpp scm_output.cpp scm_terrain.cpp
            soil_element.cpp hull_mesh.cpp node_store.cpp scm_soil_nodes_port.cpp scm_checkpoint.cpp)
target_include_directories(motive_scm_model PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(motive_scm_model PUBLIC motive_plugin_api TBB::tbb)
set_target_properties(motive_scm_model PROPERTIES
  POSITION_INDEPENDENT_CODE ON
  CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON)

motive_plugin(motive_scm_terrain scm_plugin.cpp)
target_link_libraries(motive_scm_terrain PRIVATE motive_scm_model)

# the PNG/SVG field images of scm_output.cpp (image_writer.cpp, libpng)
find_package(PNG REQUIRED)
target_sources(motive_scm_model PRIVATE image_writer.cpp)
target_link_libraries(motive_scm_model PRIVATE PNG::PNG)
