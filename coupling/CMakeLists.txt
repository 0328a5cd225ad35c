# The test stages and the lateral boundaries (the rigid cylinder now, the membrane next).  No
# deal.II here yet: the examples and benchmarks link it with the DEM alone.
add_library(wedge_coupling
  rigid_cylinder.cpp
  triaxial_stages.cpp
  unbalanced_force.cpp
)
target_include_directories(wedge_coupling PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(wedge_coupling PUBLIC wedge_dem)
