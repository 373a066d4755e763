# suspension::rigid: proppant discs as rigid bodies of ring particles (Fig. 1, eq. 7)
# and their initial placement. Independent of the pair law (PD and SPH share it).
add_library(suspension_rigid STATIC
  disc_shape.cpp
  rigid_discs.cpp
  placement.cpp
  checkpoint.cpp)
add_library(suspension::rigid ALIAS suspension_rigid)
target_include_directories(suspension_rigid PUBLIC
  $<BUILD_INTERFACE:${SUSPENSION_INCLUDE_DIR}> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(suspension_rigid PUBLIC suspension_particles PRIVATE $<BUILD_INTERFACE:suspension_common>)
suspension_target_defaults(suspension_rigid)
