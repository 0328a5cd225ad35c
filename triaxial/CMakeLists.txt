# The triaxial test protocol on any lateral boundary: the stages (compaction, consolidation,
# loading), the loading programs, the rigid cylinder and the measurements.  DEM only: the
# examples and benchmarks that need no membrane link this alone, without deal.II's compile cost.
add_library(wedge_triaxial
  loading/cyclic.cpp
  loading/isotropic.cpp
  loading/monotonic.cpp
  loading/program_types.cpp
  loading/reversals.cpp
  loading/strain_path.cpp
  rigid_cylinder.cpp
  stages.cpp
  profiles.cpp
  unbalanced_force.cpp
)
target_include_directories(wedge_triaxial PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(wedge_triaxial PUBLIC wedge_dem)
