add_executable(platen_compression platen_compression/platen_compression.cpp)
target_link_libraries(platen_compression PRIVATE wedge_triaxial wedge_packing)
if(WEDGE_BUILD_TESTS)
  # The box example (a DEM-only triaxial test in a box with servo side walls) runs in CI with
  # 600 particles so that it cannot rot.
  add_test(NAME example_platen_compression COMMAND platen_compression --particles 600)
  set_tests_properties(example_platen_compression PROPERTIES LABELS "regression;dem")
endif()
if(WEDGE_BUILD_TESTS)
  # The small wedge example (wedge_triaxial.prm: under the membrane) through the command line,
  # shortened to 0.5% axial strain on one thread; the program fails (non-zero exit) if
  # consolidation does not reach sigma_3.  Each run replaces the previous one's results
  # (--overwrite).
  add_test(NAME example_wedge_triaxial
    COMMAND triaxial run ${CMAKE_CURRENT_SOURCE_DIR}/wedge_triaxial/wedge_triaxial.prm
            --output ${CMAKE_CURRENT_BINARY_DIR}/wedge_triaxial_out --overwrite
            --set "Loading/Final axial strain=0.005" --set "Numerics/Threads=1")
  set_tests_properties(example_wedge_triaxial PROPERTIES LABELS "regression;app" TIMEOUT 300)
endif()
if(WEDGE_BUILD_TESTS)
  # The default example (scripts/setup.sh example: the membrane test of the physical specimen)
  # through the same file, so that it cannot rot: a quarter of the height (H = 50 mm, ~920
  # spheres, which densify to 0.404 at most there: target 0.41), 0.3% axial strain, one thread.
  add_test(NAME example_physical_specimen
    COMMAND triaxial run ${CMAKE_CURRENT_SOURCE_DIR}/wedge_triaxial/physical_specimen.prm
            --output ${CMAKE_CURRENT_BINARY_DIR}/physical_specimen_out --overwrite
            --set "Geometry/Height=0.05" --set "Preparation/Target porosity=0.41"
            --set "Loading/Final axial strain=0.003" --set "Numerics/Threads=1")
  set_tests_properties(example_physical_specimen PROPERTIES LABELS "regression;app" TIMEOUT 300)
endif()
