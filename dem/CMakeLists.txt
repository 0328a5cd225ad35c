# The DEM, folder by pipeline step; Eigen only, no deal.II, so that it compiles in seconds.
#   particles/   the particle store and materials      search/     cells and the Verlet list
#   contact/     contact laws, their registry, kernels boundaries/ walls, servo, surfaces, hooks
#   periodic/    the rotational-periodic wedge         system/     DemSystem: the time loop
#   packing/     packing generation (wedge_packing)    io/         packing files (wedge_io)
# The engine (wedge_dem) never includes packing/ or io/.
add_library(wedge_dem
  particles/material.cpp
  particles/particle_store.cpp
  contact/contact_models.cpp
  contact/contact_parameters.cpp
  contact/restitution.cpp
  search/cell_bins.cpp
  search/cell_grid.cpp
  search/neighbour_list.cpp
  boundaries/cylinder_wall.cpp
  boundaries/plane_wall.cpp
  boundaries/stress_servo.cpp
  periodic/periodic_wedge.cpp
  periodic/wedge_history_carry.cpp
  periodic/wedge_images.cpp
  system/dem_system.cpp
  system/time_step.cpp
)
target_include_directories(wedge_dem PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(wedge_dem PUBLIC Eigen3::Eigen PRIVATE OpenMP::OpenMP_CXX)

# Packing generation: random packings (box, cylinder, wedge), size distributions, FCC lattices.
add_library(wedge_packing
  packing/fcc_lattice.cpp
  packing/packing_generator.cpp
  packing/packing_region.cpp
  packing/size_distribution.cpp
  packing/wedge_region.cpp
)
target_link_libraries(wedge_packing PUBLIC wedge_dem PRIVATE OpenMP::OpenMP_CXX)

# Packing files (CSV) and atomic writes.
add_library(wedge_io
  io/atomic_file.cpp
  io/packing_csv.cpp
  io/packing_data.cpp
)
target_link_libraries(wedge_io PUBLIC wedge_dem)
