# The deal.II membrane.  Only fem/ (and later coupling/) include deal.II; dem/ never does.
# deal.II 9.4 (Debian) defines its imported targets (deal.ii, deal.ii.g) in a separate file;
# they are made global so that targets linking wedge_fem in other directories resolve them.
find_package(deal.II 9.4 REQUIRED HINTS /usr/share/cmake/deal.II /usr/lib/x86_64-linux-gnu/cmake/deal.II)
if(NOT TARGET ${DEAL_II_TARGET_RELEASE})
  include(${DEAL_II_TARGET_CONFIG})
  set_target_properties(${DEAL_II_TARGET_RELEASE} ${DEAL_II_TARGET_DEBUG} PROPERTIES IMPORTED_GLOBAL TRUE)
endif()

add_library(wedge_fem
  cell_box_tree.cpp
  explicit_dynamic_solver.cpp
  lagrange_basis.cpp
  membrane.cpp
  membrane_material.cpp
  membrane_output.cpp
  membrane_parameters.cpp
  neo_hookean_membrane.cpp
  quasi_static_solver.cpp
  sleeve_geometry.cpp
  sparse_lu.cpp
  st_venant_kirchhoff_membrane.cpp
  surface_queries.cpp
  tension_field_neo_hookean.cpp
  wedge_surface_mesh.cpp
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
