# The deal.II membrane, by concern: geometry (the sleeve, its mesh and surface queries), material
# (the latex models), membrane (the Membrane, its loads and parameters), solvers, output.
# Only fem/ (and later coupling/) include deal.II; dem/ never does.
# deal.II 9.4 (Debian) defines its imported targets (deal.ii, deal.ii.g) in a separate file;
# they are made global so that targets linking wedge_fem in other directories resolve them.
find_package(deal.II 9.4 REQUIRED HINTS /usr/share/cmake/deal.II /usr/lib/x86_64-linux-gnu/cmake/deal.II)
if(NOT TARGET ${DEAL_II_TARGET_RELEASE})
  include(${DEAL_II_TARGET_CONFIG})
  set_target_properties(${DEAL_II_TARGET_RELEASE} ${DEAL_II_TARGET_DEBUG} PROPERTIES IMPORTED_GLOBAL TRUE)
endif()

add_library(wedge_fem
  geometry/cell_box_tree.cpp
  geometry/lagrange_basis.cpp
  geometry/sleeve_geometry.cpp
  geometry/surface_queries.cpp
  geometry/wedge_surface_mesh.cpp
  material/membrane_material.cpp
  material/neo_hookean_membrane.cpp
  material/st_venant_kirchhoff_membrane.cpp
  material/tension_field_neo_hookean.cpp
  membrane/membrane.cpp
  membrane/membrane_parameters.cpp
  output/membrane_fields.cpp
  output/membrane_output.cpp
  solvers/explicit_dynamic_solver.cpp
  solvers/quasi_static_solver.cpp
  solvers/sparse_lu.cpp
)
target_include_directories(wedge_fem PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
# SYSTEM: warnings inside deal.II's (and its dependencies') headers are not ours.
target_include_directories(wedge_fem SYSTEM PUBLIC ${DEAL_II_INCLUDE_DIRS})
target_compile_definitions(wedge_fem PUBLIC ${DEAL_II_USER_DEFINITIONS} $<$<CONFIG:Debug>:DEBUG>)
# The debug library checks deal.II's assertions and must be paired with -DDEBUG.
target_link_libraries(wedge_fem PUBLIC $<IF:$<CONFIG:Debug>,${DEAL_II_TARGET_DEBUG},${DEAL_II_TARGET_RELEASE}>)
# UMFPACK directly (SparseLU keeps its symbolic analysis, which deal.II's wrapper cannot).
find_library(UMFPACK_LIBRARY umfpack REQUIRED)
target_link_libraries(wedge_fem PRIVATE ${UMFPACK_LIBRARY})
# The tangent's cell loop on the DEM's threads (Membrane::set_threads).
target_link_libraries(wedge_fem PRIVATE OpenMP::OpenMP_CXX)
