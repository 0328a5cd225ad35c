# The DEM engine: Eigen only, no deal.II, so that it compiles in seconds.
add_library(wedge_dem
  atomic_file.cpp
  cell_bins.cpp
  cell_grid.cpp
  contact_models.cpp
  contact_parameters.cpp
  cylinder_wall.cpp
  dem_system.cpp
  fcc_lattice.cpp
  material.cpp
  neighbour_list.cpp
  packing_csv.cpp
  packing_data.cpp
  packing_generator.cpp
  packing_region.cpp
  particle_store.cpp
  periodic_wedge.cpp
  plane_wall.cpp
  restitution.cpp
  size_distribution.cpp
  stress_servo.cpp
  time_step.cpp
  wedge_history_carry.cpp
  wedge_images.cpp
  wedge_region.cpp
)
target_include_directories(wedge_dem PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(wedge_dem PUBLIC Eigen3::Eigen PRIVATE OpenMP::OpenMP_CXX)
