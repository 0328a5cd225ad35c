# The test stages and the rigid lateral boundaries: DEM only (the examples and benchmarks that
# need no membrane link this alone, without deal.II's compile cost).
add_library(wedge_coupling
  rigid_cylinder.cpp
  triaxial_stages.cpp
  unbalanced_force.cpp
)
target_include_directories(wedge_coupling PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(wedge_coupling PUBLIC wedge_dem)

# The membrane as the lateral boundary: sphere-membrane contacts, the coupling schemes and
# MembraneBoundary.  Includes deal.II (through fem/).
add_library(wedge_membrane_coupling
  explicit_staggered.cpp
  membrane_boundary.cpp
  membrane_contacts.cpp
  stabilised_staggered.cpp
)
target_link_libraries(wedge_membrane_coupling PUBLIC wedge_coupling wedge_fem PRIVATE OpenMP::OpenMP_CXX)
