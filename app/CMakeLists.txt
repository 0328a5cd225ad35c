# The `triaxial` command line.  Only triaxial_parameters.cpp includes deal.II (ParameterHandler,
# ~20 s to compile); the driver and the HDF5 packing files do not.
# deal.II links the OpenMPI build of HDF5: prefer it here too, so that one HDF5 library (not a
# serial and a parallel copy with the same symbols) is loaded into the program.
# fem/ made deal.II's imported targets global; its variables (include directories,
# definitions) are found again here.
find_package(deal.II 9.4 REQUIRED HINTS /usr/share/cmake/deal.II /usr/lib/x86_64-linux-gnu/cmake/deal.II)
set(HDF5_PREFER_PARALLEL TRUE)
# FindHDF5 checks the C library with a C compiler.
enable_language(C)
find_package(HDF5 REQUIRED COMPONENTS C)
# summary.json (Debian: nlohmann-json3-dev).
find_package(nlohmann_json 3.10 REQUIRED)
# The parallel HDF5 headers include mpi.h.
find_package(MPI REQUIRED COMPONENTS C)

add_library(wedge_app
  stage_progress.cpp
  entry_checks.cpp
  hdf5_file.cpp
  interrupt.cpp
  output_folder.cpp
  packing_file.cpp
  packing_hdf5.cpp
  packing_overlaps.cpp
  parameter_file.cpp
  plots.cpp
  results_file.cpp
  snapshot.cpp
  specimen_capacity.cpp
  specimen_packing.cpp
  thread_limit.cpp
  triaxial_parameters.cpp
  triaxial_run.cpp
)
target_include_directories(wedge_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_include_directories(wedge_app SYSTEM PRIVATE ${DEAL_II_INCLUDE_DIRS})
# Public: the HDF5 tests write malformed files with the C API.
target_include_directories(wedge_app SYSTEM PUBLIC ${HDF5_INCLUDE_DIRS})
target_compile_definitions(wedge_app PRIVATE ${DEAL_II_USER_DEFINITIONS} ${HDF5_DEFINITIONS}
                                             WEDGE_TRIAX_VERSION="${PROJECT_VERSION}"
                                             WEDGE_PLOT_SCRIPT="${PROJECT_SOURCE_DIR}/scripts/plot_results.py")
target_link_libraries(wedge_app PUBLIC nlohmann_json::nlohmann_json wedge_membrane_coupling wedge_triaxial wedge_packing wedge_io wedge_dem ${HDF5_C_LIBRARIES} MPI::MPI_C
  PRIVATE $<IF:$<CONFIG:Debug>,${DEAL_II_TARGET_DEBUG},${DEAL_II_TARGET_RELEASE}>)

add_executable(triaxial main.cpp)
target_compile_definitions(triaxial PRIVATE WEDGE_TRIAX_VERSION="${PROJECT_VERSION}")
target_link_libraries(triaxial PRIVATE wedge_app)
