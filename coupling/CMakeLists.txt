# The membrane as the lateral boundary: sphere-membrane contacts, the coupling schemes and
# MembraneBoundary.  Includes deal.II (through fem/).
add_library(wedge_membrane_coupling
  explicit_staggered.cpp
  membrane_boundary.cpp
  membrane_contacts.cpp
  stabilised_staggered.cpp
)
target_include_directories(wedge_membrane_coupling PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(wedge_membrane_coupling PUBLIC wedge_triaxial wedge_fem PRIVATE OpenMP::OpenMP_CXX)
