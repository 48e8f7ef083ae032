# Shared, so that the host and every plugin use one copy of the kernel (a
# plugin builds into the host's System).
add_library(motive_kernel SHARED
  src/frame.cpp
  src/table.cpp
  src/kinematics.cpp
  src/joints.cpp
  src/shaft_couplings.cpp
  src/spring_damper.cpp
  src/rotational_spring_damper.cpp
  src/bushing.cpp
  src/shaft_torsion.cpp
  src/sparse_ldl.cpp
  src/sparse_ldl_split.cpp
  src/sparse_ldl_supernodal.cpp
  src/thread_team.cpp
  src/kkt_structure.cpp
  src/min_fill_order.cpp
  src/system_build.cpp
  src/system_state.cpp
  src/integrator.cpp
  src/cyclic_coordinates.cpp
  src/assembly_lists.cpp
  src/contact_shapes.cpp
  src/contact_geometry.cpp
  src/contact_cylinder_box.cpp
  src/contact_fcl.cpp
  src/contact_force.cpp
  src/contact_broad_phase.cpp
  src/contact_stage.cpp
  src/contact_system.cpp
)
add_library(Motive::kernel ALIAS motive_kernel)
target_include_directories(motive_kernel
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
# TBB: the contact stage's parallel pair loop (contact_stage.h)
find_package(TBB REQUIRED)
# FCL: the general narrow phase (contact_fcl.cpp only; not in any public header)
find_package(fcl REQUIRED)
target_link_libraries(motive_kernel PUBLIC Eigen3::Eigen PRIVATE TBB::tbb fcl)
# calls inside the library need not go through the PLT
target_compile_options(motive_kernel PRIVATE -fno-semantic-interposition)
set_target_properties(motive_kernel PROPERTIES
  EXPORT_NAME kernel
  OUTPUT_NAME motive_kernel
  VERSION ${PROJECT_VERSION}
  SOVERSION ${PROJECT_VERSION_MAJOR}
  LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib
  INSTALL_RPATH "$ORIGIN")
